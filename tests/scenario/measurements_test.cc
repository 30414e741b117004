// what the run loop measures and applies: FallReason on hand-placed poses, ApplyPushes' wrench
// against numbers worked out from the mjcf, and its active interval.
#include "scenario/measurements.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector3d;

class MeasurementsTest : public ::testing::Test {
 protected:
  MeasurementsTest()
      : robot_(Robot::Load(testing::HumanoidPath())),
        m_(robot_.model()),
        data_(robot_.MakeData()),
        d_(data_.get()),
        pelvis_(robot_.BodyId("pelvis")),
        chest_(robot_.BodyId("chest")),
        feet_{robot_.BodyId("left_foot"), robot_.BodyId("right_foot")} {}
  // the upright keyframe with the base at height z and tipped by `pitch` about y, kinematics and
  // contacts found (mj_forward)
  void Place(double z, double pitch = 0) {
    Eigen::VectorXd qpos = robot_.PoseQpos("upright");
    qpos[2] = z;
    qpos.segment<4>(3) << std::cos(pitch / 2), 0, std::sin(pitch / 2), 0;
    mju_copy(d_->qpos, qpos.data(), m_->nq);
    mju_zero(d_->qvel, m_->nv);
    mj_forward(m_, d_);
  }
  Robot robot_;
  const mjModel* m_;
  MjDataPtr data_;
  mjData* d_;
  int pelvis_, chest_;
  std::set<int> feet_;
};

TEST_F(MeasurementsTest, StandingOnTheFeetIsNoFall) {
  Place(robot_.PoseQpos("upright")[2]);
  ASSERT_GT(d_->ncon, 0);  // the soles touch the floor: the case is not vacuous
  EXPECT_EQ(FallReason(m_, d_, feet_, pelvis_, 0.7 * 0.841), "");
}

