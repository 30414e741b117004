#include "model/holding_torque.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/pose/pose_ik.h"
#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::VectorXd;

class HoldingTorqueTest : public ::testing::Test {
 protected:
  HoldingTorqueTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    both_feet_ = robot_.BodyIds({"left_foot", "right_foot"});
    upright_ = robot_.PoseQpos("upright");
  }
  Robot robot_;
  std::vector<int> both_feet_;
  VectorXd upright_;
};

TEST_F(HoldingTorqueTest, SatisfiesEquationEightAndCarriesTheWeight) {
  ContactTorque hold =
      ComputeHoldingTorque(robot_.model(), robot_.data(), upright_, both_feet_);
  // eq. (8) holds exactly by construction; 1e-9 rad/s² is round-off
  EXPECT_LE(hold.acceleration_residual, 1e-9);
  double weight = robot_.TotalMass() * 9.81;
  double vertical = 0;
  for (int c = 0; c < hold.corner_forces.size() / 3; ++c) vertical += hold.corner_forces[3 * c + 2];
  EXPECT_NEAR(vertical, weight, 1e-6 * weight);
  EXPECT_TRUE(hold.FloorCanHold()) << "min corner fz " << hold.min_normal_force
                                   << ", friction ratio " << hold.max_friction_ratio;
}

TEST_F(HoldingTorqueTest, ReportsWhenOneFootCannotHoldTheUprightPose) {
  // on the left foot alone the com of the symmetric pose is beside the sole: the corner
  // forces that hold it must pull on the inner edge, which a floor cannot do
  ContactTorque hold = ComputeHoldingTorque(robot_.model(), robot_.data(), upright_,
                                            robot_.BodyIds({"left_foot"}));
  EXPECT_LE(hold.acceleration_residual, 1e-9);
  EXPECT_LT(hold.min_normal_force, 0);
  EXPECT_FALSE(hold.FloorCanHold());
}

TEST_F(HoldingTorqueTest, MujocoBarelyAcceleratesOnTheFloorUnderTauZero) {
  ContactTorque hold =
      ComputeHoldingTorque(robot_.model(), robot_.data(), upright_, both_feet_);
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  mj_resetData(m, d);
  Eigen::Map<VectorXd>(d->qpos, m->nq) = upright_;
  Eigen::Map<VectorXd>(d->ctrl, m->nu) = hold.tau;
  mj_forward(m, d);
  ASSERT_EQ(d->ncon, 8);
  // mujoco's soft contacts share the load among the eight corners by their own rule, not by
  // ours, and the keyframe height is settled to 1 µm (0.18 N of 589 N left over); measured
  // 0.004 rad/s² at most, bound 0.02
  double largest = Eigen::Map<VectorXd>(d->qacc, m->nv).cwiseAbs().maxCoeff();
  EXPECT_LE(largest, 0.02) << "rad/s² or m/s²";
}

TEST_F(HoldingTorqueTest, OpenLoopHoldForATenthOfASecondMovesNoJointMuch) {
  ContactTorque hold =
      ComputeHoldingTorque(robot_.model(), robot_.data(), upright_, both_feet_);
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  mj_resetData(m, d);
  Eigen::Map<VectorXd>(d->qpos, m->nq) = upright_;
  for (int step = 0; step < 100; ++step) {
    Eigen::Map<VectorXd>(d->ctrl, m->nu) = hold.tau;
    mj_step(m, d);
  }
  VectorXd dq(m->nv);
  mj_differentiatePos(m, dq.data(), 1.0, upright_.data(), d->qpos);
  // with the residual acceleration a ≤ 0.02 above, |Δθ| ≈ a t² / 2 ≤ 1e-4 over 0.1 s.
  // measured 1.8e-6 rad and 1e-7 m. (open loop the pose is unstable: by 1 s it falls)
  EXPECT_LE(dq.tail(32).cwiseAbs().maxCoeff(), 1e-4) << "rad";
  EXPECT_LE(dq.head(3).norm(), 1e-5) << "m";
}

