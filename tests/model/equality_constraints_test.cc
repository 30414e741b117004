#include "model/equality_constraints.h"

#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/robot.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// a floating trunk with two arms; the second arm's hinge follows the first's:
// q_b − q_b0 = 0.5 (q_a − q_a0) + 0.2 (q_a − q_a0)² (a mimic joint, as fingers have)
std::string CoupledRobot(const std::string& equality) {
  return R"(<mujoco>
  <worldbody>
    <body name="trunk" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.15 0.2" mass="8"/>
      <body name="arm_a" pos="0 0.2 0.1"><joint name="a" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="1"/></body>
      <body name="arm_b" pos="0 -0.2 0.1"><joint name="b" type="hinge" axis="1 0 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.03" mass="1.5"/></body>
    </body>
  </worldbody>
  <equality>)" + equality + R"(</equality>
</mujoco>)";
}

const char* kCoupling = R"(<joint name="mimic" joint1="b" joint2="a" polycoef="0 0.5 0.2 0 0"/>)";

TEST(EqualityConstraintsTest, PhiMatchesTheModelWithTheCouplingEliminatedByHand) {
  Robot robot = Robot::FromXml(CoupledRobot(kCoupling), "coupled robot");
  const mjModel* m = robot.model();
  ASSERT_EQ(m->nv, 8);
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  qpos[7] = 0.4;                    // a
  qpos[8] = 0.5 * 0.4 + 0.2 * 0.16;  // b on the constraint
  const Eigen::VectorXd qvel = Eigen::VectorXd::Zero(m->nv);
  const ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, robot.data(), qpos, qvel, {});
  EXPECT_EQ(dyn.equality_rows, 1);
  ASSERT_EQ(dyn.Jc.rows(), 1);
  // by hand: the coordinates (free base, a), with b following: θ̇ = T ξ̇, T's last row
  // db/da = 0.5 + 2 · 0.2 · 0.4; then Φ = T (Tᵀ M T)⁻¹ Tᵀ (the null-space form of eq. 7)
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(8, 7);
  t.topLeftCorner(7, 7).setIdentity();
  t(7, 6) = 0.5 + 2 * 0.2 * 0.4;
  const Eigen::MatrixXd by_hand = t * (t.transpose() * dyn.M * t).inverse() * t.transpose();
  // both are products of a well-conditioned 8 x 8 system (condition ~1e3): 1e-10 is round-off
  EXPECT_LT((dyn.Phi - by_hand).lpNorm<Eigen::Infinity>(), 1e-10 * by_hand.norm());
  EXPECT_EQ(SymmetricRank(dyn.Phi), 7);
}

TEST(EqualityConstraintsTest, TheRateTermMatchesFiniteDifferences) {
  Robot robot = Robot::FromXml(CoupledRobot(kCoupling), "coupled robot");
  const mjModel* m = robot.model();
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  qpos[7] = -0.3;
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(m->nv);
  qvel[6] = 1.7;
  qvel[7] = 0.2;
  const EqualityRows rows = ComputeEqualityRows(m, qpos, qvel);
  // J̇θ̇ = d/dt (J θ̇) at fixed θ̇: central difference of J along θ̇ (the hinge dofs only)
  const double h = 1e-6;
  Eigen::VectorXd ahead = qpos, behind = qpos;
  ahead[7] += h * qvel[6];
  behind[7] -= h * qvel[6];
  const double numeric = ((ComputeEqualityRows(m, ahead, qvel).J -
                           ComputeEqualityRows(m, behind, qvel).J) * qvel)[0] / (2 * h);
  // a central difference of a quadratic: exact up to round-off of 1e-16 / 1e-6
  EXPECT_NEAR(rows.Jdot_qvel[0], numeric, 1e-8);
  EXPECT_NEAR(rows.Jdot_qvel[0], -2 * 0.2 * 1.7 * 1.7, 1e-12);
}

TEST(EqualityConstraintsTest, InactiveCouplingsAddNoRows) {
  const std::string inactive = R"(<joint joint1="b" joint2="a" active="false"/>)";
  Robot robot = Robot::FromXml(CoupledRobot(inactive), "robot");
  CheckEqualityConstraints(robot.model(), "robot");
  EXPECT_EQ(ActiveEqualityCount(robot.model()), 0);
  const Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(robot.model()->qpos0, 9);
  const ConstrainedDynamics dyn = ComputeConstrainedDynamics(
      robot.model(), robot.data(), qpos, Eigen::VectorXd::Zero(8), {});
  EXPECT_EQ(dyn.Jc.rows(), 0);
  EXPECT_EQ(SymmetricRank(dyn.Phi), 8);
}

TEST(EqualityConstraintsTest, OtherEqualityTypesAreOneErrorNamingTheConstraint) {
  const std::string weld = R"(<weld name="glue" body1="arm_a" body2="arm_b"/>)";
  Robot robot = Robot::FromXml(CoupledRobot(weld), "welded robot");
  try {
    CheckEqualityConstraints(robot.model(), "welded robot");
    FAIL() << "a weld was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("welded robot: equality constraint 'glue' is a weld constraint"),
              std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace hbal
