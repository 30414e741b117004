// the issue's cross-check of the two qp backends on the problems of a real push run.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qp/active_set_qp_solver.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(QpCrossCheckTest, BothBackendsAgreeOnTheProblemsOfAShoulderPush) {
  // the paper's shoulder push on k = 5, solved by ipopt, for 0.3 s: rest, the push, and after
  const testing::ScopedTempDir folder("qp_cross_check");
  const std::string path = folder.Write("cross_check.yaml", "name: cross_check\nrobot: " +
                                                                testing::HumanoidPath() + R"(
duration: 0.3
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 5, solver: ipopt}
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2, point: [0, -0.17, 0.325]}
)");
  std::vector<LoggedQp> log;
  RunCallbacks callbacks;
  callbacks.qp_log = &log;
  RunScenario(LoadScenario(path), callbacks);
  ASSERT_EQ(log.size(), 300u);
  ActiveSetQpSolver active_set;
  int active = 0;  // problems whose minimiser has an inequality or a bound on its boundary
  double objective_min = 1e300, objective_max = -1e300;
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
    const QuadraticProgram& qp = logged.qp;
    const double on = 1e-6 * std::max(1.0, qp.RightHandSideScale());
    bool touching = false;
    if (qp.A_in.rows() > 0) touching = ((qp.A_in * s.x - qp.b_in).array() < on).any();
    touching = touching || ((s.x - qp.lower).array() < on).any() ||
               ((qp.upper - s.x).array() < on).any();
    if (touching) ++active;
    objective_min = std::min(objective_min, objective);
    objective_max = std::max(objective_max, objective);
  }
  // not a count of the loop's own trips: the problems compared must include the hard ones. the
  // push unloads sole corners (f_z ≥ 0 and pyramid rows on their boundary) in 136 of the 300
  // (measured); where nothing is active any two solvers of the same linear kkt system agree
  EXPECT_GE(active, 100);
  EXPECT_LE(active, 299);  // and the rest, unconstrained, are compared too
  // and they are different problems: the push moves the objective from −58 at rest to −14263
  // (measured), a factor over 200; at least 10 asked
  EXPECT_LT(objective_min, 10 * objective_max);
}

}  // namespace
}  // namespace hbal
