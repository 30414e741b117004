#include "model/robot.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "model/error.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(RobotTest, HumanoidHasTheJvrcJointTree) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  EXPECT_EQ(m->nv, 38);
  EXPECT_EQ(m->nq, 39);
  EXPECT_EQ(m->nu, 32);
  int free_joints = 0, hinges = 0;
  for (int j = 0; j < m->njnt; ++j) {
    free_joints += m->jnt_type[j] == mjJNT_FREE;
    hinges += m->jnt_type[j] == mjJNT_HINGE;
  }
  EXPECT_EQ(free_joints, 1);
  EXPECT_EQ(hinges, 32);
  EXPECT_EQ(m->njnt, 33);
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_JOINT, 0)), "root");
  // one motor per hinge
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->jnt_type[m->actuator_trnid[2 * a]], mjJNT_HINGE);
  }
}

TEST(RobotTest, HumanoidMassIsHumanSized) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  EXPECT_GE(robot.TotalMass(), 50.0);
  EXPECT_LE(robot.TotalMass(), 65.0);
}

TEST(RobotTest, EveryNamedBodyIsPresent) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  for (const char* name : {"pelvis", "chest", "head"}) EXPECT_GT(robot.BodyId(name), 0) << name;
  for (const char* side : {"left_", "right_"}) {
    for (const char* part : {"thigh", "shin", "foot", "upper_arm", "forearm", "hand"}) {
      EXPECT_GT(robot.BodyId(std::string(side) + part), 0) << side << part;
    }
  }
}

TEST(RobotTest, UprightKeyframeExistsAndTimestepIsOneMillisecond) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  EXPECT_EQ(robot.PoseQpos("upright").size(), 39);
  EXPECT_DOUBLE_EQ(robot.model()->opt.timestep, 0.001);
}

TEST(RobotTest, UnknownBodyListsTheValidNames) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  try {
    robot.BodyId("left_hoof");
    FAIL() << "no error for an unknown body";
  } catch (const Error& e) {
    std::string message = e.what();
    EXPECT_NE(message.find("left_hoof"), std::string::npos) << message;
    EXPECT_NE(message.find("left_foot"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(RobotTest, UnknownPoseListsTheKeyframes) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  try {
    robot.PoseQpos("crouch");
    FAIL() << "no error for an unknown pose";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("upright"), std::string::npos) << e.what();
  }
}

TEST(RobotTest, MissingFileIsAnError) {
  EXPECT_THROW(Robot::Load("/nonexistent/robot.xml"), Error);
}

TEST(RobotTest, MalformedXmlGivesMujocosMessageWithTheLine) {
  const testing::ScopedTempDir folder("robot");
  const std::string path = folder.File("broken.xml");
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <body name='a'>\n  </worldbody>\n";
  try {
    Robot::Load(path);
    FAIL() << "no error for a malformed file";
  } catch (const Error& e) {
    std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("Line number=3"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace hbal
