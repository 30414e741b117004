// the expectations issue 16 added: recovered, q_within, com_reached, solver_agreement, and the
// fidelity of every controller phase.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/error.h"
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
  scenario.expect.recovered = true;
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
  scenario.expect.recovered = false;
  EXPECT_FALSE(Judged(scenario, still, "recovered").passed);
}

TEST(ExpectationsTest, QWithinIsTheTimeQFirstPassedItsLimit) {
  Scenario scenario;
  scenario.duration = 3;
  scenario.expect.q_within = Expectations::QWithin{0.5, 1.05};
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
  scenario.expect.com_reached = Expectations::ComReached{0.01, 0.87};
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
  scenario.expect.solver_agreement.reset();  // solver_agreement: false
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

TEST(ExpectationsTest, LoaderReadsTheNewKeysAndRefusesWrongOnes) {
  const Scenario s = Load("keys", R"(duration: 1
expect:
  recovered: true
  recovery: {window: 0.25, q_max: 0.1}
  q_within: {limit: 0.5, until: 0.9}
  com_reached: {within: 0.02, by: 0.5}
  solver_agreement: false
)");
  EXPECT_TRUE(*s.expect.recovered);
  EXPECT_EQ(s.expect.recovery.window, 0.25);
  EXPECT_EQ(s.expect.recovery.q_max, 0.1);
  EXPECT_EQ(s.expect.recovery.qdot_max, 0.1);  // the default stays
  EXPECT_EQ(s.expect.q_within->until, 0.9);
  EXPECT_EQ(s.expect.com_reached->within, 0.02);
  EXPECT_FALSE(s.expect.solver_agreement.has_value());
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  q_within: {limit: 0.5}\n"), Error);
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  recovery: {windw: 1}\n"), Error);
  EXPECT_THROW(Load("bad", "duration: 1\nexpect:\n  solver_agreement: -1\n"), Error);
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
