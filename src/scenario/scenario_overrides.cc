#include "scenario/scenario_overrides.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "model/util/error.h"
#include "model/util/utf8.h"

namespace hbal {
namespace {

std::vector<std::string> Split(const std::string& key) {
  std::vector<std::string> parts(1);
  for (char c : key) {
    if (c == '.') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

bool IsIndex(const std::string& part) {
  if (part.empty() || part.size() > 6) return false;
  for (char c : part) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// a value needs a few nodes and levels; an alias used over and over, or inside its own anchor
// (`&a [*a]`), would be copied for ever
constexpr long kMaxValues = 10000;
constexpr int kMaxDepth = 64;

// a copy of n built node by node, so that it has no mark (no line in a file)
YAML::Node Unmarked(const YAML::Node& n, long* budget, int depth = 0) {
  if (--*budget < 0 || depth > kMaxDepth) {
    throw Error("the value holds more than " + std::to_string(kMaxValues) +
                " values or nests deeper than " + std::to_string(kMaxDepth) +
                " (an alias repeated or inside its own anchor?)");
  }
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return YAML::Node(n.Scalar());
    case YAML::NodeType::Sequence: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const YAML::Node& item : n) out.push_back(Unmarked(item, budget, depth + 1));
      return out;
    }
    case YAML::NodeType::Map: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& entry : n) {
        // the file's keys are checked so by the loader: a name, once
        if (!entry.first.IsScalar()) throw Error("a key must be a name, not a list or a map");
        if (out[entry.first.Scalar()]) {
          throw Error("key '" + entry.first.Scalar() + "' given twice");
        }
        out[entry.first.Scalar()] = Unmarked(entry.second, budget, depth + 1);
      }
      return out;
    }
    default:
      return YAML::Node();
  }
}

// the key with its first `*` step replaced by each index of the list there ("controllers.*.w_u"
// gives controllers.0.w_u, controllers.1.w_u, ...); empty when the key has no `*`
std::vector<std::string> ExpandWildcard(const YAML::Node& root, const std::vector<std::string>& parts,
                                        const std::string& where) {
  const auto star = std::find(parts.begin(), parts.end(), "*");
  if (star == parts.end()) return {};
  YAML::Node node = root;
  std::string path;
  for (auto part = parts.begin(); part != star; ++part) {
    path += (path.empty() ? "" : ".") + *part;
    node.reset(node.IsSequence() && IsIndex(*part) && std::stoul(*part) < node.size()
                   ? node[std::stoul(*part)]
                   : node.IsMap() && node[*part] ? node[*part] : YAML::Node());
    if (!node.IsDefined() || node.IsNull()) throw Error(where + ": no '" + path + "' to expand");
  }
  if (!node.IsSequence()) {
    throw Error(where + ": '*' stands for every entry of a list; '" + path + "' is no list");
  }
  std::vector<std::string> keys;
  for (size_t index = 0; index < node.size(); ++index) {
    std::string key;
    for (auto part = parts.begin(); part != parts.end(); ++part) {
      key += (key.empty() ? "" : ".") + (part == star ? std::to_string(index) : *part);
    }
    keys.push_back(key);
  }
  return keys;
}

}  // namespace

void ApplyOverride(YAML::Node root, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  // summary.json lists the overrides: json is utf-8
  if (!IsValidUtf8(assignment)) throw Error(where + ": not valid UTF-8");
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) throw Error(where + ": expected KEY=VALUE");
  const std::vector<std::string> parts = Split(assignment.substr(0, equals));
  const std::vector<std::string> expanded = ExpandWildcard(root, parts, where);
  if (!expanded.empty() || std::find(parts.begin(), parts.end(), "*") != parts.end()) {
    for (const std::string& key : expanded) {
      ApplyOverride(root, key + assignment.substr(equals));
    }
    return;
  }
  YAML::Node value;
  long budget = kMaxValues;
  try {
    value = Unmarked(YAML::Load(assignment.substr(equals + 1)), &budget);
  } catch (const YAML::Exception& e) {
    throw Error(where + ": the value is not yaml: " + e.msg);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  std::string path;
  YAML::Node node = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw Error(where + ": an empty step in the key");
    const bool last = i + 1 == parts.size();
    const std::string here = path.empty() ? "the scenario" : "'" + path + "'";
    path += (path.empty() ? "" : ".") + part;
    if (node.IsSequence()) {
      if (!IsIndex(part)) throw Error(where + ": " + here + " is a list: '" + part +
                                      "' is no index");
      const size_t index = std::stoul(part);
      if (index >= node.size()) {
        throw Error(where + ": " + here + " has " + std::to_string(node.size()) +
                    " entries, no " + part);
      }
      if (last) {
        node[index] = value;
        return;
      }
      node.reset(node[index]);
    } else if (node.IsMap()) {
      if (last) {
        node[part] = value;
        return;
      }
      if (!node[part]) throw Error(where + ": " + here + " has no key '" + part + "'");
      node.reset(node[part]);
    } else {
      throw Error(where + ": " + here + " holds a value, not keys");
    }
  }
}

}  // namespace hbal
