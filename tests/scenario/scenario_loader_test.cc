#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// a valid scenario; each broken case replaces one line of it
const char* kValid = R"(name: probe
robot: ROBOT
duration: 0.3
initial_pose: upright
controllers:
  - name: balance
    nominal_pose: upright
    contacts: [left_foot, right_foot]
    order: 2
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2}
expect:
  upright: true
render: {snapshot_every: 0.2, width: 640, height: 480, video: true}
)";

std::string WriteScenario(const std::string& name, std::string text) {
  const std::string robot = testing::HumanoidPath();
  for (size_t at = text.find("ROBOT"); at != std::string::npos; at = text.find("ROBOT")) {
    text.replace(at, 5, robot);
  }
  // one folder for the test program's files, removed when it exits
  static const testing::ScopedTempDir folder("scenario_loader");
  return folder.Write(name + ".yaml", text);
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// the error of loading (and, for what only the robot can tell, starting) a scenario
std::string ErrorOf(const std::string& path, bool run) {
  try {
    Scenario scenario = LoadScenario(path);
    if (run) RunScenario(scenario);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoaderTest, EveryRepositoryScenarioParses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::RepoPath("scenarios"))) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadScenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(ScenarioLoaderTest, ValidScenarioHasItsValuesAndDefaults) {
  Scenario s = LoadScenario(WriteScenario("valid", kValid));
  EXPECT_EQ(s.name, "probe");
  EXPECT_EQ(s.robot, testing::HumanoidPath());
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].order, 2);
  // the paper's parameters are the defaults
  EXPECT_EQ(s.controllers[0].parameters.q_weight, 100);
  EXPECT_EQ(s.controllers[0].parameters.kp, 16);
  EXPECT_EQ(s.controllers[0].parameters.w_c, 1e-3);
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].force.x(), 200);
  EXPECT_FALSE(s.pushes[0].at_point);
  EXPECT_EQ(s.render.fps, 30);
}

struct BrokenCase {
  const char* name;
  const char* from;  // a line of kValid
  const char* to;    // what replaces it
  const char* message;  // a part of the error
  int line;             // the line the error names (0: not checked)
  bool run = false;     // only running finds it
};

