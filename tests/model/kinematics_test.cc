#include "model/kinematics.h"

#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

// ComVelocity against mj_subtreeVel's subtree_linvel[0], bit for bit, at 50 random states of
// robot A and of MuJoCo's own humanoid (another tree: bodies in another order, a floating
// torso with several children): the same sums in the same order give the same bits, so any
// difference is a changed order (a mujoco that sums otherwise fails here)
TEST(KinematicsTest, ComVelocityIsSubtreeVelsRootLinearVelocityBitForBit) {
  for (const std::string& path :
       {testing::HumanoidPath(), std::string("/usr/share/mujoco/model/humanoid/humanoid.xml")}) {
    Robot robot = Robot::Load(path);
    const mjModel* m = robot.model();
    mjData* d = robot.data();
    std::mt19937 random(7);
    std::normal_distribution<double> normal(0, 0.3);
    for (int trial = 0; trial < 50; ++trial) {
      mju_copy(d->qpos, m->qpos0, m->nq);
      for (int i = 7; i < m->nq; ++i) d->qpos[i] += normal(random);
      for (int i = 0; i < m->nv; ++i) d->qvel[i] = 3 * normal(random);
      mj_forward(m, d);
      const int stack = d->pstack;
      const Eigen::Vector3d velocity = ComVelocity(m, d);
      EXPECT_EQ(d->pstack, stack);
      mj_subtreeVel(m, d);
      EXPECT_EQ(std::memcmp(velocity.data(), d->subtree_linvel, 3 * sizeof(mjtNum)), 0)
          << path << " trial " << trial << ": " << velocity.transpose() << " against "
          << d->subtree_linvel[0] << " " << d->subtree_linvel[1] << " " << d->subtree_linvel[2];
      EXPECT_GT(velocity.norm(), 0);
    }
  }
}

}  // namespace
}  // namespace hbal
