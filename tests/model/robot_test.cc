#include "model/robot.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"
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


// robot A without its textures: none compiled (they are 5.5 MB of the model), the same bodies,
// geoms and materials, and 300 steps from the keyframe with zero torques give
// the same bits (textures are pictures only)
TEST(RobotTest, ARobotLoadedWithoutTexturesHasNoneAndTheSamePhysics) {
  Robot drawn = Robot::Load(testing::HumanoidPath());
  LoadOptions options;
  options.textures = false;
  Robot plain = Robot::Load(testing::HumanoidPath(), options);
  ASSERT_GT(drawn.model()->ntex, 0);
  EXPECT_EQ(plain.model()->ntex, 0);
  EXPECT_EQ(plain.model()->ntexdata, 0);
  EXPECT_EQ(plain.model()->ngeom, drawn.model()->ngeom);
  EXPECT_EQ(plain.model()->nmat, drawn.model()->nmat);
  EXPECT_EQ(plain.path(), drawn.path());
  mjData* a = drawn.data();
  mjData* b = plain.data();
  mju_copy(a->qpos, drawn.model()->key_qpos, drawn.nq());
  mju_copy(b->qpos, plain.model()->key_qpos, plain.nq());
  for (int i = 0; i < 300; ++i) {
    mj_step(drawn.model(), a);
    mj_step(plain.model(), b);
  }
  EXPECT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * drawn.nq()), 0);
  EXPECT_EQ(std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * drawn.nv()), 0);
}

// without textures the file is compiled from memory under its own path: its <include> and a
// texture of the included part still resolve (an included file keeps its textures), and
// an error names the file's own line as the plain load does
TEST(RobotTest, ALoadWithoutTexturesResolvesIncludesAndReportsTheFilesLines) {
  const testing::ScopedTempDir folder("robot");
  folder.Write("part.xml",
               "<mujoco><asset><texture name='p' builtin='flat' width='8' height='8'/>\n"
               "<material name='pm' texture='p'/></asset></mujoco>\n");
  const std::string good = folder.Write(
      "good.xml",
      "<mujoco>\n  <include file='part.xml'/>\n"
      "  <asset><texture name='t' type='2d' builtin='checker' width='64' height='64'/>\n"
      "    <material name='m' texture='t'/></asset>\n"
      "  <worldbody><body><freejoint/><geom size='0.1' material='m'/></body></worldbody>\n"
      "</mujoco>\n");
  LoadOptions options;
  options.textures = false;
  Robot robot = Robot::Load(good, options);
  EXPECT_EQ(robot.model()->ntex, 1);  // the part's
  EXPECT_EQ(robot.model()->nmat, 2);
  const std::string bad = folder.Write(
      "bad.xml",
      "<mujoco>\n  <asset><texture name='t' builtin='flat' width='8' height='8'/></asset>\n"
      "  <worldbody>\n    <geom type='sphere' size='0.1' bogus='1'/>\n  </worldbody>\n"
      "</mujoco>\n");
  for (bool textures : {true, false}) {
    options.textures = textures;
    try {
      Robot::Load(bad, options);
      FAIL() << "no error for an unknown attribute";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(bad), std::string::npos) << message;
      EXPECT_NE(message.find("line 4"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace hbal