class BrokenScenarioTest : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenScenarioTest, OneClearErrorWithFileAndLine) {
  const BrokenCase& c = GetParam();
  const std::string path = WriteScenario(c.name, Replace(kValid, c.from, c.to));
  const std::string error = ErrorOf(path, c.run);
  ASSERT_FALSE(error.empty()) << c.name << " was accepted";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(c.message), std::string::npos) << error;
  if (c.line > 0) {
    EXPECT_NE(error.find(path + ":" + std::to_string(c.line) + ":"), std::string::npos) << error;
  }
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BrokenScenarioTest,
    ::testing::Values(
        BrokenCase{"missing_duration", "duration: 0.3\n", "", "missing key 'duration'", 1},
        BrokenCase{"negative_duration", "duration: 0.3", "duration: -1",
                   "'duration' must be at least 0.01 s (10 steps of 1 ms), not -1", 3},
        // 0 steps would pass every expectation, judging nothing
        BrokenCase{"too_short_duration", "duration: 0.3", "duration: 1e-4",
                   "'duration' must be at least 0.01 s (10 steps of 1 ms), not 1e-4", 3},
        // 1e12 s would run for ever
        BrokenCase{"too_long_duration", "duration: 0.3", "duration: 1e12",
                   "'duration' must be at most 1e5 s, not 1e12", 3},
        BrokenCase{"duration_not_number", "duration: 0.3", "duration: long",
                   "'duration' must be a number", 3},
        BrokenCase{"negative_solver_check", "duration: 0.3", "duration: 0.3\nsolver_check: -1",
                   "'solver_check' must not be negative", 4},
        BrokenCase{"unknown_key", "initial_pose: upright", "initial_pose: upright\ngravity: 1",
                   "unknown key 'gravity'", 5},
        BrokenCase{"unknown_controller_key", "    order: 2", "    order: 2\n    gain: 3",
                   "unknown key 'gain'", 10},
        BrokenCase{"q_weight_wrong_length", "    order: 2",
                   "    order: 2\n    q_weight: [100, 100, 100]",
                   "'q_weight' lists 3 weights; the controller's order is 2", 10},
        BrokenCase{"r_weight_zero_entry", "    order: 2", "    order: 2\n    r_weight: [1e-2, 0]",
                   "'r_weight' must be positive", 10},
        BrokenCase{"order_not_integer", "    order: 2", "    order: two",
                   "'order' must be an integer", 9},
        BrokenCase{"nan_force", "force: [200, 0, 0]", "force: [.nan, 0, 0]",
                   "'force' must be finite", 11},
        BrokenCase{"force_two_numbers", "force: [200, 0, 0]", "force: [200, 0]",
                   "'force' must be [x, y, z]", 11},
        BrokenCase{"push_ends_before_start", "start: 0.1, end: 0.2", "start: 0.3, end: 0.2",
                   "the push must end after it starts", 11},
        BrokenCase{"push_without_body", "{body: chest, ", "{", "missing key 'body'", 11},
        BrokenCase{"odd_fps", "video: true}", "video: true, fps: 25}", "'fps' must be 30 or 60",
                   14},
        BrokenCase{"bad_yaml", "contacts: [left_foot, right_foot]", "contacts: [left_foot",
                   "end of sequence flow not found", 9},
        // yaml-cpp keeps both and reads the first: an error at the second
        BrokenCase{"duplicate_key", "initial_pose: upright", "initial_pose: upright\nname: other",
                   "key 'name' given twice (first at line 1)", 5},
        BrokenCase{"duplicate_key_in_flow_map", "start: 0.1, end: 0.2}",
                   "start: 0.1, end: 0.2, start: 0.15}", "key 'start' given twice", 11},
        BrokenCase{"list_as_key", "initial_pose: upright", "initial_pose: upright\n[a, b]: 1",
                   "a key must be a name, not a list or a map", 5},
        BrokenCase{"push_after_the_end", "start: 0.1, end: 0.2", "start: 0.5, end: 0.6",
                   "the push starts at 0.5 s, when the run has ended (duration 0.3 s)", 11},
        BrokenCase{"push_at_the_end", "start: 0.1, end: 0.2", "start: 0.3, end: 0.4",
                   "the push starts at 0.3 s, when the run has ended (duration 0.3 s)", 11},
        BrokenCase{"negative_seed", "    order: 2", "    order: 2\n    seed: -1",
                   "'seed' must not be negative", 10},
        // 2e9 would end in std::bad_alloc
        BrokenCase{"too_many_samples", "    order: 2", "    order: 2\n    samples: 2000000000",
                   "'samples' must be at most 10000", 10},
        BrokenCase{"odd_width_with_video", "width: 640", "width: 641",
                   "'width' must be even for the video (video: true), not 641", 14},
        BrokenCase{"odd_height_with_video", "height: 480", "height: 479",
                   "'height' must be even for the video (video: true), not 479", 14},
        BrokenCase{"not_utf8", "name: probe", "name: probe\xff",
                   "a value is not valid UTF-8", 1},
        BrokenCase{"upright_not_bool", "upright: true", "upright: maybe",
                   "'upright' must be true or false", 13},
        BrokenCase{"unknown_push_body", "{body: chest,", "{body: torso,", "unknown body 'torso'",
                   11, true},
        BrokenCase{"unknown_contact_body", "[left_foot, right_foot]", "[left_foot, right_toe]",
                   "unknown body 'right_toe'", 6, true},
        BrokenCase{"order_above_rank", "    order: 2", "    order: 27", "out of range 1..26", 6,
                   true},
        // the chest's box is its sole: 0.98 m up at upright
        BrokenCase{"contact_off_the_floor", "[left_foot, right_foot]", "[chest]",
                   "controller 'balance': at the initial pose: contact body 'chest' is 0.980 m "
                   "above the floor (its sole must touch it, within 5 mm)",
                   6, true},
        BrokenCase{"contact_without_sole", "[left_foot, right_foot]", "[left_shin, right_foot]",
                   "at the initial pose: contact body 'left_shin' is 0.087 m above the floor", 6,
                   true},
        BrokenCase{"unknown_pose", "    nominal_pose: upright", "    nominal_pose: crouch",
                   "unknown pose 'crouch'", 6, true},
        BrokenCase{"pose_spec_unknown_key", "    nominal_pose: upright",
                   "    nominal_pose: {from: upright, lean: 1}", "unknown key 'lean'", 7},
        BrokenCase{"pose_out_of_reach", "    nominal_pose: upright",
                   "    nominal_pose: {from: upright, com_shift: [0, 0.5, 0]}", "cannot be reached",
                   6, true},
        BrokenCase{"missing_robot_file", "robot: ROBOT", "robot: nowhere.xml", "cannot open", 0,
                   true},
        BrokenCase{"duplicate_controller_name", "    order: 2", "    order: 2\n  - name: balance",
                   "two controllers are named 'balance'", 10},
        BrokenCase{"body_shift_not_map", "    nominal_pose: upright",
                   "    nominal_pose: {from: upright, body_shift: [0, 0, 0.05]}",
                   "'body_shift' must map body names", 7},
        BrokenCase{"switching_unknown_key", "initial_pose: upright",
                   "initial_pose: upright\nswitching: {lift: 30}", "unknown key 'lift'", 5},
        BrokenCase{"switching_zero_frames", "initial_pose: upright",
                   "initial_pose: upright\nswitching: {frames: 0}", "'frames' must be at least 1",
                   5},
        BrokenCase{"switches_min_negative", "upright: true", "upright: true\n  switches_min: -1",
                   "'switches_min' must not be negative", 14},
        BrokenCase{"from_unknown_pose", "    nominal_pose: upright",
                   "    nominal_pose: {from: nowhere, com_shift: [0, 0.01, 0]}",
                   "unknown pose 'nowhere'", 6, true},
        BrokenCase{"shift_unknown_body", "    nominal_pose: upright",
                   "    nominal_pose: {from: upright, body_shift: {tail: [0, 0, 0.05]}}",
                   "unknown body 'tail'", 6, true},
        BrokenCase{"forward_min_unknown_body", "upright: true",
                   "upright: true\n  forward_min: {tail: 0.1}", "unknown body 'tail'", 0, true},
        BrokenCase{"contacts_change_both_ways", "    order: 2",
                   "    order: 2\n  - {name: left, contacts: [left_foot], order: 2}\n"
                   "  - {name: right, contacts: [right_foot], order: 2}",
                   "controllers 2 and 3 both lift and land", 11, true}),
    [](const ::testing::TestParamInfo<BrokenCase>& info) { return std::string(info.param.name); });

