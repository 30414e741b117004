#include "scenario/report.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scenario/expectation.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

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

}  // namespace
}  // namespace hbal
