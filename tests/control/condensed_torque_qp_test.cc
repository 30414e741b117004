#include "control/condensed_torque_qp.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "control/balance_controller.h"
#include "control/torque_optimization.h"
#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/robot.h"
#include "qp/active_set_qp_solver.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the qps of a closed loop on the k = 5 controller: 0.3 s with 200 N at the chest from 0.1 s
// to 0.2 s, every one logged with the full problem (Formulate) and what the backend solved
std::vector<LoggedQp> RecordPush(const ControlParameters& parameters) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = 5;
  const ReducedModel model = DeriveReducedModel(robot, robot.PoseQpos("upright"), options);
  BalanceController controller(robot, model, parameters, std::make_unique<ActiveSetQpSolver>());
  std::vector<LoggedQp> log;
  controller.set_qp_log(&log);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  mju_copy(d->qpos, model.qpos0.data(), m->nq);
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  controller.Reset(d);
  const int chest = robot.BodyId("chest");
  for (int step = 0; step < 300; ++step) {
    mj_step1(m, d);
    const ControlStep control = controller.Step(d);
    mju_copy(d->ctrl, control.tau.data(), m->nu);
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    if (d->time >= 0.1 - 1e-9 && d->time < 0.2 - 1e-9) d->xfrc_applied[6 * chest] = 200;
    mj_step2(m, d);
  }
  return log;
}

TEST(CondensedTorqueQpTest, AgreesWithTheFullFormulationOnAPush) {
  const std::vector<LoggedQp> log = RecordPush(ControlParameters{});
  ASSERT_EQ(log.size(), 300u);
  ActiveSetQpSolver full;
  for (size_t i = 0; i < log.size(); ++i) {
    const LoggedQp& logged = log[i];
    // the condensed qp: the 24 corner forces, only the friction pyramids and f_z ≥ 0
    ASSERT_EQ(logged.solved.variables(), 24) << i;
    EXPECT_EQ(logged.solved.A_eq.rows(), 0) << i;
    ASSERT_EQ(logged.solution.status, QpStatus::kSolved) << i;
    const QpSolution s = full.Solve(logged.qp);
    ASSERT_EQ(s.status, QpStatus::kSolved) << i;
    // the expanded solution meets eqs. (4), (6) and the pyramids of the full qp
    const double scale = 1 + logged.qp.RightHandSideScale();
    EXPECT_LE(logged.qp.Violation(logged.solution.x), 1e-9 * scale) << i;
    // and is its minimiser: the cross-check's 1e-6 relative
    const double objective = s.objective;
    EXPECT_NEAR(logged.solution.objective, objective, 1e-6 * std::max(1.0, std::abs(objective)))
        << i;
    EXPECT_NEAR(logged.qp.Objective(logged.solution.x), logged.solution.objective,
                1e-9 * std::max(1.0, std::abs(objective)))
        << i;
    EXPECT_LE((logged.solution.x - s.x).norm(), 1e-6 * std::max(1.0, s.x.norm())) << i;
  }
}

TEST(CondensedTorqueQpTest, TorqueLimitsPastTheCondensedAnswerUseTheFullFormulation) {
  // |τ| ≤ 40 N·m, which the 200 N push's ankles need more than at some steps (118 N·m at most
  // unbounded): those steps solve the full qp, which has the bound; the others keep the
  // condensed answer, which is within it. every logged τ is within the bound
  ControlParameters parameters;
  parameters.torque_limit = 40;
  const std::vector<LoggedQp> log = RecordPush(parameters);
  ASSERT_EQ(log.size(), 300u);
  int full = 0, condensed = 0;
  for (const LoggedQp& logged : log) {
    ASSERT_EQ(logged.solution.status, QpStatus::kSolved);
    const bool is_full = logged.solved.variables() == logged.qp.variables();
    (is_full ? full : condensed)++;
    const int n = logged.qp.A_eq.cols() - 32 - 24;  // x = (θ̈, τ 32, f 24)
    // (the qp's own τ, within its backend's 1e-9 relative of the bound)
    EXPECT_LE(logged.solution.x.segment(n, 32).cwiseAbs().maxCoeff(), 40.0 * (1 + 1e-9));
  }
  EXPECT_GT(full, 0);
  EXPECT_GT(condensed, 0);
}

TEST(CondensedTorqueQpTest, ANewInputMapIsTakenAtOnce) {
  // B̃ = ÛᵀSᵀD⁻¹ is made again only when ÛᵀSᵀ's bytes change: the qp formulated after another
  // input map must be a fresh formulation's, to the bit (and differ from the first map's, or
  // the comparison would not show a kept B̃)
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  const Eigen::VectorXd qpos = robot.PoseQpos("upright");
  const Eigen::VectorXd qvel = Eigen::VectorXd::Zero(m->nv);
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, robot.data(), qpos, qvel, feet);
  const std::vector<ContactSurface> surfaces = FindContactSurfaces(m, robot.data(), feet);
  TorqueProblemTerms terms;
  terms.dynamics = &dyn;
  terms.corner_jacobian = ContactPointJacobian(m, robot.data(), surfaces);
  terms.u_star = Eigen::VectorXd::LinSpaced(5, -1, 1);
  terms.qacc_star = Eigen::VectorXd::LinSpaced(m->nv, -0.5, 0.5);
  terms.w_c = Eigen::VectorXd::Constant(2, 1e-3);
  terms.contact_points = ContactPointCounts(surfaces);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd first(5, m->nu), second(5, m->nu);
  for (int i = 0; i < first.size(); ++i) first.data()[i] = normal(rng);
  for (int i = 0; i < second.size(); ++i) second.data()[i] = normal(rng);
  const Eigen::VectorXd tau0 = Eigen::VectorXd::Zero(m->nu);
  const TorqueWeights weights;
  CondensedTorqueQp kept, fresh, other;
  ASSERT_TRUE(kept.Formulate(terms, first, tau0, weights));
  ASSERT_TRUE(kept.Formulate(terms, second, tau0, weights));
  ASSERT_TRUE(fresh.Formulate(terms, second, tau0, weights));
  ASSERT_TRUE(other.Formulate(terms, first, tau0, weights));
  EXPECT_TRUE(kept.qp().H == fresh.qp().H);
  EXPECT_TRUE(kept.qp().g == fresh.qp().g);
  EXPECT_FALSE(other.qp().H == fresh.qp().H);
}

}  // namespace
}  // namespace hbal
