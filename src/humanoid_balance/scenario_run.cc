#include "humanoid_balance/scenario_run.h"

#include "humanoid_balance/internal.h"
#include "scenario/report.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace humanoid_balance {

std::string RunScenario(const std::string& scenario_path,
                        const std::vector<std::string>& overrides) {
  return internal::Translated([&] {
    const hbal::Scenario scenario = hbal::LoadScenario(scenario_path, overrides);
    hbal::RunCallbacks callbacks;
    callbacks.keep_trajectory = false;  // summary.json alone
    const hbal::RunResult result = hbal::RunScenario(scenario, callbacks);
    return hbal::SummaryJson(scenario, result, hbal::EvaluateExpectations(scenario, result));
  });
}

}  // namespace humanoid_balance
