#include "scenario/solver_check.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "qp/active_set_qp_solver.h"
#include "scenario/run_setup.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

RunResult RunPush(const std::string& name, const std::string& extra) {
  const testing::ScopedTempDir folder("solver_check");
  const std::string path = folder.Write(name + ".yaml", "name: " + name + "\nrobot: " +
                                                            testing::HumanoidPath() + R"(
duration: 0.3
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2)" +
                                                            extra + R"(}
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2}
)");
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
  EXPECT_EQ(r.timing.control_us.count(), 297);
}

TEST(SolverCheckTest, AnIpoptControllerIsCheckedByTheActiveSet) {
  const RunResult r = RunPush("solver_check_ipopt", ", solver: ipopt");
  ASSERT_EQ(r.solver_check.solvers.size(), 1u);
  EXPECT_EQ(r.solver_check.solvers[0], "active_set");
  EXPECT_EQ(r.solver_check.us.size(), 3u);
  EXPECT_LE(r.solver_check.max_objective_difference, 1e-6);
}

TEST(SolverCheckTest, ZeroTurnsItOff) {
  const testing::ScopedTempDir folder("solver_check");
  const std::string path = folder.Write("off.yaml", "name: off\nrobot: " +
                                                        testing::HumanoidPath() + R"(
duration: 0.05
solver_check: 0
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2}
)");
  const RunResult r = RunScenario(LoadScenario(path));
  EXPECT_TRUE(r.solver_check.us.empty());
  EXPECT_EQ(r.timing.control_us.count(), 50);
}

// minimise ½|x − (2, 1)|² with x₁ + x₂ = 1 and x ≥ 0: the minimiser (1, 0) by hand, objective
// ½(1 + 1) − ½·5 = −1.5 in the form ½xᵀx + gᵀx (g = −(2, 1)), one bound active
QuadraticProgram HandProblem() {
  QuadraticProgram qp;
  qp.H = Eigen::Matrix2d::Identity();
  qp.g = Eigen::Vector2d(-2, -1);
  qp.A_eq = Eigen::RowVector2d(1, 1);
  qp.b_eq = Eigen::VectorXd::Constant(1, 1.0);
  qp.A_in = Eigen::MatrixXd::Zero(0, 2);
  qp.b_in = Eigen::VectorXd::Zero(0);
  qp.lower = Eigen::Vector2d::Zero();
  qp.upper = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  return qp;
}

// a logged step as the controller's backend (ipopt here) would leave it, with its answer x
LoggedQp Logged(const QuadraticProgram& qp, const Eigen::VectorXd& x) {
  LoggedQp logged;
  logged.qp = qp;
  logged.solved = qp;
  logged.solution.status = QpStatus::kSolved;
  logged.solution.x = x;
  logged.solution.objective = qp.Objective(x);
  return logged;
}

TEST(SolverCheckTest, TheHandProblemIsWhatTheOtherTestsAssume) {
  ActiveSetQpSolver solver;
  const QpSolution s = solver.Solve(HandProblem());
  ASSERT_EQ(s.status, QpStatus::kSolved);
  // the active set ends on the exact vertex: rounding only
  EXPECT_LE((s.x - Eigen::Vector2d(1, 0)).norm(), 1e-12);
  EXPECT_NEAR(s.objective, -1.5, 1e-12);
}

TEST(SolverCheckTest, AnAgreeingAnswerRecordsNoDifference) {
  SolverCheck check(&MakeSolver, 0.1, 0.001);
  check.Check("ipopt", Logged(HandProblem(), Eigen::Vector2d(1, 0)));
  const SolverCheckResult& r = check.result();
  ASSERT_EQ(r.solvers.size(), 1u);
  EXPECT_EQ(r.solvers[0], "active_set");
  EXPECT_EQ(r.us.size(), 1u);
  EXPECT_EQ(r.failed, 0);
  EXPECT_LE(r.max_solution_difference, 1e-12);
  EXPECT_LE(r.max_objective_difference, 1e-12);
}

TEST(SolverCheckTest, ADisagreementIsRecordedWithItsSize) {
  // the controller's backend answered (0.7, 0.3): feasible, but 0.3·√2 from the minimiser
  SolverCheck check(&MakeSolver, 0.1, 0.001);
  const QuadraticProgram qp = HandProblem();
  const Eigen::Vector2d wrong(0.7, 0.3);
  check.Check("ipopt", Logged(qp, wrong));
  const SolverCheckResult& r = check.result();
  EXPECT_EQ(r.failed, 0);
  // |x − x*| / max(1, |x|) = 0.4243 / 1 and |f(x) − f*| / max(1, |f(x)|): f(x) = −1.41, so
  // 0.09 / 1.41; each by hand, to the check solve's rounding
  EXPECT_NEAR(r.max_solution_difference, 0.3 * std::sqrt(2.0), 1e-12);
  const double objective = qp.Objective(wrong);
  EXPECT_NEAR(objective, -1.41, 1e-12);
  EXPECT_NEAR(r.max_objective_difference, 0.09 / 1.41, 1e-12);
  // a later agreeing check keeps the largest difference seen
  check.Check("ipopt", Logged(qp, Eigen::Vector2d(1, 0)));
  EXPECT_NEAR(check.result().max_solution_difference, 0.3 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(check.result().us.size(), 2u);
  EXPECT_EQ(check.result().solvers.size(), 1u);  // one checker, made once
}

TEST(SolverCheckTest, AProblemTheOtherBackendCannotSolveCountsAsFailed) {
  // logged as solved, but x ≥ 0 with x₁ + x₂ = −1 is empty: the active set says infeasible
  QuadraticProgram qp = HandProblem();
  qp.b_eq[0] = -1;
  SolverCheck check(&MakeSolver, 0.1, 0.001);
  check.Check("ipopt", Logged(qp, Eigen::Vector2d(-0.5, -0.5)));
  EXPECT_EQ(check.result().failed, 1);
  EXPECT_EQ(check.result().max_solution_difference, 0.0);
}

TEST(SolverCheckTest, AnUnsolvedStepIsNotChecked) {
  SolverCheck check(&MakeSolver, 0.1, 0.001);
  LoggedQp logged = Logged(HandProblem(), Eigen::Vector2d(0.7, 0.3));
  logged.solution.status = QpStatus::kFailed;
  check.Check("ipopt", logged);
  EXPECT_TRUE(check.result().us.empty());
  EXPECT_TRUE(check.result().solvers.empty());
  EXPECT_EQ(check.result().max_solution_difference, 0.0);
}

}  // namespace
}  // namespace hbal
