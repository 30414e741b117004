// θ_ref of eq. (31) as a scenario sets it (reference_pose:), and a run whose torques run away
// before it diverges, reported as a divergence
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "paper_shoulder_push.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the paper's torso transition on the paper-class robot, k = 2 (scenarios/paper/
// torso_forward_k2.yaml) for `duration` s, with `reference` as its reference_pose (empty: none)
Scenario TorsoForward(const std::string& reference, double duration = 4) {
  const testing::ScopedTempDir folder("reference_pose");
  std::string text = "name: torso\nrobot: " + testing::RepoPath("mjcf/humanoid_paper.xml") +
                     "\nduration: " + std::to_string(duration) +
                     "\ninitial_pose: upright\ncontrollers:\n"
                     "  - nominal_pose: {from: upright, torso_pitch: 0.5}\n"
                     "    contacts: [left_foot, right_foot]\n    order: 2\n";
  if (!reference.empty()) text += "    reference_pose: " + reference + "\n";
  return LoadScenario(folder.Write("torso.yaml", text));
}

TEST(ReferencePoseTest, TheNominalPoseGivenAsAReferenceIsTheDefaultToTheBit) {
  // the nominal pose's own spec as θ_ref: the same ik, so the same pose, set on the controller
  const RunResult plain = RunScenario(TorsoForward("", 0.5));
  const RunResult held = RunScenario(TorsoForward("{from: upright, torso_pitch: 0.5}", 0.5));
  EXPECT_EQ(plain.trajectory.rows, held.trajectory.rows);
}

TEST(ReferencePoseTest, TheInitialPoseHeldKeepsTheTorsoBack) {
  // measured: the nominal reading reaches the pose (final joint error 0.011 rad), θ_ref = the
  // initial pose ends 0.39 rad from it (docs/results.md, "The eighth outcome"): 0.05 and 0.3
  // are the scenario's threshold and a bound well under the measured 0.39
  const RunResult nominal = RunScenario(TorsoForward("nominal"));
  const RunResult initial = RunScenario(TorsoForward("initial"));
  EXPECT_LT(nominal.final_joint_error, 0.05);
  EXPECT_GT(initial.final_joint_error, 0.3);
  EXPECT_FALSE(initial.fell);
}

TEST(ReferencePoseTest, APathEndsWhereItsEndPoseHeldWouldAndIsBehindItOnTheWay) {
  // a 2 s path from the initial pose: at 1 s the torso lags the nominal reading's (which has
  // moved most of the way), by 4 s the two end within 1e-3 rad of each other (measured 1e-4)
  const std::string path = "{from: initial, to: nominal, duration: 2}";
  const RunResult early_path = RunScenario(TorsoForward(path, 1));
  const RunResult early_nominal = RunScenario(TorsoForward("nominal", 1));
  EXPECT_GT(early_path.final_joint_error, early_nominal.final_joint_error + 0.05);
  const RunResult late = RunScenario(TorsoForward(path));
  const RunResult nominal = RunScenario(TorsoForward("nominal"));
  EXPECT_NEAR(late.final_joint_error, nominal.final_joint_error, 1e-3);
}

TEST(ReferencePoseTest, ABadReferenceIsOneErrorAtItsLine) {
  try {
    RunScenario(TorsoForward("crouch"));
    FAIL() << "an unknown pose ran";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("torso.yaml:9: controller 'balance': reference_pose: "),
              std::string::npos)
        << e.what();
  }
  try {
    TorsoForward("{to: nominal}");
    FAIL() << "a path without a duration loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'reference_pose' with 'to' needs 'duration'"),
              std::string::npos)
        << e.what();
  }
}

// the paper's shoulder push at k = 2 on its robot: its torques pass the runaway bound 12 ms
// before mujoco gives up (measured 2.338 and 2.350 s), and the fall says so
TEST(ReferencePoseTest, TorquesThatRunAwayMakeTheFallADivergence) {
  const Scenario s = testing::PaperShoulderPush(2);
  const RunResult r = RunScenario(s);
  ASSERT_TRUE(r.fell);
  // 10 m |g| h of a 60 kg robot with its com near 0.9 m: 5.3 kN·m
  EXPECT_GT(r.torque_runaway_bound, 4e3);
  EXPECT_LT(r.torque_runaway_bound, 7e3);
  ASSERT_GE(r.torque_runaway_time, 0);
  EXPECT_LE(r.torque_runaway_time, r.fall_time);
  EXPECT_EQ(r.fall_reason.rfind("the simulation diverged: torques past ", 0), 0u) << r.fall_reason;
  // the paper's k = 5 recovers: its torques never run away (measured peak 118 N·m)
  const RunResult k5 = RunScenario(testing::PaperShoulderPush(5));
  EXPECT_FALSE(k5.fell);
  EXPECT_LT(k5.torque_runaway_time, 0);
}

}  // namespace
}  // namespace hbal
