// the reduced model of a push run is driven by the push too (Ûᵀ J_pᵀ F beside u, eq. 28), so
// q_fidelity compares like with like: the paper's shoulder push, k = 5, on its robot
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "paper_shoulder_push.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(PushFidelityTest, TheReducedModelMovesWithThePushAsTheRobotDoes) {
  const Scenario s = testing::PaperShoulderPush(5);
  const RunResult r = RunScenario(s);
  ASSERT_FALSE(r.fell);
  const Trajectory& t = r.trajectory;
  double full = 0, reduced = 0, before = 0;
  for (const auto& row : t.rows) {
    for (int i = 1; i <= 5; ++i) {
      const double q = std::abs(row[t.Column("q" + std::to_string(i))]);
      const double qred = std::abs(row[t.Column("qred" + std::to_string(i))]);
      full = std::max(full, q);
      reduced = std::max(reduced, qred);
      if (row[t.Column("time")] < 0.1 - 1e-9) before = std::max(before, qred);
    }
  }
  // before the push both sit at the pose (the reduced model starts there, at rest: 1e-12)
  EXPECT_LE(before, 1e-12);
  // measured: the largest |q| 0.222 of the robot, 0.243 of the reduced model (before the push
  // drove it, 0: it never left the pose). within a factor of two either way: the same event
  EXPECT_GT(reduced, 0.5 * full);
  EXPECT_LT(reduced, 2 * full);
  // the fidelity number is there, and says the two agree to a fraction of the motion (measured
  // 0.28; a reduced model flat at zero gives none, one moving the wrong way over 1)
  EXPECT_GT(r.fidelity_overall, 0);
  EXPECT_LT(r.fidelity_overall, 0.5);
}

TEST(PushFidelityTest, AStandHasItsRmsThoughNoNormalisedNumber) {
  // robot A standing 1 s at k = 2: the reduced model starts at rest at its pose and stays, so
  // nothing normalises the difference; its rms is the robot's own |q| (the README's stand stays
  // within 5.1e-4, so 1e-3 bounds it)
  const testing::ScopedTempDir folder("stand_fidelity");
  const RunResult r = RunScenario(LoadScenario(folder.Write(
      "stand.yaml", "name: stand\nrobot: " + testing::HumanoidPath() +
                        "\nduration: 1\ninitial_pose: upright\ncontrollers:\n"
                        "  - {nominal_pose: upright, contacts: [left_foot, right_foot], "
                        "order: 2}\n")));
  EXPECT_LT(r.fidelity_overall, 0);
  EXPECT_GE(r.fidelity_rms, 0);
  EXPECT_LT(r.fidelity_rms, 1e-3);
  EXPECT_FALSE(r.fidelity_phases[0].undefined_reason.empty());
}

}  // namespace
}  // namespace hbal
