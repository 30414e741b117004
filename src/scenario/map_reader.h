// one yaml map of a scenario (or a study) read key by key: every key asked for is known, the
// rest are errors, and every error is one line "FILE:LINE: message".
#ifndef HBAL_SCENARIO_MAP_READER_H_
#define HBAL_SCENARIO_MAP_READER_H_

#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace hbal {

// "FILE:LINE: message" for a node (a node set by --set has no place in the file: "FILE: ...")
[[noreturn]] void FailAtNode(const std::string& file, const YAML::Node& at,
                             const std::string& message);

class MapReader {
 public:
  // `what` names the map in the error when node is no map ("'expect' must be a map of keys")
  MapReader(const YAML::Node& node, const std::string& file, const std::string& what);

  const std::string& file() const { return file_; }
  int line() const { return node_.Mark().line + 1; }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& message) const;
  [[noreturn]] void FailLine(int line, const std::string& message) const;

  // marks keys as known without reading them: RejectUnknownKeys can then come first
  void Allow(const std::vector<std::string>& keys);
  bool Has(const std::string& key);
  YAML::Node Get(const std::string& key);
  YAML::Node Required(const std::string& key);  // fails "missing key 'KEY'"

  // a finite number; `key` names it in the error
  double Number(const YAML::Node& value, const std::string& key) const;
  // each Read... leaves *out as it is when the key is absent
  void ReadNumber(const std::string& key, double* out);
  void ReadPositive(const std::string& key, double* out);
  void ReadNonNegative(const std::string& key, double* out);
  void ReadInt(const std::string& key, int* out);
  void ReadBool(const std::string& key, bool* out);
  void ReadString(const std::string& key, std::string* out);
  // a scalar, not empty ("'KEY' must be a non-empty string")
  std::string NonEmptyString(const YAML::Node& value, const std::string& key) const;
  Eigen::Vector3d Vector3(const YAML::Node& value, const std::string& key) const;
  std::vector<std::string> Strings(const YAML::Node& value, const std::string& key) const;

  // call last: any key not asked for is an error; `where` follows the message (" in a study")
  void RejectUnknownKeys(const std::string& where = "") const;

 private:
  YAML::Node node_;
  std::string file_;
  std::set<std::string> known_;
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_MAP_READER_H_
