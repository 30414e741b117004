// controller: mpc in a scenario (issue 20): the keys, their defaults and errors, and a short run
// that counts the mpc's solves and fallbacks for summary.json.
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// a k = 2 controller on the humanoid; `extra` lines go into the controller's entry
std::string Write(const std::string& name, const std::string& extra, double duration = 0.3) {
  static const testing::ScopedTempDir folder("mpc_scenario");
  return folder.Write(name + ".yaml", "name: " + name + "\nrobot: " + testing::HumanoidPath() +
                                          "\nduration: " + std::to_string(duration) +
                                          "\ninitial_pose: upright\ncontrollers:\n"
                                          "  - {nominal_pose: upright, order: 2" +
                                          extra + "}\n");
}

std::string ErrorOf(const std::string& extra) {
  try {
    LoadScenario(Write("bad", extra));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MpcScenarioTest, LqrIsTheDefaultAndMpcTakesItsParameters) {
  EXPECT_EQ(LoadScenario(Write("plain", "")).controllers[0].parameters.controller, "lqr");
  const Scenario s = LoadScenario(Write(
      "mpc", ", controller: mpc, mpc: {horizon: 0.4, dt: 0.01, moves: 8, cop_margin: 0.005, "
             "min_normal_force: 10, joint_ranges: true, joint_margin: 0.05, max_iterations: 50}"));
  const ControlParameters& p = s.controllers[0].parameters;
  EXPECT_EQ(p.controller, "mpc");
  EXPECT_EQ(p.mpc.horizon, 0.4);
  EXPECT_EQ(p.mpc.dt, 0.01);
  EXPECT_EQ(p.mpc.moves, 8);
  EXPECT_EQ(p.mpc.cop_margin, 0.005);
  EXPECT_EQ(p.mpc.min_normal_force, 10);
  EXPECT_TRUE(p.mpc.joint_ranges);
  EXPECT_EQ(p.mpc.joint_margin, 0.05);
  EXPECT_EQ(p.mpc.max_iterations, 50);
  // the defaults (control_defaults.h): 0.5 s in 25 stages of 20 ms, one correction each
  const MpcParameters d =
      LoadScenario(Write("d", ", controller: mpc")).controllers[0].parameters.mpc;
  EXPECT_EQ(d.horizon, 0.5);
  EXPECT_EQ(d.dt, 0.02);
  EXPECT_EQ(d.moves, 25);
  EXPECT_FALSE(d.joint_ranges);
}

TEST(MpcScenarioTest, BadKeysAreErrorsNamingThem) {
  EXPECT_NE(ErrorOf(", controller: pid").find("'controller' must be lqr or mpc"),
            std::string::npos);
  EXPECT_NE(ErrorOf(", mpc: {horizon: 1}").find("'mpc' needs controller: mpc"), std::string::npos);
  EXPECT_NE(ErrorOf(", controller: mpc, mpc: {moves: 26}").find("'moves' must be 1..25"),
            std::string::npos);
  EXPECT_NE(ErrorOf(", controller: mpc, mpc: {horizon: 0.01}").find("at least one stage"),
            std::string::npos);
  EXPECT_NE(ErrorOf(", controller: mpc, mpc: {dt: 0}").find("'dt' must be positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf(", controller: mpc, mpc: {steps: 3}").find("steps"), std::string::npos);
  EXPECT_NE(ErrorOf(", controller: mpc, mpc: {horizon: 100, dt: 0.001, moves: 1}")
                .find("at most 10000 stages"),
            std::string::npos);
}

TEST(MpcScenarioTest, ARunCountsTheMpcsSolvesAndFallbacks) {
  // standing still 50 ms: one mpc solve per 1 ms step, none infeasible; an lqr run has none
  const RunResult mpc = RunScenario(LoadScenario(Write("run_mpc", ", controller: mpc", 0.05)));
  EXPECT_EQ(mpc.mpc_solves, 50);
  EXPECT_EQ(mpc.mpc_fallbacks, 0);
  EXPECT_EQ(mpc.mpc_constrained, 0);  // at rest no limit is near
  EXPECT_FALSE(mpc.fell);
  const RunResult lqr = RunScenario(LoadScenario(Write("run_lqr", "", 0.05)));
  EXPECT_EQ(lqr.mpc_solves, 0);
}

}  // namespace
}  // namespace hbal
