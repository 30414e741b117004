#include "control/reference_path.h"

#include <cmath>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "model/tangent.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::VectorXd;

// robot A from its upright keyframe to the same pose turned 0.3 rad about z, moved 0.1 m in x
// and with every hinge 0.2 rad further: a path over both the free joint and the hinges
class ReferencePathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    from_ = robot_.PoseQpos("upright");
    VectorXd step = VectorXd::Constant(m()->nv, 0.2);
    step.head(6) << 0.1, 0, 0, 0, 0, 0.3;
    to_ = IntegratePose(m(), from_, step);
  }
  const mjModel* m() const { return robot_.model(); }

  Robot robot_ = Robot::Load(testing::HumanoidPath());
  VectorXd from_, to_;
};

TEST_F(ReferencePathTest, StartsAndEndsAtItsPosesAtRest) {
  const double duration = 1.5;
  ReferencePath path(m(), from_, to_, duration);
  ASSERT_TRUE(path.moving());
  VectorXd q, v, a;
  // 1e-12: the tangent's round trip through a quaternion, nothing more
  path.At(m(), 0, &q, &v, &a);
  EXPECT_LE(PoseDifference(m(), from_, q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(v.cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(a.cwiseAbs().maxCoeff(), 0);
  path.At(m(), duration, &q, &v, &a);
  EXPECT_EQ(q, to_);  // the end pose itself from t = duration on
  EXPECT_EQ(v.cwiseAbs().maxCoeff(), 0);
  path.At(m(), 10, &q, &v, &a);
  EXPECT_EQ(q, to_);
  // just before the end: nearly there and nearly still (s(x) = 1 − O((1 − x)³))
  path.At(m(), duration * 0.999, &q, &v, &a);
  EXPECT_LE(PoseDifference(m(), q, to_).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LE(v.cwiseAbs().maxCoeff(), 1e-5);
}

TEST_F(ReferencePathTest, MidwayIsHalfTheWayAtItsPeakSpeed) {
  const double duration = 2;
  ReferencePath path(m(), from_, to_, duration);
  VectorXd q, v, a;
  path.At(m(), duration / 2, &q, &v, &a);
  const VectorXd tangent = PoseDifference(m(), from_, to_);
  // s(1/2) = 1/2, s'(1/2) = 15/8 per T, s''(1/2) = 0 (minimum jerk); 1e-12: round-off
  EXPECT_LE((PoseDifference(m(), from_, q) - 0.5 * tangent).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((v - 1.875 / duration * tangent).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(a.cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(ReferencePathTest, VelocityAndAccelerationAreThePathsDerivatives) {
  const double duration = 1;
  ReferencePath path(m(), from_, to_, duration);
  VectorXd q0, q1, v0, v1, a, unused;
  const double h = 1e-6;
  for (double t : {0.1, 0.3, 0.7, 0.9}) {
    path.At(m(), t - h, &q0, &v0, &unused);
    path.At(m(), t + h, &q1, &v1, &unused);
    VectorXd q, v;
    path.At(m(), t, &q, &v, &a);
    // central differences: O(h²) of the quintic's third derivative (≤ 60 |v|) and round-off
    // of 1e-16 / h: 1e-7 on a tangent of 0.3
    EXPECT_LE((PoseDifference(m(), q0, q1) / (2 * h) - v).cwiseAbs().maxCoeff(), 1e-7) << t;
    EXPECT_LE(((v1 - v0) / (2 * h) - a).cwiseAbs().maxCoeff(), 1e-7) << t;
  }
}

TEST_F(ReferencePathTest, APoseHeldIsItsPoseAtRest) {
  ReferencePath path(m(), from_, to_, 0);
  EXPECT_FALSE(path.moving());
  VectorXd q, v, a;
  path.At(m(), 0.5, &q, &v, &a);
  EXPECT_EQ(q, to_);
  EXPECT_EQ(v.cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ(a.cwiseAbs().maxCoeff(), 0);
}

}  // namespace
}  // namespace hbal
