// a scenario's robot section: a file with its floor and roles (issue 17), read and run.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/floor.h"
#include "model/util/error.h"
#include "scenario/run_setup.h"
#include "scenario/scenario.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

const char* kScenario = R"(name: probe
robot: ROBOT
duration: 0.3
initial_pose: INITIAL
controllers:
  - nominal_pose: NOMINAL
    contacts: [left_foot, right_foot]
    order: 2
)";

std::string Write(const std::string& robot, const std::string& initial = "upright",
                  const std::string& nominal = "upright") {
  std::string text = kScenario;
  text.replace(text.find("ROBOT"), 5, robot);
  text.replace(text.find("INITIAL"), 7, initial);
  text.replace(text.find("NOMINAL"), 7, nominal);
  static const testing::ScopedTempDir folder("robot_section");
  static int count = 0;
  return folder.Write("s" + std::to_string(count++) + ".yaml", text);
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotSectionTest, AFileWithFloorAndRolesIsRead) {
  const std::string robot = testing::HumanoidPath();
  const Scenario plain = LoadScenario(Write(robot));
  EXPECT_EQ(plain.robot, robot);
  EXPECT_EQ(plain.floor, FloorMode::kAuto);
  EXPECT_TRUE(plain.roles.torso.empty());
  const Scenario full = LoadScenario(
      Write("{file: " + robot + ", floor: none, torso: chest, knees: [left_knee, right_knee]}"));
  EXPECT_EQ(full.robot, robot);
  EXPECT_EQ(full.floor, FloorMode::kNone);
  EXPECT_EQ(full.roles.torso, "chest");
  EXPECT_EQ(full.roles.knees, (std::vector<std::string>{"left_knee", "right_knee"}));
}

TEST(RobotSectionTest, BrokenRobotSectionsAreOneErrorAtTheirLine) {
  const std::string robot = testing::HumanoidPath();
  EXPECT_NE(ErrorOf(Write("{file: " + robot + ", floor: maybe}")).find(
                ":2: 'floor' must be auto or none"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("{file: " + robot + ", knees: left_knee}")).find(
                ":2: 'knees' must be a list of names"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("{file: " + robot + ", generate: {}}")).find(
                ":2: 'robot' takes 'file' or 'generate', not both"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("{torso: chest}")).find(":2: 'robot' needs 'file' or 'generate'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("{file: " + robot + ", feet: 2}")).find(":2: unknown key 'feet'"),
            std::string::npos);
}

TEST(RobotSectionTest, NamedRolesThatDoNotExistFailWhenTheRobotIsBuilt) {
  const std::string path = Write("{file: " + testing::HumanoidPath() + ", torso: trunk}",
                                 "upright", "{from: upright, torso_pitch: 0.3}");
  try {
    BuildRunSetup(LoadScenario(path));
    FAIL() << "an unknown torso was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("torso 'trunk' is not a body"), std::string::npos)
        << e.what();
  }
}

TEST(RobotSectionTest, MujocosHumanoidBuildsAtTheStandPose) {
  const std::string path =
      Write("/usr/share/mujoco/model/humanoid/humanoid.xml", "stand", "stand");
  const RunSetup setup = BuildRunSetup(LoadScenario(path));
  EXPECT_FALSE(setup.floor_added);  // it has its own
  ASSERT_EQ(setup.models.size(), 1u);
  EXPECT_EQ(setup.models[0].rank, 15);
}

// the run's own load of the robot says whether a floor was added (hbal run prints it: it loaded
// the model a second time for that before), once, before the controllers are built
TEST(RobotSectionTest, TheRunsOwnLoadSaysWhetherAFloorWasAdded) {
  std::ifstream in(testing::HumanoidPath());
  std::stringstream text;
  text << in.rdbuf();
  const std::string floorless =
      std::regex_replace(text.str(), std::regex("<geom name=\"floor\"[^>]*/>"), "");
  ASSERT_NE(floorless, text.str());
  static const testing::ScopedTempDir folder("robot_section_floorless");
  const std::string robot = folder.Write("floorless.xml", floorless);
  for (const std::string& file : {testing::HumanoidPath(), robot}) {
    std::vector<bool> calls;
    const RunSetup setup = BuildRunSetup(LoadScenario(Write(file)), [&](bool floor_added) {
      calls.push_back(floor_added);
    });
    ASSERT_EQ(calls.size(), 1u) << file;
    EXPECT_EQ(calls[0], file == robot) << file;
    EXPECT_EQ(setup.floor_added, file == robot) << file;
    EXPECT_EQ(setup.models.size(), 1u);  // and the controllers built after it
  }
}

}  // namespace
}  // namespace hbal
