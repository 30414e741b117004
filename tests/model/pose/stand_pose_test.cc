#include "model/pose/stand_pose.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "model/contact_surface.h"
#include "model/floor_contact.h"
#include "model/holding_torque.h"
#include "model/pose/robot_roles.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

const char* kMujocoHumanoid = "/usr/share/mujoco/model/humanoid/humanoid.xml";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// the contact points of the bodies at qpos: lowest and highest height
std::pair<double, double> SoleHeights(Robot& robot, const Eigen::VectorXd& qpos,
                                      const std::vector<int>& bodies) {
  mjData* d = robot.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, robot.nq()) = qpos;
  mj_kinematics(robot.model(), d);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const ContactSurface& surface : FindContactSurfaces(robot.model(), d, bodies)) {
    for (const Eigen::Vector3d& p : surface.points) {
      low = std::min(low, p.z());
      high = std::max(high, p.z());
    }
  }
  return {low, high};
}

void ExpectStands(Robot& robot, const std::vector<int>& feet, const StandPose& stand,
                  double knee_bend) {
  const mjModel* m = robot.model();
  // level soles: the pose ik keeps the feet as they are in qpos0 to 1e-12
  const auto [low, high] = SoleHeights(robot, stand.qpos, feet);
  EXPECT_LT(high - low, 1e-9);
  // at mujoco's soft-contact depth: below the floor by a fraction of a millimetre to a few
  EXPECT_NEAR(low, FloorHeight(m) - stand.depth, 1e-12);
  EXPECT_GT(stand.depth, 0);
  EXPECT_LT(stand.depth, 0.01);
  // the bisection stops within 0.1 µm: the residual is that step times the floor's stiffness
  // (~1e5 - 1e6 N/m here), under 1 % of the weight
  const double weight = robot.TotalMass() * 9.81;
  EXPECT_LT(std::abs(stand.vertical_residual), 0.01 * weight);
  // the com over the polygon's centroid: the ik's 1e-8 m
  EXPECT_LT((stand.com - stand.middle).norm(), 1e-7);
  // the knees bent by knee_bend from qpos0, toward the room in their range
  mjData* d = robot.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = stand.qpos;
  mj_kinematics(m, d);
  const RobotRoles roles = FindRobotRoles(m, d, feet, {}, robot.path());
  for (size_t i = 0; i < roles.knees.size(); ++i) {
    const int adr = m->jnt_qposadr[roles.knees[i]];
    EXPECT_NEAR(stand.qpos[adr] - m->qpos0[adr], roles.knee_signs[i] * knee_bend, 1e-8);
  }
  // τ₀ (eq. 8) is forces the floor gives
  EXPECT_TRUE(ComputeHoldingTorque(m, robot.data(), stand.qpos, feet).FloorCanHold());
}

TEST(StandPoseTest, MujocosHumanoidStandsOnItsCapsuleFeet) {
  Robot robot = Robot::Load(kMujocoHumanoid);
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const StandPose stand = FindStandPose(robot, feet);
  ExpectStands(robot, feet, stand, 0.3);
  // deterministic: the same pose twice, bit for bit
  EXPECT_EQ(FindStandPose(robot, feet).qpos, stand.qpos);
}

TEST(StandPoseTest, RobotAStandsWithAnyKneeBend) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  // straight legs (0) cannot bring its com 4.9 cm forward without bending a knee backwards
  for (double bend : {0.3, 0.6}) {
    SCOPED_TRACE(bend);
    StandOptions options;
    options.knee_bend = bend;
    ExpectStands(robot, feet, FindStandPose(robot, feet, options), bend);
  }
}

// robot A drawn a little out of level, as published mesh soles are: its left sole pitched
// `pitch` rad about its own y and its right sole `drop` m lower in qpos0
Robot OutOfLevelRobotA(const std::string& euler, double drop) {
  std::string xml = ReadFile(testing::HumanoidPath());
  const std::string left = "<geom name=\"left_foot_sole\" class=\"sole\"";
  xml.replace(xml.find(left), left.size(), left + " euler=\"" + euler + "\"");
  std::ostringstream pos;
  pos.precision(17);
  // the sole class's box centre (mjcf/humanoid.xml: 0.05 0 -0.04), moved down
  pos << "0.05 0 " << -0.04 - drop;
  const std::string right = "<geom name=\"right_foot_sole\" class=\"sole\"";
  xml.replace(xml.find(right), right.size(), right + " pos=\"" + pos.str() + "\"");
  return Robot::FromXml(xml, "out-of-level robot");
}

