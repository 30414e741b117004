// the expectations issue 16 added: recovered, q_within, com_reached, solver_agreement, and the
// fidelity of every controller phase.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "scenario/expectation.h"
#include "scenario/report.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the verdict on `name`, or a test failure when it was not judged
ExpectationResult Judged(const Scenario& scenario, const RunResult& result,
                         const std::string& name) {
  for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
    if (e.name == name) return e;
  }
  ADD_FAILURE() << "no " << name << " expectation";
  return {};
}

// a run that ended still and upright: each limit of recovered broken on its own must fail it
TEST(ExpectationsTest, RecoveredFailsOnEachOfItsConditions) {
  Scenario scenario;
  scenario.expect = ParseExpectations("recovered: true");
  RunResult still;
  still.end_window = {0.5, 0.01, 0.02, 0.001, 0.08, true};
  EXPECT_TRUE(Judged(scenario, still, "recovered").passed);
  auto broken = [&](auto change) {
    RunResult result = still;
    change(&result);
    return Judged(scenario, result, "recovered").passed;
  };
  EXPECT_FALSE(broken([](RunResult* r) { r->fell = true; }));
  EXPECT_FALSE(broken([](RunResult* r) { r->end_window.controlled = false; }));
  EXPECT_FALSE(broken([](RunResult* r) { r->end_window.q_max = 0.051; }));     // limit 0.05
  EXPECT_FALSE(broken([](RunResult* r) { r->end_window.qdot_max = 0.101; }));  // limit 0.1
  EXPECT_FALSE(broken([](RunResult* r) { r->end_window.tilt_max = 0.021; }));  // 0.02 rad
  EXPECT_FALSE(broken([](RunResult* r) { r->end_window.capture_margin = 0.009; }));  // 0.01 m
  // recovered: false asks for the opposite
  scenario.expect = ParseExpectations("recovered: false");
  EXPECT_FALSE(Judged(scenario, still, "recovered").passed);
}

TEST(ExpectationsTest, QWithinIsTheTimeQFirstPassedItsLimit) {
  Scenario scenario;
  scenario.duration = 3;
  scenario.expect = ParseExpectations("q_within: {limit: 0.5, until: 1.05}");
  RunResult result;
  result.q_exceed_time = 1.049;
  EXPECT_FALSE(Judged(scenario, result, "q_within").passed);
  result.q_exceed_time = 1.05;
  EXPECT_TRUE(Judged(scenario, result, "q_within").passed);
  result.q_exceed_time = -1;  // never: the whole duration
  EXPECT_EQ(Judged(scenario, result, "q_within").value, 3);
  EXPECT_TRUE(Judged(scenario, result, "q_within").passed);
}

TEST(ExpectationsTest, ComReachedNeedsTheComThereInTime) {
  Scenario scenario;
  scenario.expect = ParseExpectations("com_reached: {within: 0.01, by: 0.87}");
  RunResult result;
  result.com_reached_time = 0.87;
  EXPECT_TRUE(Judged(scenario, result, "com_reached").passed);
  result.com_reached_time = 0.871;
  EXPECT_FALSE(Judged(scenario, result, "com_reached").passed);
  result.com_reached_time = -1;  // never
  EXPECT_FALSE(Judged(scenario, result, "com_reached").passed);
}

// on by default, judged only when the other backend solved something
TEST(ExpectationsTest, SolverAgreementIsOnByDefaultAndFailsADisagreement) {
  Scenario scenario;
  RunResult result;
  for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
    EXPECT_NE(e.name, "solver_agreement") << "judged with nothing checked";
  }
  result.solver_check.us = {30.0};
  result.solver_check.max_objective_difference = 1e-12;
  EXPECT_TRUE(Judged(scenario, result, "solver_agreement").passed);
  result.solver_check.max_objective_difference = 2e-6;  // over the default 1e-6
  EXPECT_FALSE(Judged(scenario, result, "solver_agreement").passed);
  scenario.expect = ParseExpectations("solver_agreement: false");
  for (const ExpectationResult& e : EvaluateExpectations(scenario, result)) {
    EXPECT_NE(e.name, "solver_agreement");
  }
}

Scenario Load(const std::string& name, const std::string& body) {
  const testing::ScopedTempDir folder("expectations");
  return LoadScenario(folder.Write(name + ".yaml", "name: " + name + "\nrobot: " +
                                                      testing::HumanoidPath() +
                                                      "\ncontrollers:\n  - {order: 2}\n" + body));
}