TEST_F(MeasurementsTest, ABodyOtherThanTheFeetOnTheFloorIsAFall) {
  // standing on both feet while only the left counts as a foot: the right one is the culprit
  Place(robot_.PoseQpos("upright")[2]);
  EXPECT_EQ(FallReason(m_, d_, {robot_.BodyId("left_foot")}, pelvis_, 0.1),
            "body 'right_foot' touched the floor");
  // lying face down with the pelvis origin 0.07 m up: the pelvis box (0.08 m to its front)
  // and the chest box (0.095 m) reach into the floor
  Place(0.07, M_PI / 2);
  const std::string reason = FallReason(m_, d_, feet_, pelvis_, 0.0);
  EXPECT_EQ(reason.rfind("body '", 0), 0u) << reason;
  EXPECT_NE(reason.find("' touched the floor"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("foot"), std::string::npos) << reason;
}

TEST_F(MeasurementsTest, ThePelvisBelowTheHeightFractionIsAFall) {
  // the pelvis origin at 0.841 m, the threshold 0.7 of it (the scenarios' default): 0.5887 m
  const double minimum = 0.7 * 0.841068;
  Place(0.841068);
  EXPECT_EQ(FallReason(m_, d_, feet_, pelvis_, minimum), "");
  // lifted into the air the height rule alone decides: just above, then just below
  Place(minimum + 1e-6);
  d_->ncon = 0;  // no contacts: the height rule alone
  EXPECT_EQ(FallReason(m_, d_, feet_, pelvis_, minimum), "");
  Place(minimum - 1e-6);
  d_->ncon = 0;
  EXPECT_EQ(FallReason(m_, d_, feet_, pelvis_, minimum),
            "body 'pelvis' dropped below " + std::to_string(minimum) + " m");
}

TEST_F(MeasurementsTest, APushAtTheComIsAForceAlone) {
  Place(0.841068);
  const std::vector<PushSpec> pushes = {{"chest", Vector3d(200, -50, 10), 0.1, 0.2}};
  const std::vector<PushArrow> arrows = ApplyPushes(m_, d_, pushes, {chest_}, 0.15);
  ASSERT_EQ(arrows.size(), 1u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d_->xfrc_applied[6 * chest_ + i], pushes[0].force[i]);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(d_->xfrc_applied[6 * chest_ + i], 0.0);
  // drawn at the chest's com: the keyframe leaves the chest unrotated, so its com is the body
  // origin plus the mjcf's inertial pos (0, 0, 0.20724)
  const Vector3d com = Vector3d(d_->xpos + 3 * chest_) + Vector3d(0, 0, 0.20724);
  EXPECT_LE((arrows[0].point - com).norm(), 1e-12);
  EXPECT_EQ(arrows[0].force, pushes[0].force);
}

TEST_F(MeasurementsTest, APushAtAPointAddsItsMomentAboutTheCom) {
  // the paper's shoulder push: 200 N forward at (0, −0.17, 0.325) in the chest frame, the right
  // shoulder. the lever from the com, unrotated: (0, −0.17, 0.325 − 0.20724), so by hand
  // r × F = (0, 200·0.11776, 200·0.17) = (0, 23.552, 34) N·m
  Place(0.841068);
  PushSpec push{"chest", Vector3d(200, 0, 0), 0.1, 0.2};
  push.at_point = true;
  push.point = Vector3d(0, -0.17, 0.325);
  const std::vector<PushArrow> arrows = ApplyPushes(m_, d_, {push}, {chest_}, 0.1);
  ASSERT_EQ(arrows.size(), 1u);
  const Vector3d force(d_->xfrc_applied + 6 * chest_), torque(d_->xfrc_applied + 6 * chest_ + 3);
  EXPECT_EQ(force, push.force);
  // the keyframe's chest is unrotated to rounding of the kinematics: 1e-12
  EXPECT_LE((torque - Vector3d(0, 23.552, 34)).norm(), 1e-12) << torque.transpose();
  EXPECT_LE((arrows[0].point - (Vector3d(d_->xpos + 3 * chest_) + push.point)).norm(), 1e-12);
  // no other body is pushed
  for (int b = 0; b < m_->nbody; ++b) {
    if (b == chest_) continue;
    for (int i = 0; i < 6; ++i) ASSERT_EQ(d_->xfrc_applied[6 * b + i], 0.0) << "body " << b;
  }
}

TEST_F(MeasurementsTest, APushActsFromItsStartUntilBeforeItsEnd) {
  Place(0.841068);
  const std::vector<PushSpec> pushes = {{"chest", Vector3d(100, 0, 0), 0.1, 0.2}};
  // start ≤ t < end, on the 1 ms grid: 0.099 and 0.2 are outside, 0.1 and 0.199 inside
  for (double t : {0.0, 0.099, 0.2, 0.25}) {
    EXPECT_TRUE(ApplyPushes(m_, d_, pushes, {chest_}, t).empty()) << t;
    EXPECT_EQ(d_->xfrc_applied[6 * chest_], 0.0) << t;
  }
  for (double t : {0.1, 0.15, 0.199}) {
    EXPECT_EQ(ApplyPushes(m_, d_, pushes, {chest_}, t).size(), 1u) << t;
    EXPECT_EQ(d_->xfrc_applied[6 * chest_], 100.0) << t;
  }
  // times that are the grid's sums carry rounding (0.1 + 0.1 = 0.2000000000000000111): a
  // step of 1e-12 either side of the ends is still decided by the grid, not by the rounding
  EXPECT_EQ(ApplyPushes(m_, d_, pushes, {chest_}, 0.1 - 1e-13).size(), 1u);
  EXPECT_TRUE(ApplyPushes(m_, d_, pushes, {chest_}, 0.2 - 1e-13).empty());
  // an ended push is cleared: the next call leaves nothing behind
  ApplyPushes(m_, d_, pushes, {chest_}, 0.15);
  ApplyPushes(m_, d_, pushes, {chest_}, 0.3);
  for (int i = 0; i < 6 * m_->nbody; ++i) ASSERT_EQ(d_->xfrc_applied[i], 0.0);
}

TEST_F(MeasurementsTest, OverlappingPushesOnOneBodyAddUp) {
  Place(0.841068);
  const std::vector<PushSpec> pushes = {{"chest", Vector3d(100, 0, 0), 0.0, 0.2},
                                        {"chest", Vector3d(0, 30, 0), 0.1, 0.3}};
  const std::vector<PushArrow> arrows = ApplyPushes(m_, d_, pushes, {chest_, chest_}, 0.15);
  EXPECT_EQ(arrows.size(), 2u);
  EXPECT_EQ(Vector3d(d_->xfrc_applied + 6 * chest_), Vector3d(100, 30, 0));
}

}  // namespace
}  // namespace hbal
