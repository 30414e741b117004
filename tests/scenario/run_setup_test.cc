// what a run builds before its first step: models and controllers in order, the bodies the
// scenario names resolved to ids, and errors that name the scenario's file and line.
#include "scenario/run_setup.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qp/qp_backends.h"

#include "model/pose/pose_ik.h"
#include "model/util/error.h"
#include "scenario/scenario.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the scenario file, with ROBOT replaced by the humanoid's path, loaded
Scenario Load(const testing::ScopedTempDir& folder, std::string text) {
  const std::string robot = testing::HumanoidPath();
  for (size_t at = text.find("ROBOT"); at != std::string::npos; at = text.find("ROBOT")) {
    text.replace(at, 5, robot);
  }
  return LoadScenario(folder.Write("setup.yaml", text));
}

// the error BuildRunSetup throws, or "" when it does not
std::string SetupError(const Scenario& scenario) {
  try {
    BuildRunSetup(scenario);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kTwoControllers = R"(name: setup
robot: ROBOT
duration: 0.5
controllers:
  - {name: first, nominal_pose: upright, order: 2}
  - {name: second, nominal_pose: {from: first, com_shift: [0, 0.02, 0]}, order: 3,
     solver: ipopt}
pushes:
  - {body: chest, force: [50, 0, 0], start: 0.1, end: 0.2}
expect:
  forward_min: {head: -1.0}
)";

TEST(RunSetupTest, TwoControllersInOrderWithTheirBodies) {
  const testing::ScopedTempDir folder("run_setup");
  const Scenario scenario = Load(folder, kTwoControllers);
  RunSetup setup = BuildRunSetup(scenario);
  Robot& robot = setup.robot;
  EXPECT_EQ(setup.root_body, robot.BodyId("pelvis"));
  ASSERT_EQ(setup.models.size(), 2u);
  ASSERT_EQ(setup.controllers.size(), 2u);
  EXPECT_EQ(setup.models[0].k, 2);
  EXPECT_EQ(setup.models[1].k, 3);
  EXPECT_EQ(setup.k_max, 3);
  // each controller sits on its own model
  EXPECT_EQ(setup.controllers[0].model().qpos0, setup.models[0].qpos0);
  EXPECT_EQ(setup.controllers[1].model().qpos0, setup.models[1].qpos0);
  const int left = robot.BodyId("left_foot"), right = robot.BodyId("right_foot");
  EXPECT_EQ(setup.contact_sets, (std::vector<std::vector<int>>{{left, right}, {left, right}}));
  EXPECT_EQ(setup.feet, (std::set<int>{left, right}));
  EXPECT_EQ(setup.foot_list, (std::vector<int>{std::min(left, right), std::max(left, right)}));
  EXPECT_EQ(setup.push_bodies, (std::vector<int>{robot.BodyId("chest")}));
  // the second nominal pose is generated from the first: the com 2 cm to the left (ik's
  // 1e-8 tolerance; 1e-6 asked), the feet where they were
  auto com = [&](const Eigen::VectorXd& qpos) {
    mjData* d = robot.data();
    mju_copy(d->qpos, qpos.data(), robot.nq());
    mj_kinematics(robot.model(), d);
    mj_comPos(robot.model(), d);
    return CenterOfMass(d);
  };
  const Eigen::Vector3d shift = com(setup.models[1].qpos0) - com(setup.models[0].qpos0);
  EXPECT_LE((shift - Eigen::Vector3d(0, 0.02, 0)).norm(), 1e-6) << shift.transpose();
  ASSERT_TRUE(setup.sequence.has_value());
}

TEST(RunSetupTest, MakeSolverMakesEveryRegisteredBackend) {
  for (const std::string& name : QpBackendNames()) EXPECT_EQ(MakeSolver(name)->name(), name);
  try {
    MakeSolver("qpoases");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "unknown solver 'qpoases' (active_set or ipopt)");
  }
}

TEST(RunSetupTest, AnUnknownPushBodyNamesTheFileAndLine) {
  const testing::ScopedTempDir folder("run_setup");
  std::string text = kTwoControllers;
  text.replace(text.find("{body: chest"), 12, "{body: torso");
  const Scenario scenario = Load(folder, text);
  const std::string error = SetupError(scenario);
  // the push stands on line 9 of the file
  EXPECT_EQ(error.rfind(scenario.path + ":9: ", 0), 0u) << error;
  EXPECT_NE(error.find("unknown body 'torso'"), std::string::npos) << error;
}

TEST(RunSetupTest, AnOrderAboveTheRankNamesTheController) {
  const testing::ScopedTempDir folder("run_setup");
  std::string text = kTwoControllers;
  text.replace(text.find("order: 3"), 8, "order: 27");
  const Scenario scenario = Load(folder, text);
  const std::string error = SetupError(scenario);
  // the second controller starts on line 6; l = 26 with both feet down
  EXPECT_EQ(error.rfind(scenario.path + ":6: controller 'second': ", 0), 0u) << error;
}

TEST(RunSetupTest, ARobotWithoutAFreeJointIsAnError) {
  const testing::ScopedTempDir folder("run_setup");
  const std::string robot = folder.Write("fixed.xml", R"(<mujoco>
  <worldbody><body name="arm"><joint type="hinge"/><geom size=".1"/></body></worldbody>
</mujoco>)");
  std::string text = kTwoControllers;
  text.replace(text.find("ROBOT"), 5, robot);
  const std::string error = SetupError(Load(folder, text));
  EXPECT_NE(error.find("the robot needs a free joint as its first joint"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace hbal
