// the issue's cross-check of the two qp backends on the problems of a real push run.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/active_set_qp_solver.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(QpCrossCheckTest, BothBackendsAgreeOnTheProblemsOfAShoulderPush) {
  // the paper's shoulder push on k = 5, solved by ipopt, for 0.3 s: rest, the push, and after
  const std::string path =
      (std::filesystem::temp_directory_path() / "hbal_cross_check.yaml").string();
  std::ofstream(path) << "name: cross_check\nrobot: " << testing::HumanoidPath() << R"(
duration: 0.3
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 5, solver: ipopt}
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2, point: [0, -0.17, 0.325]}
)";
  std::vector<LoggedQp> log;
  RunCallbacks callbacks;
  callbacks.qp_log = &log;
  RunScenario(LoadScenario(path), callbacks);
  ASSERT_EQ(log.size(), 300u);
  ActiveSetQpSolver active_set;
  int compared = 0;
  for (size_t i = 0; i < log.size(); ++i) {
    const LoggedQp& logged = log[i];
    ASSERT_EQ(logged.solution.status, QpStatus::kSolved) << "ipopt, step " << i;
    QpSolution s = active_set.Solve(logged.qp);
    ASSERT_EQ(s.status, QpStatus::kSolved) << "active set, step " << i;
    // the issue's tolerance: objective and solution agree to 1e-6 relative
    const double objective = logged.solution.objective;
    EXPECT_NEAR(s.objective, objective, 1e-6 * std::max(1.0, std::abs(objective))) << i;
    EXPECT_LE((s.x - logged.solution.x).norm(), 1e-6 * std::max(1.0, logged.solution.x.norm()))
        << i;
    ++compared;
  }
  EXPECT_EQ(compared, 300);
}

}  // namespace
}  // namespace hbal
