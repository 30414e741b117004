// the poses a scenario names: a keyframe as it is, a generated pose with the contacts fixed, a
// shifted contact moved, and a pose generated from an earlier controller's.
#include "scenario/poses.h"

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "model/pose/contact_ik.h"
#include "model/pose/pose_ik.h"
#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

class PosesTest : public ::testing::Test {
 protected:
  PosesTest()
      : robot_(Robot::Load(testing::HumanoidPath())),
        m_(robot_.model()),
        data_(robot_.MakeData()),
        feet_(robot_.BodyIds({"left_foot", "right_foot"})) {}
  Vector3d Com(const VectorXd& qpos) {
    mju_copy(data_->qpos, qpos.data(), m_->nq);
    mj_kinematics(m_, data_.get());
    mj_comPos(m_, data_.get());
    return CenterOfMass(data_.get());
  }
  std::vector<BodyPose> Feet(const VectorXd& qpos) {
    return BodyPoses(m_, data_.get(), qpos, feet_);
  }
  static PoseRef Generated(const std::string& from) {
    PoseRef pose;
    pose.generated = true;
    pose.spec.from = from;
    pose.spec.fixed = {"nothing"};  // ResolvePose replaces it with the contacts
    return pose;
  }
  Robot robot_;
  const mjModel* m_;
  MjDataPtr data_;
  std::vector<int> feet_;
  const std::vector<std::string> both_ = {"left_foot", "right_foot"};
};

// the ik meets its targets to 1e-8 (pose_ik.h's tolerance): positions in m, angles in rad
constexpr double kIk = 1e-8;

TEST_F(PosesTest, AKeyframeIsTheKeyframe) {
  PoseRef pose;
  pose.keyframe = "upright";
  EXPECT_EQ(ResolvePose(robot_, pose, both_, {}), robot_.PoseQpos("upright"));
}

TEST_F(PosesTest, AComShiftMovesTheComWithTheContactsFixed) {
  PoseRef pose = Generated("upright");
  pose.spec.com_shift = Vector3d(0, 0.05, 0);
  const VectorXd upright = robot_.PoseQpos("upright");
  const VectorXd qpos = ResolvePose(robot_, pose, both_, {});
  EXPECT_LE((Com(qpos) - Com(upright) - Vector3d(0, 0.05, 0)).norm(), 10 * kIk);
  const std::vector<BodyPose> before = Feet(upright), after = Feet(qpos);
  for (size_t i = 0; i < feet_.size(); ++i) {
    EXPECT_LE((after[i].pos - before[i].pos).norm(), 10 * kIk) << i;
    const Eigen::Quaterniond a(after[i].quat[0], after[i].quat[1], after[i].quat[2],
                               after[i].quat[3]);
    const Eigen::Quaterniond b(before[i].quat[0], before[i].quat[1], before[i].quat[2],
                               before[i].quat[3]);
    EXPECT_LE(a.angularDistance(b), 10 * kIk) << i;
  }
}

TEST_F(PosesTest, AShiftedContactIsPlacedNotFixed) {
  // a step: the right foot 0.1 m forward and 0.03 m up, the left foot fixed
  PoseRef pose = Generated("upright");
  pose.spec.body_shift.push_back({"right_foot", Vector3d(0.1, 0, 0.03)});
  const VectorXd upright = robot_.PoseQpos("upright");
  const VectorXd qpos = ResolvePose(robot_, pose, both_, {});
  const std::vector<BodyPose> before = Feet(upright), after = Feet(qpos);
  EXPECT_LE((after[0].pos - before[0].pos).norm(), 10 * kIk);
  EXPECT_LE((after[1].pos - before[1].pos - Vector3d(0.1, 0, 0.03)).norm(), 10 * kIk);
}

TEST_F(PosesTest, APoseFromAnEarlierControllerStartsFromItsPose) {
  // the earlier controller's pose has the com 4 cm left; 1 cm more from there is 5 cm in all,
  // while from the keyframe it would be 1 cm
  PoseRef first = Generated("upright");
  first.spec.com_shift = Vector3d(0, 0.04, 0);
  const VectorXd earlier = ResolvePose(robot_, first, both_, {});
  PoseRef second = Generated("shift_left");
  second.spec.com_shift = Vector3d(0, 0.01, 0);
  const VectorXd qpos = ResolvePose(robot_, second, both_, {{"other", VectorXd()}, {"shift_left", earlier}});
  const VectorXd upright = robot_.PoseQpos("upright");
  EXPECT_LE((Com(qpos) - Com(upright) - Vector3d(0, 0.05, 0)).norm(), 10 * kIk);
}

}  // namespace
}  // namespace hbal