TEST(ScenarioLoaderTest, LqrWeightsAreANumberOrOnePerMode) {
  Scenario s = LoadScenario(WriteScenario(
      "per_mode", Replace(kValid, "    order: 2",
                          "    order: 2\n    q_weight: [100, 1e4]\n    r_weight: 1e-3")));
  const ControlParameters& p = s.controllers[0].parameters;
  EXPECT_EQ(p.q_weights, (std::vector<double>{100, 1e4}));
  EXPECT_TRUE(p.qdot_weights.empty());  // the scalar default stands
  EXPECT_EQ(p.qdot_weight, 1e-3);
  EXPECT_TRUE(p.r_weights.empty());
  EXPECT_EQ(p.r_weight, 1e-3);
}

TEST(ScenarioLoaderTest, OverridesAreSetInOrderBeforeReading) {
  const std::string path = WriteScenario("overrides", kValid);
  Scenario s = LoadScenario(path, {"duration=0.5", "pushes.0.force=[150, 0, 10]",
                                   "controllers.0.w_c=1e-5", "duration=0.25",
                                   "controllers.0.nominal_pose={from: upright, "
                                   "com_shift: [0, 0.02, 0]}"});
  EXPECT_EQ(s.duration, 0.25);  // the later one wins
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].force, Eigen::Vector3d(150, 0, 10));
  EXPECT_EQ(s.controllers[0].parameters.w_c, 1e-5);
  EXPECT_TRUE(s.controllers[0].nominal_pose.generated);
  EXPECT_EQ(s.controllers[0].nominal_pose.spec.com_shift, Eigen::Vector3d(0, 0.02, 0));
  EXPECT_EQ(s.overrides.size(), 5u);
  // the file itself is untouched
  EXPECT_EQ(LoadScenario(path).duration, 0.3);
  EXPECT_TRUE(LoadScenario(path).overrides.empty());
}

