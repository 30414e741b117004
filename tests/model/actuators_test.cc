#include "model/actuators.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// a free body carrying five hinges, each driven by one actuator of a kind models ship with
// (mujoco 2.2's <position> has kp alone; a damped servo is a <general> of that bias)
std::string Model(const std::string& option = "") {
  return R"(<mujoco><compiler autolimits="true"/>)" + option + R"(
  <worldbody><body name="base"><freejoint/><geom size="0.1"/>
    <body name="a"><joint name="a" axis="0 1 0"/><geom size="0.05" pos="0 0 -0.2"/></body>
    <body name="b"><joint name="b" axis="0 1 0"/><geom size="0.05" pos="0 0 -0.2"/></body>
    <body name="c"><joint name="c" axis="0 1 0"/><geom size="0.05" pos="0 0 -0.2"/></body>
    <body name="d"><joint name="d" axis="0 1 0"/><geom size="0.05" pos="0 0 -0.2"/></body>
    <body name="e"><joint name="e" axis="0 1 0"/><geom size="0.05" pos="0 0 -0.2"/></body>
  </body></worldbody>
  <actuator>
    <motor name="geared" joint="a" gear="50" ctrlrange="-1 1"/>
    <general name="gain" joint="b" gainprm="5" ctrlrange="-2 3"/>
    <motor name="forced" joint="c" ctrlrange="-10 10" forcerange="-4 6"/>
    <position name="servo" joint="d" kp="100" ctrlrange="-1.5 1.5" forcerange="-30 30"/>
    <velocity name="damper" joint="e" kv="5"/>
  </actuator></mujoco>)";
}

TEST(ActuatorsTest, KindsAreReadFromGainsAndBiases) {
  const Robot robot = Robot::FromXml(Model(), "kinds.xml");
  const mjModel* m = robot.model();
  EXPECT_EQ(KindOf(m, 0), ActuatorKind::kMotor);
  EXPECT_EQ(KindOf(m, 1), ActuatorKind::kMotor);  // a general actuator of fixed gain, no bias
  EXPECT_EQ(KindOf(m, 2), ActuatorKind::kMotor);
  EXPECT_EQ(KindOf(m, 3), ActuatorKind::kPositionServo);
  EXPECT_EQ(KindOf(m, 4), ActuatorKind::kVelocityServo);
  // kp (ctrl − q) − kv q̇ written out, and a bias that is neither servo's
  const Robot general = Robot::FromXml(R"(<mujoco><worldbody><body><freejoint/><geom size="0.1"/>
    <body><joint name="j" axis="0 1 0"/><geom size="0.05"/></body></body></worldbody>
    <actuator><general joint="j" gainprm="80" biastype="affine" biasprm="0 -80 -4"/>
    <general joint="j" gainprm="80" biastype="affine" biasprm="0 -20 0"/></actuator></mujoco>)",
                                       "general.xml");
  EXPECT_EQ(KindOf(general.model(), 0), ActuatorKind::kPositionServo);
  EXPECT_EQ(KindOf(general.model(), 1), ActuatorKind::kOther);
}

TEST(ActuatorsTest, BoundsAreTheForceTheActuatorCanApply) {
  const Robot robot = Robot::FromXml(Model(), "bounds.xml");
  const ActuatorBounds bounds = ReadActuatorBounds(robot.model());
  // a motor's force is its clamped ctrl (the gear makes the joint's torque, 50 times it); a
  // gain of 5 scales the range; the forcerange wins where it is tighter; a servo's ctrlrange is
  // positions, so only its forcerange bounds it; an unlimited damper has none
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd lower = (Eigen::VectorXd(5) << -1, -10, -4, -30, -inf).finished();
  const Eigen::VectorXd upper = (Eigen::VectorXd(5) << 1, 15, 6, 30, inf).finished();
  EXPECT_TRUE(bounds.lower == lower) << bounds.lower.transpose();
  EXPECT_TRUE(bounds.upper == upper) << bounds.upper.transpose();
  EXPECT_EQ(bounds.Count(), 4);
  // with mujoco's clamping of ctrl disabled only the force ranges remain
  const Robot unclamped = Robot::FromXml(Model(R"(<option><flag clampctrl="disable"/></option>)"),
                                         "unclamped.xml");
  const ActuatorBounds forces = ReadActuatorBounds(unclamped.model());
  EXPECT_EQ(forces.upper[0], inf);
  EXPECT_EQ(forces.upper[2], 6);
}

TEST(ActuatorsTest, ServosMadeMotorsApplyTheirControlAsForceWithinTheirForceRange) {
  Robot robot = Robot::FromXml(Model(), "servos.xml");
  EXPECT_THROW(
      {
        try {
          RequireMotors(robot.model(), "servos.xml");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("'servo' is a position servo"), std::string::npos)
              << e.what();
          EXPECT_NE(std::string(e.what()).find("actuators: torque"), std::string::npos);
          throw;
        }
      },
      Error);
  const std::vector<std::string> made = ConvertServosToMotors(robot.mutable_model());
  EXPECT_EQ(made, (std::vector<std::string>{"servo", "damper"}));
  const mjModel* m = robot.model();
  EXPECT_NO_THROW(RequireMotors(m, "servos.xml"));
  EXPECT_EQ(KindOf(m, 3), ActuatorKind::kMotor);
  EXPECT_EQ(KindOf(m, 4), ActuatorKind::kMotor);
  // the force mujoco applies, after mj_forward at a pose and velocity where the servos' bias
  // would have shown: ctrl as is, clamped to the servo's forcerange; the damper unbounded
  mjData* d = robot.data();
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.7;
  d->qpos[7 + 3] = 0.4;
  const double ctrl[5] = {0.5, 1, 2, 12, -40};
  for (int i = 0; i < 5; ++i) d->ctrl[i] = ctrl[i];
  mj_forward(m, d);
  EXPECT_DOUBLE_EQ(d->actuator_force[3], 12);
  EXPECT_DOUBLE_EQ(d->actuator_force[4], -40);
  d->ctrl[3] = 45;
  mj_forward(m, d);
  EXPECT_DOUBLE_EQ(d->actuator_force[3], 30);
  const ActuatorBounds bounds = ReadActuatorBounds(m);
  EXPECT_EQ(bounds.upper[3], 30);
  EXPECT_EQ(bounds.upper[4], std::numeric_limits<double>::infinity());
  // SetMotorForces writes ctrl = τ / gain: the gain-5 motor applies the τ asked (within every
  // bound)
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(5, 0.75);
  SetMotorForces(m, tau, d);
  mj_forward(m, d);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(d->actuator_force[i], 0.75) << i;
}

}  // namespace
}  // namespace hbal