// the keys as a scenario file gives them: each read value changes the verdict it should
TEST(ExpectationsTest, LoaderReadsTheNewKeysAndRefusesWrongOnes) {
  const Scenario s = Load("keys", R"(duration: 1
expect:
  recovered: true
  recovery: {window: 0.25, q_max: 0.1}
  q_within: {limit: 0.5, until: 0.9}
  com_reached: {within: 0.02, by: 0.5}
  solver_agreement: false
)");
  RunResult still;
  still.end_window = {0.25, 0.09, 0.02, 0.001, 0.08, true};  // |q| over the default 0.05
  EXPECT_TRUE(Judged(s, still, "recovered").passed);
  still.end_window.qdot_max = 0.101;  // the default limit 0.1 stays
  EXPECT_FALSE(Judged(s, still, "recovered").passed);
  RunResult result;
  result.q_exceed_time = 0.9;
  EXPECT_TRUE(Judged(s, result, "q_within").passed);
  result.q_exceed_time = 0.899;
  EXPECT_FALSE(Judged(s, result, "q_within").passed);
  result.com_reached_time = 0.5;
  EXPECT_TRUE(Judged(s, result, "com_reached").passed);
  result.solver_check.us = {30.0};
  result.solver_check.max_objective_difference = 1;
  for (const ExpectationResult& e : EvaluateExpectations(s, result)) {
    EXPECT_NE(e.name, "solver_agreement");
  }
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  q_within: {limit: 0.5}\n"), Error);
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  recovery: {windw: 1}\n"), Error);
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  solver_agreement: -1\n"), Error);
}

// the settings that steer a measurement, not only a verdict: recovery.window, the end window's
// length; com_reached.within and q_within.limit, what the run watches for (a 0.3 s stand: the
// com starts at the nominal's, and |q| leaves 0 as the contacts settle)
TEST(ExpectationsTest, SettingsReachTheirMeasurements) {
  const RunResult r = RunScenario(Load("measured", R"(duration: 0.3
expect:
  recovery: {window: 0.25}
  com_reached: {within: 0.02, by: 0.5}
  q_within: {limit: 1e-12, until: 0.1}
)"));
  EXPECT_NEAR(r.end_window.window, 0.25, 1e-12);  // 250 steps of 1 ms
  EXPECT_EQ(r.com_reached_time, 0);
  EXPECT_GE(r.q_exceed_time, 0);
  // without them: the default 0.5 s window (all 300 steps), and nothing watched
  const RunResult plain = RunScenario(Load("plain", "duration: 0.3\n"));
  EXPECT_NEAR(plain.end_window.window, 0.3, 1e-12);
  EXPECT_LT(plain.com_reached_time, 0);
  EXPECT_LT(plain.q_exceed_time, 0);
  EXPECT_EQ(plain.com_error_min, r.com_error_min);  // measured either way
}

// the bodies forward_min and final_support name are checked when the run starts, and
// forward_min measures the feet, then its own bodies
TEST(ExpectationsTest, TheBodiesExpectationsNameAreTheRobots) {
  const Scenario head = Load("head", "duration: 0.05\nexpect:\n  forward_min: {head: -1}\n");
  const RunResult r = RunScenario(head);
  ASSERT_EQ(r.forward_motion.size(), 3u);
  EXPECT_EQ(r.forward_motion[0].first, "left_foot");
  EXPECT_EQ(r.forward_motion[2].first, "head");
  EXPECT_TRUE(Judged(head, r, "forward_min head").passed);  // it moved less than 1 m back
  auto error = [](const Scenario& scenario) -> std::string {
    try {
      RunScenario(scenario);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const Scenario hand = Load("hand", "duration: 0.05\nexpect:\n  final_support: [left_hand]\n");
  EXPECT_EQ(error(hand),
            hand.path + ": expect: final_support: 'left_hand' is no controller's contact body");
  const Scenario tail = Load("tail", "duration: 0.05\nexpect:\n  forward_min: {tail: 0.1}\n");
  EXPECT_EQ(error(tail).rfind(tail.path + ": expect: forward_min: ", 0), 0u) << error(tail);
  EXPECT_NE(error(tail).find("unknown body 'tail'"), std::string::npos) << error(tail);
}

// stepping's first 1.2 s: three phases, each reduced model restarted from the measured state at
// its switch, so its first row has qred = q (the same Ûᵀ(θ ⊖ θ₀) of the same state: 1e-12)
TEST(ExpectationsTest, EveryPhaseHasItsOwnFidelityFromTheMeasuredState) {
  Scenario scenario = LoadScenario(testing::RepoPath("scenarios/stepping.yaml"),
                                   {"duration=1.2", "expect={}"});
  const RunResult r = RunScenario(scenario);
  ASSERT_GE(r.switches.size(), 2u);
  ASSERT_EQ(r.fidelity_phases.size(), r.switches.size() + 1);
  EXPECT_EQ(r.fidelity_overall, r.fidelity_phases[0].overall);  // the headline is phase 1
  const Trajectory& t = r.trajectory;
  for (size_t i = 1; i < r.fidelity_phases.size(); ++i) {
    const PhaseFidelity& phase = r.fidelity_phases[i];
    EXPECT_EQ(phase.controller, static_cast<int>(i));
    EXPECT_GE(phase.overall, 0) << phase.undefined_reason;
    EXPECT_NEAR(phase.start, r.switches[i - 1].time + r.timestep, 1e-9);
    const auto& row = t.rows[std::lround(phase.start / r.timestep)];
    for (int mode = 1; mode <= r.models[i].k; ++mode) {
      const std::string n = std::to_string(mode);
      EXPECT_NEAR(row[t.Column("qred" + n)], row[t.Column("q" + n)], 1e-12) << "phase " << i;
    }
  }
}

}  // namespace
}  // namespace hbal
