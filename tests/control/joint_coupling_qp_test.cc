// the torque optimisation on a robot with a joint coupling (tests/robots/mimic_joint.xml: an
// unactuated neck that follows the waist): the coupling's force λ is an unknown of the qp, free,
// in the equation of motion; the condensed qp over (f, λ) and the full one over (θ̈, τ, f, λ) have
// the same minimiser, which keeps the coupling's acceleration and agrees with τ₀ at rest.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "control/torque_optimization.h"
#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/holding_torque.h"
#include "model/robot.h"
#include "qp/qp_backends.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::VectorXd;

class JointCouplingQpTest : public ::testing::Test {
 protected:
  JointCouplingQpTest() : robot_(Robot::Load(testing::RepoPath("tests/robots/mimic_joint.xml"))) {
    DeriveOptions options;
    options.contacts = {"left_foot", "right_foot"};
    options.order = 2;
    model_ = DeriveReducedModel(robot_, robot_.PoseQpos("stand"), options);
    feet_ = robot_.BodyIds(options.contacts);
  }

  // the terms at (qpos0, qvel) with u* and θ̈*
  TorqueProblemTerms Terms(const VectorXd& qvel, const VectorXd& u_star,
                           const VectorXd& qacc_star) {
    const mjModel* m = robot_.model();
    mjData* d = robot_.data();
    dynamics_ = ComputeConstrainedDynamics(m, d, model_.qpos0, qvel, feet_,
                                           DynamicsTerms::kEquationOfMotion);
    const std::vector<ContactSurface> soles = FindContactSurfaces(m, d, feet_);
    return {&dynamics_, ContactPointJacobian(m, d, soles), u_star, qacc_star,
            VectorXd::Constant(2, 1e-3), ContactPointCounts(soles)};
  }

  Robot robot_;
  ReducedModel model_;
  std::vector<int> feet_;
  ConstrainedDynamics dynamics_;
};

TEST_F(JointCouplingQpTest, TheCouplingForceIsAFreeUnknownOfBothForms) {
  const int n = robot_.nv(), nu = robot_.nu();
  ASSERT_EQ(n, 20);
  ASSERT_EQ(nu, 13);
  // moving and asked to lean, so that nothing vanishes by symmetry
  VectorXd qvel = VectorXd::Zero(n);
  qvel[0] = 0.05;
  qvel[6] = 0.2;  // the waist, and with it the neck
  qvel[7] = 0.1;
  VectorXd u_star(2);
  u_star << 15, -8;
  const VectorXd qacc_star = VectorXd::Constant(n, 0.3);
  const TorqueProblemTerms terms = Terms(qvel, u_star, qacc_star);
  ASSERT_EQ(dynamics_.equality_rows, 1);
  TorqueOptimizer optimizer(model_.input_map, model_.tau0, TorqueWeights{},
                            MakeQpSolver("active_set"));
  const QuadraticProgram qp = optimizer.Formulate(terms);
  const int nf = static_cast<int>(terms.corner_jacobian.rows());
  // x = (θ̈, τ, f, λ); λ has no bound, no weight and no pyramid row
  ASSERT_EQ(qp.variables(), n + nu + nf + 1);
  EXPECT_EQ(qp.A_in.rows(), 4 * nf / 3);
  EXPECT_EQ(qp.A_in.col(n + nu + nf).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(qp.H.col(n + nu + nf).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(qp.lower[n + nu + nf], -INFINITY);
  EXPECT_EQ(qp.upper[n + nu + nf], INFINITY);

  // the condensed qp (Solve) and the full one solved directly: the same minimiser, to 1e-6
  // relative (both solves to ~1e-10; the condensing's round-off is below it)
  const TorqueSolution condensed = optimizer.Solve(terms);
  ASSERT_EQ(condensed.status, QpStatus::kSolved);
  ASSERT_EQ(condensed.equality_forces.size(), 1);
  const QpSolution full = MakeQpSolver("active_set")->Solve(qp);
  ASSERT_EQ(full.status, QpStatus::kSolved);
  VectorXd x(qp.variables());
  x << condensed.qacc, condensed.tau, condensed.corner_forces, condensed.equality_forces;
  EXPECT_LE((x - full.x).norm(), 1e-6 * full.x.norm()) << (x - full.x).cwiseAbs().maxCoeff();
  EXPECT_NEAR(condensed.objective, full.objective, 1e-6 * std::abs(full.objective));

  // the equation of motion with λ and the constraint (6) with the coupling's row hold
  const ConstrainedDynamics& dyn = dynamics_;
  const VectorXd eom = dyn.M * condensed.qacc + dyn.h - dyn.St * condensed.tau -
                       terms.corner_jacobian.transpose() * condensed.corner_forces -
                       dyn.Jc.bottomRows(1).transpose() * condensed.equality_forces;
  EXPECT_LT(eom.cwiseAbs().maxCoeff(), 1e-6);  // N·m, against loads of ~500 N
  const VectorXd constraint = dyn.Jc * condensed.qacc + dyn.Jcdot_qvel;
  EXPECT_LT(constraint.cwiseAbs().maxCoeff(), 1e-8);
  // the neck accelerates as the coupling says: q̈_neck = 0.5 q̈_waist (no velocity term: linear)
  EXPECT_NEAR(condensed.qacc[7], 0.5 * condensed.qacc[6], 1e-8);
  // and λ carries a real load: the head's moment (~2 N·m) plus its acceleration's
  EXPECT_GT(std::abs(condensed.equality_forces[0]), 0.5);
}

TEST_F(JointCouplingQpTest, AtRestTheQpHoldsTheRobotAsTauZeroDoes) {
  const int n = robot_.nv();
  const TorqueProblemTerms terms =
      Terms(VectorXd::Zero(n), VectorXd::Zero(2), VectorXd::Zero(n));
  TorqueOptimizer optimizer(model_.input_map, model_.tau0, TorqueWeights{},
                            MakeQpSolver("active_set"));
  const TorqueSolution s = optimizer.Solve(terms);
  ASSERT_EQ(s.status, QpStatus::kSolved);
  const ContactTorque hold =
      ComputeHoldingTorque(robot_.model(), robot_.data(), model_.qpos0, feet_);
  // the qp buys slightly smaller forces with a small θ̈ (W_c against W_a, as for robot A; this
  // robot is lighter, its |τ₀| 16 N·m): λ within 1 % of τ₀'s (measured 0.6 %), τ within 5 % of
  // |τ₀| (measured 2.8 %, the knees' and ankles' pitch), θ̈ under 0.2 rad/s² (measured 0.1)
  EXPECT_NEAR(s.equality_forces[0], hold.equality_forces[0],
              1e-2 * std::abs(hold.equality_forces[0]));
  EXPECT_LT((s.tau - hold.tau).norm(), 5e-2 * hold.tau.norm());
  EXPECT_LT(s.qacc.cwiseAbs().maxCoeff(), 0.2);
}

}  // namespace
}  // namespace hbal
