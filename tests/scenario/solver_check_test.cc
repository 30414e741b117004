#include "scenario/solver_check.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "test_paths.h"

namespace hbal {
namespace {

RunResult RunPush(const std::string& name, const std::string& extra) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("hbal_" + name + ".yaml")).string();
  std::ofstream(path) << "name: " << name << "\nrobot: " << testing::HumanoidPath() << R"(
duration: 0.3
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2)"
                      << extra << R"(}
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2}
)";
  return RunScenario(LoadScenario(path));
}

TEST(SolverCheckTest, DueEveryPeriodFromTheFirstStep) {
  SolverCheck check(nullptr, 0.1, 0.001);
  EXPECT_TRUE(check.Due(0));
  EXPECT_FALSE(check.Due(1));
  EXPECT_FALSE(check.Due(99));
  EXPECT_TRUE(check.Due(100));
  SolverCheck off(nullptr, 0, 0.001);
  EXPECT_FALSE(off.Due(0));
}

TEST(SolverCheckTest, IpoptAgreesWithTheActiveSetOnARunsProblems) {
  // the default 0.1 s over 0.3 s: steps 0, 100 and 200 (rest, the push, right after it)
  const RunResult r = RunPush("solver_check", "");
  const SolverCheckResult& c = r.solver_check;
  ASSERT_EQ(c.solvers.size(), 1u);
  EXPECT_EQ(c.solvers[0], "ipopt");
  EXPECT_EQ(c.us.size(), 3u);
  EXPECT_EQ(c.failed, 0);
  // the issue's cross-check tolerance: objective and solution to 1e-6 relative
  EXPECT_LE(c.max_objective_difference, 1e-6);
  EXPECT_LE(c.max_solution_difference, 1e-6);
  for (double us : c.us) EXPECT_GT(us, 0);
  // the checked steps are left out of the controller's timing
  EXPECT_EQ(r.timing.control_us.size(), 297u);
}

TEST(SolverCheckTest, AnIpoptControllerIsCheckedByTheActiveSet) {
  const RunResult r = RunPush("solver_check_ipopt", ", solver: ipopt");
  ASSERT_EQ(r.solver_check.solvers.size(), 1u);
  EXPECT_EQ(r.solver_check.solvers[0], "active_set");
  EXPECT_EQ(r.solver_check.us.size(), 3u);
  EXPECT_LE(r.solver_check.max_objective_difference, 1e-6);
}

TEST(SolverCheckTest, ZeroTurnsItOff) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "hbal_solver_check_off.yaml").string();
  std::ofstream(path) << "name: off\nrobot: " << testing::HumanoidPath() << R"(
duration: 0.05
solver_check: 0
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2}
)";
  const RunResult r = RunScenario(LoadScenario(path));
  EXPECT_TRUE(r.solver_check.us.empty());
  EXPECT_EQ(r.timing.control_us.size(), 50u);
}

}  // namespace
}  // namespace hbal