struct BrokenOverride {
  const char* name;
  const char* assignment;
  const char* message;  // a part of the one-line error
};

class BrokenOverrideTest : public ::testing::TestWithParam<BrokenOverride> {};

TEST_P(BrokenOverrideTest, OneClearErrorNamingTheFileAndTheOverride) {
  const BrokenOverride& c = GetParam();
  const std::string path = WriteScenario(std::string("override_") + c.name, kValid);
  std::string error;
  try {
    LoadScenario(path, {c.assignment});
  } catch (const Error& e) {
    error = e.what();
  }
  ASSERT_FALSE(error.empty()) << c.assignment;
  EXPECT_EQ(error.rfind(path, 0), 0u) << error;
  EXPECT_NE(error.find(c.message), std::string::npos) << error;
  EXPECT_NE(error.find(c.assignment), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BrokenOverrideTest,
    ::testing::Values(
        BrokenOverride{"no_equals", "duration", "expected KEY=VALUE"},
        BrokenOverride{"no_key", "=3", "expected KEY=VALUE"},
        BrokenOverride{"index_out_of_range", "pushes.3.force=[1, 0, 0]", "has 1 entries, no 3"},
        BrokenOverride{"name_on_a_list", "pushes.first.force=[1, 0, 0]", "'first' is no index"},
        BrokenOverride{"missing_step", "tuning.kp=3", "has no key 'tuning'"},
        BrokenOverride{"into_a_value", "duration.x=3", "holds a value, not keys"},
        BrokenOverride{"empty_step", "expect..upright=true", "an empty step"},
        BrokenOverride{"not_yaml", "duration=[1", "the value is not yaml"},
        BrokenOverride{"unknown_key", "controllers.0.gain=3", "unknown key 'gain'"},
        BrokenOverride{"bad_value", "duration=-1", "'duration' must be at least 0.01 s"},
        BrokenOverride{"late_push", "duration=0.1",
                       ":11: the push starts at 0.1 s, when the run has ended (duration 0.1 s)"},
        BrokenOverride{"duplicate_key", "expect={upright: true, upright: false}",
                       "key 'upright' given twice"},
        BrokenOverride{"not_utf8", "name=probe\xff", "not valid UTF-8"},
        BrokenOverride{"nan_value", "duration=.nan", "must be finite"}),
    [](const ::testing::TestParamInfo<BrokenOverride>& info) { return info.param.name; });

TEST(ScenarioLoaderTest, SamplesDefaultToTwentyOrTwoKPlusTwo) {
  // eq. (23)'s fit needs 2k samples: order 26 works without a samples key
  Scenario s = LoadScenario(WriteScenario("samples", kValid), {"controllers.0.order=26"});
  EXPECT_EQ(s.controllers[0].sampling.samples, 54);
  s = LoadScenario(WriteScenario("samples", kValid), {"controllers.0.order=9"});
  EXPECT_EQ(s.controllers[0].sampling.samples, 20);
  s = LoadScenario(WriteScenario("samples", kValid), {"controllers.0.order=10"});
  EXPECT_EQ(s.controllers[0].sampling.samples, 22);
  // a given count stands, whatever the order
  s = LoadScenario(WriteScenario("samples", kValid),
                   {"controllers.0.order=26", "controllers.0.samples=60"});
  EXPECT_EQ(s.controllers[0].sampling.samples, 60);
}

TEST(ScenarioLoaderTest, OddSizeWithoutVideoAndTheShortestDurationAreAccepted) {
  Scenario s = LoadScenario(WriteScenario("odd", kValid),
                            {"render={width: 641, height: 479, video: false}", "pushes=[]",
                             "duration=0.01"});
  EXPECT_EQ(s.render.width, 641);
  EXPECT_EQ(s.duration, 0.01);
}

TEST(ScenarioLoaderTest, PathOverTheLimitIsAnError) {
  // 5000 characters: ENAMETOOLONG, an Error rather than std::filesystem's exception
  const std::string path = "/tmp/" + std::string(5000, 'a') + ".yaml";
  EXPECT_NE(ErrorOf(path, false).find(": cannot open file: File name too long"),
            std::string::npos);
}

TEST(ScenarioLoaderTest, MissingFileIsAnError) {
  EXPECT_NE(ErrorOf("/nonexistent/scenario.yaml", false).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace hbal
