#include "scenario/report.h"

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"

namespace hbal {
namespace {

// the fidelity_max expectation on a run whose overall fidelity is `fidelity`
ExpectationResult FidelityExpectation(double fidelity, double limit) {
  Scenario scenario;
  scenario.expect = ParseExpectations("fidelity_max: " + std::to_string(limit));
  RunResult result;
  result.fidelity_overall = fidelity;
  for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
    if (e.name == "fidelity_max") return e;
  }
  ADD_FAILURE() << "no fidelity_max expectation";
  return {};
}

TEST(ReportTest, FidelityMaxComparesTheOverallFidelity) {
  EXPECT_TRUE(FidelityExpectation(0.08, 0.15).passed);
  EXPECT_EQ(FidelityExpectation(0.08, 0.15).value, 0.08);
  EXPECT_EQ(FidelityExpectation(0.08, 0.15).limit, 0.15);
  EXPECT_TRUE(FidelityExpectation(0.15, 0.15).passed);  // at most the limit
  EXPECT_FALSE(FidelityExpectation(0.16, 0.15).passed);
  // −1: no controlled step was compared, so nothing vouches for the model
  EXPECT_FALSE(FidelityExpectation(-1, 0.15).passed);
}

TEST(ReportTest, NoFidelityExpectationUnlessAsked) {
  Scenario scenario;
  RunResult result;
  for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
    EXPECT_NE(e.name, "fidelity_max");
  }
}

// capture_inside: whether the capture point stayed in the support polygon, as expected
TEST(ReportTest, CaptureInsideComparesWhetherTheCapturePointLeft) {
  auto passed = [](bool expected, double outside_time) {
    Scenario scenario;
    scenario.expect =
        ParseExpectations(std::string("capture_inside: ") + (expected ? "true" : "false"));
    RunResult result;
    result.capture_outside_time = outside_time;
    for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
      if (e.name == "capture_inside") return e.passed;
    }
    ADD_FAILURE() << "no capture_inside expectation";
    return false;
  };
  EXPECT_TRUE(passed(true, -1));    // never left
  EXPECT_FALSE(passed(true, 0.2));  // left at 0.2 s
  EXPECT_TRUE(passed(false, 0.2));
  EXPECT_FALSE(passed(false, -1));
}

// summary.json names the mujoco the run used, the library's own version string (2.2.2 or 3.5.0:
// the outcomes differ between them, docs/results.md); exact
TEST(ReportTest, SummaryNamesTheMujocoVersion) {
  testing::ScopedTempDir dir("report");
  Scenario scenario;
  scenario.name = "version";
  WriteSummary(scenario, RunResult(), {}, dir.File("summary.json"));
  std::ifstream file(dir.File("summary.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_EQ(json.at("mujoco_version"), std::string(mj_versionString()));
  EXPECT_EQ(mj_version(), mjVERSION_HEADER);  // the library the header is of (rpath)
}

}  // namespace
}  // namespace hbal
