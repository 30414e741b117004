// command-line overrides of a scenario's yaml ("--set KEY=VALUE"), applied before it is read.
// used by the scenario loader only (yaml-cpp stays private to this stage).
#ifndef HBAL_SCENARIO_SCENARIO_OVERRIDES_H_
#define HBAL_SCENARIO_SCENARIO_OVERRIDES_H_

#include <string>

#include <yaml-cpp/yaml.h>

namespace hbal {

// sets the node at KEY of root to VALUE (parsed as yaml). KEY is a dot path of map keys and
// list indices, e.g. pushes.0.force or controllers.1.w_c; every step but the last must exist,
// the last may add a key to a map. throws Error "--set ASSIGNMENT: ..." otherwise
void ApplyOverride(YAML::Node root, const std::string& assignment);

}  // namespace hbal

#endif  // HBAL_SCENARIO_SCENARIO_OVERRIDES_H_
