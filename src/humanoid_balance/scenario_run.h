// a scenario file run as `hbal run SCENARIO --no-render --set KEY=VALUE ...` runs it.
#ifndef HUMANOID_BALANCE_SCENARIO_RUN_H_
#define HUMANOID_BALANCE_SCENARIO_RUN_H_

#include <string>
#include <vector>

namespace humanoid_balance {

// runs the scenario (overrides as `key.path=value`, hbal's --set) and returns the text of its
// summary.json (docs/reference.md): verdict, expectations, fall, models, switches, timing. writes
// no file. throws Error naming the scenario's file and line, or the override, at fault
std::string RunScenario(const std::string& scenario_path,
                        const std::vector<std::string>& overrides = {});

}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_SCENARIO_RUN_H_
