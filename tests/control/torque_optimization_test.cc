#include "control/torque_optimization.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/robot.h"
#include "qp/active_set_qp_solver.h"
#include "qp/ipopt_qp_solver.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::VectorXd;

class TorqueOptimizationTest : public ::testing::Test {
 protected:
  TorqueOptimizationTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    DeriveOptions options;
    options.contacts = {"left_foot", "right_foot"};
    options.order = 5;
    model_ = DeriveReducedModel(robot_, robot_.PoseQpos("upright"), options);
    bodies_ = robot_.BodyIds(options.contacts);
  }

  // the problem at (qpos, qvel) with the given u* and θ̈*
  TorqueSolution Solve(const VectorXd& qpos, const VectorXd& qvel, const VectorXd& u_star,
                       const VectorXd& qacc_star, QuadraticProgram* qp = nullptr,
                       const TorqueWeights& weights = {},
                       std::unique_ptr<QpSolver> solver = std::make_unique<IpoptQpSolver>()) {
    mjData* d = robot_.data();
    dynamics_ = ComputeConstrainedDynamics(robot_.model(), d, qpos, qvel, bodies_);
    const std::vector<ContactSurface> soles = FindContactSurfaces(robot_.model(), d, bodies_);
    TorqueProblemTerms terms{&dynamics_, ContactPointJacobian(robot_.model(), d, soles), u_star,
                             qacc_star, VectorXd::Constant(2, 1e-3), ContactPointCounts(soles)};
    TorqueOptimizer optimizer(model_.input_map, model_.tau0, weights, std::move(solver));
    if (qp) *qp = optimizer.Formulate(terms);
    corner_jacobian_ = terms.corner_jacobian;
    return optimizer.Solve(terms);
  }

  // every constraint of eqs. (4), (6) and the friction pyramid, checked on the solution
  void ExpectPhysical(const TorqueSolution& s) {
    const ConstrainedDynamics& dyn = dynamics_;
    const VectorXd eom = dyn.M * s.qacc + dyn.h - dyn.St * s.tau -
                         corner_jacobian_.transpose() * s.corner_forces;
    // the bound: the equation of motion to 1e-6 (forces are ~300 N per foot)
    EXPECT_LT(eom.cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((dyn.Jc * s.qacc + dyn.Jcdot_qvel).cwiseAbs().maxCoeff(), 1e-6);
    for (int c = 0; c < s.corner_forces.size() / 3; ++c) {
      const Eigen::Vector3d f = s.corner_forces.segment<3>(3 * c);
      // interior-point solutions sit on active bounds to about the solver's tolerance
      EXPECT_GE(f.z(), -1e-7) << "corner " << c;
      EXPECT_LE(std::abs(f.x()), f.z() + 1e-7) << "corner " << c;
      EXPECT_LE(std::abs(f.y()), f.z() + 1e-7) << "corner " << c;
    }
  }

  Robot robot_;
  ReducedModel model_;
  std::vector<int> bodies_;
  ConstrainedDynamics dynamics_;
  Eigen::MatrixXd corner_jacobian_;
};

TEST_F(TorqueOptimizationTest, StandingStillGivesTheHoldingTorque) {
  const VectorXd qpos = model_.qpos0;
  TorqueSolution s = Solve(qpos, VectorXd::Zero(robot_.nv()), VectorXd::Zero(5),
                           VectorXd::Zero(robot_.nv()));
  ASSERT_EQ(s.status, QpStatus::kSolved);
  ExpectPhysical(s);
  // τ₀ is the least-norm-force holding torque. θ̈ is free in the qp, so W_c fᵀf (≈ 20 at 600 N)
  // buys slightly smaller forces with a small acceleration against W_a θ̈ᵀθ̈ (measured: 0.2% of
  // |τ₀|). "close" here is within 1% of |τ₀|, θ̈ within 0.2 rad/s², vertical force within 0.1%
  EXPECT_GT(model_.tau0.norm(), 10.0);
  EXPECT_LT((s.tau - model_.tau0).norm(), 1e-2 * model_.tau0.norm());
  EXPECT_LT(s.qacc.cwiseAbs().maxCoeff(), 0.2);
  double weight = robot_.TotalMass() * 9.81, fz = 0;
  for (int c = 0; c < s.corner_forces.size() / 3; ++c) fz += s.corner_forces[3 * c + 2];
  EXPECT_NEAR(fz, weight, 1e-3 * weight);
  // and the reduced input it applies is near u* = 0: within 1% of |ÛᵀSᵀτ₀|
  const VectorXd u = model_.input_map * (s.tau - model_.tau0);
  EXPECT_LT(u.norm(), 1e-2 * (model_.input_map * model_.tau0).norm());
}

