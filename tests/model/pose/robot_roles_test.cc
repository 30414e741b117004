#include "model/pose/robot_roles.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/pose/pose_ik.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// every occurrence of from in text replaced by to
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// robot A with none of the names the old pose generators looked for
std::string RenamedRobotA() {
  std::string xml = ReadFile(testing::HumanoidPath());
  xml = Replace(xml, "\"pelvis\"", "\"hips_link\"");
  xml = Replace(xml, "\"chest\"", "\"upper_body\"");
  xml = Replace(xml, "\"left_knee\"", "\"l_knee_joint\"");
  xml = Replace(xml, "\"right_knee\"", "\"r_knee_joint\"");
  return xml;
}

RobotRoles RolesAt(Robot& robot, const std::vector<std::string>& legs,
                   const RoleNames& names = {}) {
  mjData* d = robot.data();
  const Eigen::VectorXd qpos = robot.PoseQpos(robot.KeyframeNames().empty() ? "default"
                                                                           : "upright");
  Eigen::Map<Eigen::VectorXd>(d->qpos, robot.nq()) = qpos;
  mj_kinematics(robot.model(), d);
  return FindRobotRoles(robot.model(), d, robot.BodyIds(legs), names, robot.path());
}

TEST(RobotRolesTest, RobotAsRolesAreItsPelvisChestAndKnees) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const RobotRoles roles = RolesAt(robot, {"left_foot", "right_foot"});
  EXPECT_EQ(robot.BodyName(roles.base), "pelvis");
  EXPECT_EQ(robot.BodyName(roles.torso), "chest");
  ASSERT_EQ(roles.knees.size(), 2u);
  EXPECT_EQ(mj_id2name(robot.model(), mjOBJ_JOINT, roles.knees[0]), std::string("left_knee"));
  EXPECT_EQ(mj_id2name(robot.model(), mjOBJ_JOINT, roles.knees[1]), std::string("right_knee"));
  // range [0, 2.3]: bending is positive, as the pose generators always added it
  EXPECT_EQ(roles.knee_signs, (std::vector<double>{1, 1}));
}

TEST(RobotRolesTest, MujocosHumanoidHasItsTorsoAsBaseAndKneesBendingNegative) {
  Robot robot = Robot::Load("/usr/share/mujoco/model/humanoid/humanoid.xml");
  const RobotRoles roles = RolesAt(robot, {"left_foot", "right_foot"});
  // the free joint is on "torso", the heaviest of it, head and arms
  EXPECT_EQ(robot.BodyName(roles.base), "torso");
  EXPECT_EQ(robot.BodyName(roles.torso), "torso");
  ASSERT_EQ(roles.knees.size(), 2u);
  EXPECT_EQ(mj_id2name(robot.model(), mjOBJ_JOINT, roles.knees[0]), std::string("left_knee"));
  EXPECT_EQ(mj_id2name(robot.model(), mjOBJ_JOINT, roles.knees[1]), std::string("right_knee"));
  // range [-160°, 2°] at 0: the room is on the negative side
  EXPECT_EQ(roles.knee_signs, (std::vector<double>{-1, -1}));
}

TEST(RobotRolesTest, NamedRolesOverrideTheRulesAndUnknownNamesSayWhatToSet) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  RoleNames names;
  names.torso = "head";
  names.knees = {"left_hip_pitch"};
  const RobotRoles roles = RolesAt(robot, {"left_foot", "right_foot"}, names);
  EXPECT_EQ(robot.BodyName(roles.torso), "head");
  ASSERT_EQ(roles.knees.size(), 1u);
  EXPECT_EQ(mj_id2name(robot.model(), mjOBJ_JOINT, roles.knees[0]),
            std::string("left_hip_pitch"));
  names.torso = "no_such_body";
  try {
    RolesAt(robot, {"left_foot"}, names);
    FAIL() << "an unknown torso was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("torso 'no_such_body'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--torso"), std::string::npos) << e.what();
  }
  names.torso.clear();
  names.knees = {"root"};  // the free joint is not a hinge
  EXPECT_THROW(RolesAt(robot, {"left_foot"}, names), Error);
}

TEST(RobotRolesTest, ALegWithoutALateralHingeNamesTheKneesSetting) {
  // robot A's knees and ankle/hip pitches turned about x: no lateral hinge is left on the legs
  std::string xml = Replace(ReadFile(testing::HumanoidPath()), "axis=\"0 1 0\"", "axis=\"1 0 0\"");
  Robot robot = Robot::FromXml(xml, "rolled robot");
  try {
    RolesAt(robot, {"left_foot", "right_foot"});
    FAIL() << "a leg without a knee was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no knee between 'pelvis' and 'left_foot'"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("knees"), std::string::npos) << e.what();
  }
}

// the pose generators on robot A with its bodies and knees renamed: the same poses, since the
// rules find the same bodies and joints (the same arithmetic in the same order: exact)
TEST(RobotRolesTest, PoseGeneratorsWorkOnARobotWithoutPelvisOrChest) {
  Robot original = Robot::Load(testing::HumanoidPath());
  Robot renamed = Robot::FromXml(RenamedRobotA(), "renamed robot A");
  ASSERT_LT(mj_name2id(renamed.model(), mjOBJ_BODY, "pelvis"), 0);
  ASSERT_LT(mj_name2id(renamed.model(), mjOBJ_BODY, "chest"), 0);
  std::vector<PoseSpec> specs(4);
  specs[0].com_shift = Eigen::Vector3d(0, 0.11, 0);
  specs[1].torso_pitch = 0.5;
  specs[2].knee_bend = 0.3;
  specs[3].com_shift = Eigen::Vector3d(0, 0.09, 0);
  specs[3].knee_bend = 0.3;
  for (const PoseSpec& spec : specs) {
    const Eigen::VectorXd expected = SolvePoseIk(original, spec).qpos;
    const Eigen::VectorXd got = SolvePoseIk(renamed, spec).qpos;
    EXPECT_EQ((got - expected).lpNorm<Eigen::Infinity>(), 0.0);
  }
}

}  // namespace
}  // namespace hbal
