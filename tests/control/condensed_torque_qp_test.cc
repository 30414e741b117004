#include "control/condensed_torque_qp.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "control/active_set_qp_solver.h"
#include "control/balance_controller.h"
#include "control/torque_optimization.h"
#include "model/robot.h"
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

TEST(CondensedTorqueQpTest, TorqueLimitsUseTheFullFormulation) {
  ControlParameters parameters;
  parameters.torque_limit = 1000;
  const std::vector<LoggedQp> log = RecordPush(parameters);
  ASSERT_EQ(log.size(), 300u);
  for (const LoggedQp& logged : log) {
    EXPECT_EQ(logged.solved.variables(), logged.qp.variables());
    EXPECT_EQ(logged.solution.status, QpStatus::kSolved);
  }
}

}  // namespace
}  // namespace hbal