TEST_F(TorqueOptimizationTest, LargeDemandsStayWithinContactLimits) {
  // a demand far beyond what the soles can take: lean forward hard, while moving
  VectorXd qvel = VectorXd::Zero(robot_.nv());
  qvel[0] = 0.05;
  VectorXd u_star = VectorXd::Zero(5);
  u_star[0] = 400;
  u_star[1] = -200;
  VectorXd qacc_star = VectorXd::Constant(robot_.nv(), 2.0);
  TorqueSolution s = Solve(model_.qpos0, qvel, u_star, qacc_star);
  ASSERT_EQ(s.status, QpStatus::kSolved);
  ExpectPhysical(s);
  // some corner is at f_z ≈ 0: the demand is clipped by the floor, not met
  double lowest = 1e9;
  for (int c = 0; c < s.corner_forces.size() / 3; ++c) {
    lowest = std::min(lowest, s.corner_forces[3 * c + 2]);
  }
  EXPECT_LT(lowest, 1e-3);
  const VectorXd u = model_.input_map * (s.tau - model_.tau0);
  EXPECT_GT((u - u_star).norm(), 1.0);
}

TEST_F(TorqueOptimizationTest, ReducedInputFollowsASmallDemand) {
  // a small u* in the lean mode with θ̈* = 0: the qp trades Z_u against Z_a, and the applied u
  // points the way u* does (cosine > 0.9: the modes are nearly decoupled)
  VectorXd u_star = VectorXd::Zero(5);
  u_star[0] = 2.0;
  TorqueSolution s = Solve(model_.qpos0, VectorXd::Zero(robot_.nv()), u_star,
                           VectorXd::Zero(robot_.nv()));
  ASSERT_EQ(s.status, QpStatus::kSolved);
  ExpectPhysical(s);
  const VectorXd u = model_.input_map * (s.tau - model_.tau0);
  EXPECT_GT(u.dot(u_star) / (u.norm() * u_star.norm()), 0.9);
}

TEST_F(TorqueOptimizationTest, TorqueBoundsHoldAndGiveTheBoundedMinimiser) {
  // a lean forward demand whose unbounded answer takes every ankle pitch past 40 % of its
  // torque: bounded there (and every actuator to ±200 N·m), each backend keeps the bounds and
  // both give the bounded problem's minimiser (the other backend's, to 1e-6 relative)
  VectorXd u_star = VectorXd::Zero(5);
  u_star[0] = 60;
  const VectorXd zero = VectorXd::Zero(robot_.nv());
  const TorqueSolution free = Solve(model_.qpos0, zero, u_star, zero);
  ASSERT_EQ(free.status, QpStatus::kSolved);
  TorqueWeights weights;
  weights.tau_lower = VectorXd::Constant(robot_.nu(), -200);
  weights.tau_upper = VectorXd::Constant(robot_.nu(), 200);
  std::vector<int> ankles;
  for (const char* name : {"left_ankle_pitch", "right_ankle_pitch"}) {
    const int i = mj_name2id(robot_.model(), mjOBJ_ACTUATOR, name);
    ankles.push_back(i);
    weights.tau_lower[i] = -0.4 * std::abs(free.tau[i]);
    weights.tau_upper[i] = 0.4 * std::abs(free.tau[i]);
  }
  const TorqueSolution ipopt = Solve(model_.qpos0, zero, u_star, zero, nullptr, weights);
  const TorqueSolution active = Solve(model_.qpos0, zero, u_star, zero, nullptr, weights,
                                      std::make_unique<ActiveSetQpSolver>());
  for (const TorqueSolution* s : {&ipopt, &active}) {
    ASSERT_EQ(s->status, QpStatus::kSolved);
    ExpectPhysical(*s);
    // within the bounds exactly: the solution is clamped onto them
    for (int i = 0; i < robot_.nu(); ++i) {
      EXPECT_LE(s->tau[i], weights.tau_upper[i]) << i;
      EXPECT_GE(s->tau[i], weights.tau_lower[i]) << i;
    }
    // the ankles sit at their bounds
    for (int i : ankles) EXPECT_NEAR(std::abs(s->tau[i]), weights.tau_upper[i], 1e-6) << i;
  }
  EXPECT_LT((ipopt.tau - active.tau).norm(), 1e-6 * std::max(1.0, active.tau.norm()));
  // and a bound the answer does not reach changes nothing: the unbounded answer, to 1e-9
  weights.tau_lower.setConstant(-1e4);
  weights.tau_upper.setConstant(1e4);
  const TorqueSolution loose = Solve(model_.qpos0, zero, u_star, zero, nullptr, weights,
                                     std::make_unique<ActiveSetQpSolver>());
  const TorqueSolution unbounded = Solve(model_.qpos0, zero, u_star, zero, nullptr, {},
                                         std::make_unique<ActiveSetQpSolver>());
  EXPECT_TRUE(loose.tau == unbounded.tau);
}

TEST_F(TorqueOptimizationTest, FormulationSizes) {
  QuadraticProgram qp;
  Solve(model_.qpos0, VectorXd::Zero(robot_.nv()), VectorXd::Zero(5), VectorXd::Zero(robot_.nv()),
        &qp);
  // x = (θ̈ 38, τ 32, f 2 feet x 4 corners x 3 = 24); eq. (4) 38 rows and eq. (6) 12 rows;
  // 4 pyramid faces per corner
  EXPECT_EQ(qp.variables(), 38 + 32 + 24);
  EXPECT_EQ(qp.A_eq.rows(), 38 + 12);
  EXPECT_EQ(qp.A_in.rows(), 4 * 8);
  EXPECT_NO_THROW(ValidateQuadraticProgram(qp));
}

}  // namespace
}  // namespace hbal
