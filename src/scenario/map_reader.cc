#include "scenario/map_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "model/util/error.h"

namespace hbal {

void FailAtNode(const std::string& file, const YAML::Node& at, const std::string& message) {
  const int line = at.Mark().line + 1;
  throw Error(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

MapReader::MapReader(const YAML::Node& node, const std::string& file, const std::string& what)
    : node_(node), file_(file) {
  if (!node.IsMap()) Fail(node, what + " must be a map of keys");
}

void MapReader::Fail(const YAML::Node& at, const std::string& message) const {
  FailAtNode(file_, at, message);
}

void MapReader::FailLine(int line, const std::string& message) const {
  throw Error(file_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

void MapReader::Allow(const std::vector<std::string>& keys) {
  known_.insert(keys.begin(), keys.end());
}

bool MapReader::Has(const std::string& key) {
  known_.insert(key);
  return static_cast<bool>(node_[key]);
}

YAML::Node MapReader::Get(const std::string& key) {
  known_.insert(key);
  return node_[key];
}

YAML::Node MapReader::Required(const std::string& key) {
  if (!Has(key)) Fail(node_, "missing key '" + key + "'");
  return node_[key];
}

double MapReader::Number(const YAML::Node& value, const std::string& key) const {
  double number = 0;
  try {
    number = value.as<double>();
  } catch (const YAML::Exception&) {
    // 1e400 is a number yaml-cpp cannot hold: say so, not that it is none
    const std::string text = value.IsScalar() ? value.Scalar() : "";
    char* end = nullptr;
    errno = 0;
    std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && errno == ERANGE) {
      Fail(value,
           "'" + key + "' is out of range: " + text + " is past the largest double (1.8e308)");
    }
    Fail(value, "'" + key + "' must be a number");
  }
  if (!std::isfinite(number)) {
    Fail(value, "'" + key + "' must be finite, not " + value.as<std::string>());
  }
  return number;
}

void MapReader::ReadNumber(const std::string& key, double* out) {
  if (Has(key)) *out = Number(node_[key], key);
}

void MapReader::ReadPositive(const std::string& key, double* out) {
  if (!Has(key)) return;
  *out = Number(node_[key], key);
  if (!(*out > 0)) Fail(node_[key], "'" + key + "' must be positive");
}

void MapReader::ReadNonNegative(const std::string& key, double* out) {
  if (!Has(key)) return;
  *out = Number(node_[key], key);
  if (*out < 0) Fail(node_[key], "'" + key + "' must not be negative");
}

void MapReader::ReadInt(const std::string& key, int* out) {
  if (!Has(key)) return;
  try {
    *out = node_[key].as<int>();
  } catch (const YAML::Exception&) {
    Fail(node_[key], "'" + key + "' must be an integer");
  }
}

void MapReader::ReadBool(const std::string& key, bool* out) {
  if (!Has(key)) return;
  try {
    *out = node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    Fail(node_[key], "'" + key + "' must be true or false");
  }
}

void MapReader::ReadString(const std::string& key, std::string* out) {
  if (!Has(key)) return;
  if (!node_[key].IsScalar()) Fail(node_[key], "'" + key + "' must be a string");
  *out = node_[key].as<std::string>();
}

std::string MapReader::NonEmptyString(const YAML::Node& value, const std::string& key) const {
  if (!value.IsScalar() || value.as<std::string>().empty()) {
    Fail(value, "'" + key + "' must be a non-empty string");
  }
  return value.as<std::string>();
}

Eigen::Vector3d MapReader::Vector3(const YAML::Node& value, const std::string& key) const {
  if (!value.IsSequence() || value.size() != 3) Fail(value, "'" + key + "' must be [x, y, z]");
  return Eigen::Vector3d(Number(value[0], key), Number(value[1], key), Number(value[2], key));
}

std::vector<std::string> MapReader::Strings(const YAML::Node& value, const std::string& key) const {
  if (!value.IsSequence()) Fail(value, "'" + key + "' must be a list of names");
  std::vector<std::string> names;
  for (const YAML::Node& item : value) {
    if (!item.IsScalar()) Fail(item, "'" + key + "' must be a list of names");
    names.push_back(item.as<std::string>());
  }
  return names;
}

void MapReader::RejectUnknownKeys(const std::string& where) const {
  for (const auto& entry : node_) {
    std::string key = entry.first.as<std::string>();
    if (!known_.count(key)) Fail(entry.first, "unknown key '" + key + "'" + where);
  }
}

}  // namespace hbal
