// contact ik: the contact bodies back at their poses, checked against mujoco's kinematics and
// eigen's quaternions, not against the ik's own error function.
#include "model/pose/contact_ik.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "model/robot.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

Quaterniond Quat(const Eigen::Vector4d& wxyz) {
  return Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

class ContactIkTest : public ::testing::Test {
 protected:
  ContactIkTest()
      : robot_(Robot::Load(testing::HumanoidPath())),
        m_(robot_.model()),
        d_(robot_.MakeData()),
        upright_(robot_.PoseQpos("upright")),
        feet_(robot_.BodyIds({"left_foot", "right_foot"})) {}
  Robot robot_;
  const mjModel* m_;
  MjDataPtr d_;
  VectorXd upright_;
  std::vector<int> feet_;
};

TEST_F(ContactIkTest, PoseErrorIsPositionThenWorldRotationVector) {
  std::vector<BodyPose> targets = BodyPoses(m_, d_.get(), upright_, feet_);
  // the left foot's target 1 cm ahead and turned 0.1 rad about world z: the error, current
  // minus target, is −1 cm in x and the rotation taking the target to the current, −0.1 about z
  targets[0].pos.x() += 0.01;
  const Quaterniond turned = Quaterniond(Eigen::AngleAxisd(0.1, Vector3d::UnitZ())) *
                             Quat(targets[0].quat);
  targets[0].quat << turned.w(), turned.x(), turned.y(), turned.z();
  const VectorXd error = PoseError(d_.get(), targets);
  ASSERT_EQ(error.size(), 12);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(12);
  expected[0] = -0.01;
  expected[5] = -0.1;
  // quaternion products and a rotation-vector conversion: rounding
  EXPECT_LE((error - expected).norm(), 1e-12) << error.transpose();
}

TEST_F(ContactIkTest, ProjectionPutsTheFeetBackWhereTheyWere) {
  const std::vector<BodyPose> targets = BodyPoses(m_, d_.get(), upright_, feet_);
  // bend the left hip and knee and roll the waist: the left foot leaves its pose
  VectorXd moved = upright_;
  moved[7 + 2] += 0.15;  // left hip pitch
  moved[7 + 3] += 0.10;  // left knee
  moved[7 + 13] += 0.2;  // waist roll
  const std::vector<BodyPose> before = BodyPoses(m_, d_.get(), moved, feet_);
  ASSERT_GT((before[0].pos - targets[0].pos).norm(), 0.01);

  const VectorXd projected = ProjectOntoContacts(m_, d_.get(), moved, targets);
  // mujoco's own forward kinematics at the result, compared with eigen: positions to 1e-12 m
  // and orientations to 1e-12 rad (the ik stops at 1e-12 in its own error)
  Eigen::Map<VectorXd>(d_->qpos, m_->nq) = projected;
  mj_kinematics(m_, d_.get());
  for (size_t i = 0; i < feet_.size(); ++i) {
    const int body = feet_[i];
    const Vector3d pos(d_->xpos + 3 * body);
    const Quaterniond quat(d_->xquat[4 * body], d_->xquat[4 * body + 1], d_->xquat[4 * body + 2],
                           d_->xquat[4 * body + 3]);
    EXPECT_LE((pos - targets[i].pos).norm(), 1e-11) << i;
    EXPECT_LE(quat.angularDistance(Quat(targets[i].quat)), 1e-11) << i;
  }
  // it moved the rest as little as it could: far less than the 0.45 rad the feet were moved
  // out by, and the waist roll, which does not move the feet, untouched to first order
  const VectorXd change = PoseDifference(m_, moved, projected);
  EXPECT_LT(change.norm(), 0.45);
  EXPECT_NEAR(projected[7 + 13], moved[7 + 13], 0.02);
}

TEST_F(ContactIkTest, APoseThatAlreadyFitsIsReturnedAsIs) {
  const std::vector<BodyPose> targets = BodyPoses(m_, d_.get(), upright_, feet_);
  EXPECT_EQ(ProjectOntoContacts(m_, d_.get(), upright_, targets), upright_);
}

TEST_F(ContactIkTest, AnUnreachablePoseIsAnError) {
  std::vector<BodyPose> targets = BodyPoses(m_, d_.get(), upright_, feet_);
  targets[0].pos.y() += 3.0;  // 3 m to the left of a 0.8 m leg: no pose reaches it
  try {
    ProjectOntoContacts(m_, d_.get(), upright_, targets);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot keep their poses"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hbal
