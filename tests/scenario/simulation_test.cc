#include "scenario/simulation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "model/error.h"
#include "scenario/report.h"
#include "scenario/scenario.h"
#include "test_paths.h"

namespace hbal {
namespace {

Scenario MakeScenario(const std::string& name, const std::string& body) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("hbal_sim_" + name + ".yaml")).string();
  std::ofstream(path) << "name: " << name << "\nrobot: " << testing::HumanoidPath() << "\n"
                      << body;
  return LoadScenario(path);
}

const char* kController = R"(initial_pose: upright
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2}
)";

TEST(SimulationTest, PushActsForItsIntervalWithItsForce) {
  Scenario s = MakeScenario("impulse", std::string("duration: 0.25\n") + kController +
                                           "pushes:\n  - {body: chest, force: [200, 0, 0], "
                                           "start: 0.1, end: 0.2}\n");
  RunResult r = RunScenario(s);
  const Trajectory& t = r.trajectory;
  const int time = t.Column("time"), push = t.Column("push_x");
  ASSERT_GE(push, 0);
  double impulse = 0, first = -1, last = -1;
  for (const auto& row : t.rows) {
    impulse += row[push] * 1e-3;
    if (row[push] != 0 && first < 0) first = row[time];
    if (row[push] != 0) last = row[time];
  }
  // 100 steps of 1 ms at 200 N: 20 N·s, rounding only
  EXPECT_NEAR(impulse, 20.0, 1e-9);
  EXPECT_NEAR(first, 0.1, 1e-9);
  EXPECT_NEAR(last, 0.199, 1e-9);
  EXPECT_EQ(static_cast<int>(t.rows.size()), 250);
  EXPECT_FALSE(r.fell);
  // the push moves the robot forward: the com has gained forward speed by 0.25 s
  const int com_x = t.Column("com_x");
  EXPECT_GT(t.rows.back()[com_x] - t.rows[0][com_x], 1e-3);
}

TEST(SimulationTest, SameScenarioSameNumbers) {
  Scenario s = MakeScenario("repeat", std::string("duration: 0.15\n") + kController +
                                          "pushes:\n  - {body: chest, force: [100, 30, 0], "
                                          "start: 0.05, end: 0.1, point: [0, -0.17, 0.3]}\n");
  RunResult a = RunScenario(s);
  RunResult b = RunScenario(s);
  ASSERT_EQ(a.trajectory.rows.size(), b.trajectory.rows.size());
  // deterministic: bit for bit, not approximately
  for (size_t i = 0; i < a.trajectory.rows.size(); ++i) {
    ASSERT_EQ(a.trajectory.rows[i], b.trajectory.rows[i]) << "row " << i;
  }
}

TEST(SimulationTest, AHardPushIsAFallAndTheRunGoesOnPassively) {
  // 600 N for 0.1 s (60 N·s) is three times what any of our controllers survives
  Scenario s = MakeScenario("fall", std::string("duration: 2.5\n") + kController +
                                        "pushes:\n  - {body: chest, force: [600, 0, 0], "
                                        "start: 0.1, end: 0.2}\nexpect: {upright: false}\n");
  RunResult r = RunScenario(s);
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fall_time, 0.2);
  EXPECT_FALSE(r.fall_reason.empty());
  // the record covers the whole duration; after the fall no qp is solved
  EXPECT_EQ(static_cast<int>(r.trajectory.rows.size()), 2500);
  EXPECT_LT(r.solves, 2500);
  EXPECT_EQ(r.trajectory.rows.back()[r.trajectory.Column("qp_status")], -1.0);
  std::vector<ExpectationResult> e = EvaluateExpectations(s, r);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].passed);  // it was expected to fall
}

TEST(SimulationTest, SeveralControllersAreRefusedForNow) {
  Scenario s = MakeScenario("two", std::string("duration: 0.1\n") + kController +
                                       "  - {nominal_pose: upright, order: 5}\n");
  EXPECT_THROW(RunScenario(s), Error);
}

}  // namespace
}  // namespace hbal
