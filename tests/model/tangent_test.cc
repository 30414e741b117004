// qpos ⊖ qpos0 and qpos ⊕ dq against quaternion algebra done here with Eigen: the free joint's
// rotation vector is in the body frame, its translation in the world frame, hinges subtract.
#include "model/tangent.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

class TangentTest : public ::testing::Test {
 protected:
  TangentTest() : robot_(Robot::Load(testing::HumanoidPath())), m_(robot_.model()) {}

  // upright moved: base shifted and turned by a random rotation, every hinge by up to 0.3 rad
  VectorXd RandomPose(std::mt19937& rng) const {
    std::uniform_real_distribution<double> uniform(-1, 1);
    VectorXd qpos = robot_.PoseQpos("upright");
    for (int i = 0; i < 3; ++i) qpos[i] += 0.2 * uniform(rng);
    const Quaterniond turn(Eigen::AngleAxisd(
        1.5 * std::abs(uniform(rng)), Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized()));
    const Quaterniond q = Base(qpos) * turn;
    qpos.segment<4>(3) << q.w(), q.x(), q.y(), q.z();
    for (int i = 7; i < m_->nq; ++i) qpos[i] += 0.3 * uniform(rng);
    return qpos;
  }
  static Quaterniond Base(const VectorXd& qpos) {
    return Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]);
  }

  Robot robot_;
  const mjModel* m_;
};

TEST_F(TangentTest, DifferenceIsTheBodyFrameRotationVectorAndPlainSubtraction) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd a = RandomPose(rng), b = RandomPose(rng);
    const VectorXd dq = PoseDifference(m_, a, b);
    ASSERT_EQ(dq.size(), m_->nv);
    // the base: world-frame translation, and ω with b = a ⊗ exp(ω), ω in a's body frame
    EXPECT_LE((dq.head<3>() - (b.head<3>() - a.head<3>())).norm(), 1e-15);
    const Eigen::AngleAxisd relative(Base(a).conjugate() * Base(b));
    const Vector3d omega = relative.angle() * relative.axis();
    // the rotation vector of an angle under 3 rad, rounding of a few quaternion products
    EXPECT_LE((dq.segment<3>(3) - omega).norm(), 1e-12)
        << dq.segment<3>(3).transpose() << " vs " << omega.transpose();
    // hinges: b − a
    EXPECT_LE((dq.tail(m_->nv - 6) - (b.tail(m_->nq - 7) - a.tail(m_->nq - 7))).norm(), 1e-15);
  }
}

TEST_F(TangentTest, IntegrationUndoesTheDifference) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd a = RandomPose(rng), b = RandomPose(rng);
    const VectorXd back = IntegratePose(m_, a, PoseDifference(m_, a, b));
    // positions and hinges to rounding; the quaternion up to its sign (q and −q are one
    // rotation): the angle between them
    EXPECT_LE((back.head<3>() - b.head<3>()).norm(), 1e-14);
    EXPECT_LE((back.tail(m_->nq - 7) - b.tail(m_->nq - 7)).norm(), 1e-14);
    EXPECT_LE(Base(back).angularDistance(Base(b)), 1e-12);
    EXPECT_NEAR(Base(back).norm(), 1.0, 1e-14);  // mj_integratePos normalises
  }
}

TEST_F(TangentTest, IntegrationTurnsTheBaseAboutItsOwnAxes) {
  // the base turned 90° about world z first, then 0.3 rad about its body x: the body x axis
  // is world y, so the result is R_z(90°) R_x(0.3) — not R_x(0.3) R_z(90°)
  VectorXd qpos = robot_.PoseQpos("upright");
  const Quaterniond yaw(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  qpos.segment<4>(3) << yaw.w(), yaw.x(), yaw.y(), yaw.z();
  VectorXd dq = VectorXd::Zero(m_->nv);
  dq[3] = 0.3;
  dq[0] = 0.1;  // and 0.1 m along world x
  const VectorXd moved = IntegratePose(m_, qpos, dq);
  const Quaterniond expected = yaw * Quaterniond(Eigen::AngleAxisd(0.3, Vector3d::UnitX()));
  EXPECT_LE(Base(moved).angularDistance(expected), 1e-14);
  EXPECT_NEAR(moved[0], qpos[0] + 0.1, 1e-15);
  EXPECT_EQ(moved[1], qpos[1]);
}

TEST_F(TangentTest, ScaleMultipliesTheStepAndFiniteDifferencesRecoverIt) {
  std::mt19937 rng(5);
  const VectorXd a = RandomPose(rng);
  std::normal_distribution<double> normal;
  VectorXd v(m_->nv);
  for (int i = 0; i < m_->nv; ++i) v[i] = normal(rng);
  // qpos ⊕ (2·v) with scale 2 is qpos ⊕ 2v
  const VectorXd scaled = IntegratePose(m_, a, v, 2.0), doubled = IntegratePose(m_, a, 2 * v);
  EXPECT_LE(PoseDifference(m_, scaled, doubled).norm(), 1e-14);
  // the derivative of t ↦ a ⊕ t v at 0 is v: a central difference of h = 1e-5 is exact up to
  // rounding over 2h (1e-16 / 1e-5), 1e-9 asked
  const double h = 1e-5;
  const VectorXd derivative =
      PoseDifference(m_, IntegratePose(m_, a, v, -h), IntegratePose(m_, a, v, h)) / (2 * h);
  EXPECT_LE((derivative - v).norm(), 1e-9 * v.norm());
}

}  // namespace
}  // namespace hbal