// with the com 0.11 m to the left (3 cm inside the left sole's outer edge) the least-norm corner
// forces would pull on the right sole's outer corners; the rule then takes the least-norm forces
// inside the friction pyramids, which a floor can give
TEST_F(HoldingTorqueTest, ComNearASoleEdgeStillGetsForcesTheFloorCanGive) {
  PoseSpec spec;
  spec.com_shift = Eigen::Vector3d(0, 0.11, 0);
  const VectorXd pose = SolvePoseIk(robot_, spec).qpos;
  ContactTorque hold = ComputeHoldingTorque(robot_.model(), robot_.data(), pose, both_feet_);
  EXPECT_TRUE(hold.FloorCanHold());
  EXPECT_GE(hold.min_normal_force, 0.0);
  // the balance rows hold to 1e-8 relative (the weighting of the non-negative least squares):
  // a residual acceleration of a few 1e-6 rad/s², far below what moves the robot in 5 s
  EXPECT_LE(hold.acceleration_residual, 1e-5);
  // all the weight is carried, by the left foot mostly
  double fz = 0, left = 0;
  for (int c = 0; c < hold.corner_forces.size() / 3; ++c) {
    fz += hold.corner_forces[3 * c + 2];
    if (c < 4) left += hold.corner_forces[3 * c + 2];
  }
  const double weight = robot_.TotalMass() * 9.81;
  EXPECT_NEAR(fz, weight, 1e-6 * weight);
  EXPECT_GT(left, 0.8 * weight);
}

// the test robots whose feet are not boxes (tests/robots/): 4 and 6 contact points a sole; the
// floor holds τ₀ (every point pushing, inside its pyramid) and eq. (8) holds to round-off
TEST(HoldingTorqueShapesTest, CapsuleAndMeshFeetHoldTheStandingPose) {
  for (const std::string name : {"capsule_feet", "mesh_feet"}) {
    SCOPED_TRACE(name);
    Robot robot = Robot::Load(testing::RepoPath("tests/robots/" + name + ".xml"));
    const ContactTorque hold = ComputeHoldingTorque(robot.model(), robot.data(),
                                                    robot.PoseQpos("stand"),
                                                    robot.BodyIds({"left_foot", "right_foot"}));
    const int points = name == "mesh_feet" ? 6 : 4;
    ASSERT_EQ(hold.surfaces.size(), 2u);
    EXPECT_EQ(hold.surfaces[0].size(), points);
    EXPECT_EQ(hold.corner_forces.size(), 3 * 2 * points);
    EXPECT_LE(hold.acceleration_residual, 1e-9);  // measured 5e-13 and 2e-13
    EXPECT_TRUE(hold.FloorCanHold());
    EXPECT_GT(hold.min_normal_force, 1.0);  // N: every point pushes (measured 43 and 18)
    double fz = 0;
    for (int c = 0; c < hold.corner_forces.size() / 3; ++c) fz += hold.corner_forces[3 * c + 2];
    EXPECT_NEAR(fz, robot.TotalMass() * 9.81, 1e-6 * robot.TotalMass() * 9.81);
  }
}

// tests/robots/mimic_joint.xml: an unactuated neck coupled to the waist, q_neck = 0.5 q_waist.
// τ₀ holds the pose with the coupling's force λ in the balance: eq. (8) to round-off, the whole
// equation of motion at rest h = Sᵀτ₀ + J_pᵀf + J_eqᵀλ row by row, and λ is the head's gravity
// moment about the neck (the neck row has no motor, J_eq's entry there is 1)
TEST(HoldingTorqueShapesTest, AJointCouplingCarriesItsForce) {
  Robot robot = Robot::Load(testing::RepoPath("tests/robots/mimic_joint.xml"));
  const mjModel* m = robot.model();
  const VectorXd stand = robot.PoseQpos("stand");
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const ContactTorque hold = ComputeHoldingTorque(m, robot.data(), stand, feet);
  ASSERT_EQ(hold.equality_forces.size(), 1);
  EXPECT_LE(hold.acceleration_residual, 1e-9);
  EXPECT_TRUE(hold.FloorCanHold());
  const ConstrainedDynamics dyn = ComputeConstrainedDynamics(
      m, robot.data(), stand, VectorXd::Zero(m->nv), feet, DynamicsTerms::kEquationOfMotion);
  ASSERT_EQ(dyn.equality_rows, 1);
  MjDataPtr d = robot.MakeData();
  mju_copy(d->qpos, stand.data(), m->nq);
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  std::vector<ContactSurface> soles = hold.surfaces;
  const Eigen::MatrixXd jp = ContactPointJacobian(m, d.get(), soles);
  const VectorXd residual = dyn.h - dyn.St * hold.tau - jp.transpose() * hold.corner_forces -
                            dyn.Jc.bottomRows(1).transpose() * hold.equality_forces;
  // 1e-9 N·m against loads of ~500 N: round-off of the least-squares solves
  EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-9);
  // the head (4 kg, com 5 cm ahead of the neck, level at stand): λ = h_neck = m g 0.05 = 1.96 N·m
  const int neck = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "neck")];
  EXPECT_NEAR(hold.equality_forces[0], dyn.h[neck], 1e-9);
  EXPECT_NEAR(std::abs(hold.equality_forces[0]), 4 * 9.81 * 0.05, 1e-9);
}

}  // namespace
}  // namespace hbal