TEST(StandPoseTest, SolesOutOfLevelAreLevelledFirst) {
  // 0.8° of pitch (3.1 mm over the 0.22 m sole) and 2 mm of height: the mesh soles
  Robot robot = OutOfLevelRobotA("0 0.014 0", 0.002);
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const auto [low0, high0] = SoleHeights(robot, Eigen::Map<const Eigen::VectorXd>(
                                                    robot.model()->qpos0, robot.nq()),
                                          feet);
  ASSERT_GT(high0 - low0, 3e-3);
  const StandPose stand = FindStandPose(robot, feet);
  // level to the ik's 1e-8 (m, rad) over a sole of 0.22 m, on the floor, the com over the middle
  const auto [low, high] = SoleHeights(robot, stand.qpos, feet);
  EXPECT_LT(high - low, 1e-7);
  EXPECT_NEAR(low, FloorHeight(robot.model()) - stand.depth, 1e-12);
  EXPECT_LT((stand.com - stand.middle).norm(), 1e-7);
  EXPECT_TRUE(ComputeHoldingTorque(robot.model(), robot.data(), stand.qpos, feet).FloorCanHold());
}

TEST(StandPoseTest, ASoleFarOutOfLevelIsRefusedSayingWhy) {
  // rolled 0.9 rad: not a drawing a little out of level
  Robot robot = OutOfLevelRobotA("0.9 0 0", 0);
  try {
    FindStandPose(robot, robot.BodyIds({"left_foot", "right_foot"}));
    FAIL() << "a sole rolled 0.9 rad stood";
  } catch (const Error& e) {
    const std::string what = e.what();
    // a box rolled 0.9 rad stands on an edge
    EXPECT_NE(what.find("stand on an edge or a corner in qpos0: more than the 5.7°"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("keyframe"), std::string::npos) << what;
  }
}

TEST(StandPoseTest, ASoleThatCannotBeLevelledSaysWhy) {
  // legs of five joints (tests/robots/five_joint_legs.xml), the soles rolled 3° apart: with no
  // ankle roll a foot's roll is the base's and its hip's, and the two hips cannot splay the feet
  // apart in opposite rolls while both stay where they are
  std::ifstream file(testing::RepoPath("tests/robots/five_joint_legs.xml"));
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  for (const char* side : {"left", "right"}) {
    const std::string sole = std::string("<geom name=\"") + side + "_sole\"";
    xml.replace(xml.find(sole), sole.size(),
                sole + " euler=\"" + (side[0] == 'l' ? "0.026" : "-0.026") + " 0 0\"");
  }
  Robot robot = Robot::FromXml(xml, "rolled soles");
  try {
    FindStandPose(robot, robot.BodyIds({"left_foot", "right_foot"}));
    FAIL() << "soles rolled apart stood";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("are not level in qpos0 (tilted up to 1.49°"), std::string::npos)
        << what;
    EXPECT_NE(what.find("cannot be levelled: pose ik"), std::string::npos) << what;
    EXPECT_NE(what.find("keyframe"), std::string::npos) << what;
  }
}

TEST(StandPoseTest, NoFloorSaysHowToAddOne) {
  std::string xml = ReadFile(kMujocoHumanoid);
  const std::string floor = "<geom name=\"floor\"";
  xml.replace(xml.find(floor), floor.size(),
              "<geom name=\"floor\" contype=\"0\" conaffinity=\"0\"");
  // its textures are builtin (no files), so it compiles from memory as well
  Robot robot = Robot::FromXml(xml, "floorless humanoid");
  try {
    FindStandPose(robot, robot.BodyIds({"left_foot", "right_foot"}));
    FAIL() << "a robot without a floor stood";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("floor: auto"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hbal
