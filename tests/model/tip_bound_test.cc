#include "model/tip_bound.h"

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "model/mujoco_compat.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// a uniform 60 kg block 1 m tall on a 0.22 m x 0.14 m base: a rigid body whose tipping mujoco
// simulates, to hold the bound against
class TipBoundBlockTest : public ::testing::Test {
 protected:
  TipBoundBlockTest() {
    // a folder per test (ctest runs the cases of this fixture in parallel processes), gone
    // once the robot is loaded
    const testing::ScopedTempDir folder("tip_bound");
    const std::string path = folder.File("block.xml");
    std::ofstream(path) << R"(<mujoco>
  <option timestep="0.001"/>
  <worldbody>
    <geom type="plane" size="5 5 .1"/>
    <body name="block" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size=".11 .07 .5" mass="60"/>
    </body>
  </worldbody>
</mujoco>)";
    robot_ = std::make_unique<Robot>(Robot::Load(path));
    block_ = robot_->BodyId("block");
    // settle into the soft contact first, so the bound and the pushes start from rest
    MjDataPtr d = robot_->MakeData();
    for (int i = 0; i < 500; ++i) mj_step(robot_->model(), d.get());
    rest_ = Eigen::Map<Eigen::VectorXd>(d->qpos, robot_->nq());
  }

  // the block's largest tilt from vertical over 3 s, the force held 0.1 s from t = 0 at
  // (0, 0, 0.3) in the block's frame (0.8 m up), along +x
  double MaxTiltAfterPush(double force, double* final_tilt) {
    const mjModel* m = robot_->model();
    MjDataPtr d = robot_->MakeData();
    Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = rest_;
    double max_tilt = 0;
    for (int i = 0; i < 3000; ++i) {
      mju_zero(d->xfrc_applied, 6 * m->nbody);
      mj_step1(m, d.get());
      if (d->time < 0.1) {
        double f[3] = {force, 0, 0}, torque[3] = {0, 0, 0}, local[3] = {0, 0, 0.3}, world[3];
        mjcompat::MulMatVec3(world, d->xmat + 9 * block_, local);
        mju_addTo3(world, d->xpos + 3 * block_);
        mj_applyFT(m, d.get(), f, torque, world, block_, d->qfrc_applied);
      }
      mj_step2(m, d.get());
      mju_zero(d->qfrc_applied, m->nv);
      double tilt = std::acos(std::min(1.0, d->xmat[9 * block_ + 8]));
      max_tilt = std::max(max_tilt, tilt);
    }
    *final_tilt = std::acos(std::min(1.0, d->xmat[9 * block_ + 8]));
    return max_tilt;
  }

  TipBound Bound(double duration, double max_step = 1e-3) {
    return ComputeTipBound(robot_->model(), robot_->data(), rest_, {block_}, block_,
                           Eigen::Vector3d(0, 0, 0.3), {1, 0}, duration, max_step);
  }

  std::unique_ptr<Robot> robot_;
  int block_ = -1;
  Eigen::VectorXd rest_;
};

TEST_F(TipBoundBlockTest, GeometryIsTheBlocks) {
  TipBound bound = Bound(0.1);
  // edge 0.11 m ahead, push 0.8 m up, J = m((0.22² + 1²)/12 + 0.11² + 0.5²) about the edge;
  // 1 mm: how far the block sinks into mujoco's soft contact
  EXPECT_NEAR(bound.edge_distance, 0.11, 1e-3);
  EXPECT_NEAR(bound.lever, 0.8, 1e-3);
  double inertia = 60 * ((0.22 * 0.22 + 1) / 12 + 0.11 * 0.11 + 0.5 * 0.5);
  EXPECT_NEAR(bound.inertia, inertia, 1e-2 * inertia);
  double barrier = 60 * 9.81 * (std::hypot(0.11, 0.5) - 0.5);
  EXPECT_NEAR(bound.barrier, barrier, 2e-2 * barrier);
}

// the default 1 ms rk4 steps against 20 µs ones, for pushes of 0.1, 1 and 3 s: the force the
// same to the bisection's 1e-9. the 3 s push in 100 steps of 30 ms moves it (5e-10 measured):
// the comparison can tell a coarser step
TEST_F(TipBoundBlockTest, OneMillisecondStepsGiveTheForceOfFineOnes) {
  double error_3s = 0;
  for (double duration : {0.1, 1.0, 3.0}) {
    const double fine = Bound(duration, 2e-5).force;
    EXPECT_NEAR(Bound(duration).force, fine, 1e-9 * fine) << duration << " s";
    error_3s = std::abs(Bound(duration).force - fine);
  }
  const double fine = Bound(3.0, 2e-5).force;
  EXPECT_GT(std::abs(Bound(3.0, 3e-2).force - fine), error_3s);
}

TEST_F(TipBoundBlockTest, ForceHeldBrieflyIsTheImpulseBound) {
  // the rk4 pivot with a 1 ms push against the closed form sqrt(2JE)/lever: the 1 ms of
  // gravity's restoring moment adds m g d·1 ms / lever ≈ 0.08 N·s of 17 (0.5%)
  TipBound bound = Bound(1e-3);
  EXPECT_NEAR(bound.force * 1e-3, bound.impulse, 1e-2 * bound.impulse);
  EXPECT_GT(bound.force * 1e-3, bound.impulse);
}

TEST_F(TipBoundBlockTest, MujocoBlockSurvivesJustUnderTheBoundAndTipsJustOver) {
  double force = Bound(0.1).force;
  // ±3%: mujoco's contact is soft (the pivot edge sinks and slides a little), which the rigid
  // pivot leaves out; measured, mujoco's threshold lies between 1.00 and 1.01 x the bound
  const double edge_angle = std::atan2(0.11, 0.5);
  double final_tilt = 0;
  double under = MaxTiltAfterPush(0.97 * force, &final_tilt);
  EXPECT_LT(under, edge_angle) << "tipped at 0.97 x " << force << " N";
  EXPECT_LT(final_tilt, edge_angle);  // still rocking, on its base
  double over = MaxTiltAfterPush(1.03 * force, &final_tilt);
  EXPECT_GT(final_tilt, 1.0) << "still up at 1.03 x " << force << " N (max tilt " << over << ")";
}

TEST(TipBoundTest, BadInputIsAnError) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  Eigen::VectorXd upright = robot.PoseQpos("upright");
  std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  int chest = robot.BodyId("chest");
  EXPECT_THROW(ComputeTipBound(robot.model(), robot.data(), upright, feet, chest, std::nullopt,
                               {0, 0}, 0.1), Error);
  EXPECT_THROW(ComputeTipBound(robot.model(), robot.data(), upright, feet, chest, std::nullopt,
                               {1, 0}, 0), Error);
  EXPECT_THROW(ComputeTipBound(robot.model(), robot.data(), upright, feet, chest, std::nullopt,
                               {1, 0}, std::nan("")), Error);
  for (double max_step : {0.0, -1e-3, std::nan("")}) {
    EXPECT_THROW(ComputeTipBound(robot.model(), robot.data(), upright, feet, chest, std::nullopt,
                                 {1, 0}, 0.1, max_step), Error) << max_step;
  }
  // standing on the left foot only, the com is beside it
  EXPECT_THROW(ComputeTipBound(robot.model(), robot.data(), upright, robot.BodyIds({"left_foot"}),
                               chest, std::nullopt, {1, 0}, 0.1), Error);
}

}  // namespace
}  // namespace hbal
