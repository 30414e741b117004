// trajectory.csv's layout: the column names and count, and a row's values in their columns, with
// NaN where a quantity does not exist.
#include "scenario/trajectory.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

class TrajectoryTest : public ::testing::Test {
 protected:
  TrajectoryTest()
      : robot_(Robot::Load(testing::HumanoidPath())),
        m_(robot_.model()),
        data_(robot_.MakeData()),
        feet_(robot_.BodyIds({"left_foot", "right_foot"})) {
    const Eigen::VectorXd qpos = robot_.PoseQpos("upright");
    mju_copy(data_->qpos, qpos.data(), m_->nq);
    mj_forward(m_, data_.get());
  }
  Robot robot_;
  const mjModel* m_;
  MjDataPtr data_;
  std::vector<int> feet_;
};

TEST_F(TrajectoryTest, ColumnsAreNamedAndCountedAsTheReadmeSays) {
  const std::vector<std::string> columns = TrajectoryColumns(robot_, 2, feet_);
  // time, controller; 6 reduced groups of k; 12 base/com/capture; 9 per foot; 4 push and
  // status; one theta per hinge (32) and one tau per motor (32)
  EXPECT_EQ(columns.size(), 2u + 6 * 2 + 12 + 9 * 2 + 4 + 32 + 32);
  Trajectory t;
  t.columns = columns;
  EXPECT_EQ(t.Column("time"), 0);
  EXPECT_EQ(t.Column("controller"), 1);
  EXPECT_EQ(t.Column("q1"), 2);
  EXPECT_EQ(t.Column("q2"), 3);
  EXPECT_EQ(t.Column("qred1"), 4);
  EXPECT_EQ(t.Column("ua2"), 13);
  EXPECT_EQ(t.Column("base_x"), 14);
  EXPECT_EQ(t.Column("xi_y"), 25);
  EXPECT_EQ(t.Column("fz_left_foot"), 26);
  EXPECT_EQ(t.Column("qp_copy_right_foot"), 26 + 17);
  EXPECT_EQ(t.Column("qp_status"), 47);
  EXPECT_EQ(t.Column("theta_left_hip_yaw"), 48);
  EXPECT_EQ(t.Column("theta_right_wrist_roll"), 48 + 31);
  EXPECT_EQ(t.Column("tau_left_hip_yaw"), 80);
  EXPECT_EQ(t.Column("tau_right_wrist_roll"), 111);
  EXPECT_EQ(t.Column("q3"), -1);  // k = 2
  EXPECT_EQ(t.Column("nonsense"), -1);
  // no name twice
  for (size_t i = 0; i < columns.size(); ++i) EXPECT_EQ(t.Column(columns[i]), int(i));
  // one foot and k = 5: 9 and 18 columns fewer and more
  EXPECT_EQ(TrajectoryColumns(robot_, 5, {feet_[0]}).size(), columns.size() - 9 + 6 * 3);
}

TEST_F(TrajectoryTest, ARowPutsEachValueInItsColumnAndPadsShorterModelsWithNan) {
  // a k = 1 controller in a run whose largest k is 2, standing on the left foot only
  ControlStep control;
  control.y = Eigen::VectorXd::Constant(1, 0.11);
  control.x_hat = Eigen::Vector2d(0.12, 0.13);
  control.u_star = Eigen::VectorXd::Constant(1, 0.14);
  control.u_applied = Eigen::VectorXd::Constant(1, 0.15);
  control.tau = Eigen::VectorXd::LinSpaced(m_->nu, 1, m_->nu);
  control.status = QpStatus::kSolved;
  control.expected_fz = Eigen::VectorXd::Constant(1, 580.0);
  control.expected_cop = Eigen::MatrixX2d::Constant(1, 2, 0.01);
  FootForces forces{{300.0, 280.0}, {Eigen::Vector2d(0.02, 0.09), Eigen::Vector2d(0.03, -0.09)}};
  const std::vector<int> contacts = {feet_[0]};
  std::vector<double> theta(32, 0.5);
  RowInputs in;
  in.time = 0.25;
  in.controller = 1;
  in.controlled = true;
  in.control = &control;
  in.q_reduced = Eigen::VectorXd::Constant(1, 0.16);
  in.contacts = &contacts;
  in.capture_point = Eigen::Vector2d(0.04, 0.05);
  in.forces = &forces;
  in.push = Eigen::Vector3d(200, 0, 0);
  in.theta = &theta;
  const int root = robot_.BodyId("pelvis");
  Trajectory t;
  t.columns = TrajectoryColumns(robot_, 2, feet_);
  const std::vector<double> row = TrajectoryRow(data_.get(), root, 2, feet_, in);
  ASSERT_EQ(row.size(), t.columns.size());
  auto at = [&](const std::string& name) { return row.at(t.Column(name)); };
  EXPECT_EQ(at("time"), 0.25);
  EXPECT_EQ(at("controller"), 1);
  EXPECT_EQ(at("q1"), 0.11);
  EXPECT_EQ(at("qred1"), 0.16);
  EXPECT_EQ(at("qhat1"), 0.12);
  EXPECT_EQ(at("qdhat1"), 0.13);
  EXPECT_EQ(at("u1"), 0.14);
  EXPECT_EQ(at("ua1"), 0.15);
  // the second mode of every group does not exist for this controller
  for (const char* name : {"q2", "qred2", "qhat2", "qdhat2", "u2", "ua2"}) {
    EXPECT_TRUE(std::isnan(at(name))) << name;
  }
  // mujoco's state: the keyframe's base and quaternion
  EXPECT_EQ(at("base_z"), robot_.PoseQpos("upright")[2]);
  EXPECT_EQ(at("base_qw"), 1.0);
  EXPECT_EQ(at("com_z"), data_->subtree_com[2]);
  EXPECT_EQ(at("xi_x"), 0.04);
  EXPECT_EQ(at("fz_left_foot"), 300.0);
  EXPECT_EQ(at("copy_right_foot"), -0.09);
  EXPECT_EQ(at("y_left_foot"), data_->xpos[3 * feet_[0] + 1]);
  // the qp's expectation for its one contact, NaN for the foot it does not control
  EXPECT_EQ(at("qp_fz_left_foot"), 580.0);
  EXPECT_EQ(at("qp_copx_left_foot"), 0.01);
  EXPECT_TRUE(std::isnan(at("qp_fz_right_foot")));
  EXPECT_TRUE(std::isnan(at("qp_copy_right_foot")));
  EXPECT_EQ(at("push_x"), 200.0);
  EXPECT_EQ(at("qp_status"), static_cast<double>(QpStatus::kSolved));
  EXPECT_EQ(at("theta_neck_pitch"), 0.5);
  EXPECT_EQ(at("tau_left_hip_yaw"), 1.0);
  EXPECT_EQ(at("tau_right_wrist_roll"), 32.0);

  // after a fall: no qp, status −1, and no expectation for any foot
  in.controlled = false;
  const std::vector<double> fallen = TrajectoryRow(data_.get(), root, 2, feet_, in);
  EXPECT_EQ(fallen.at(t.Column("qp_status")), -1.0);
  EXPECT_TRUE(std::isnan(fallen.at(t.Column("qp_fz_left_foot"))));
}

TEST(AppendPaddedTest, PadsToKWithNan) {
  std::vector<double> row = {7};
  AppendPadded(&row, Eigen::Vector2d(1, 2), 4);
  ASSERT_EQ(row.size(), 5u);
  EXPECT_EQ(row[1], 1);
  EXPECT_EQ(row[2], 2);
  EXPECT_TRUE(std::isnan(row[3]) && std::isnan(row[4]));
  AppendPadded(&row, Eigen::VectorXd(), 2);  // an empty q_reduced: all NaN
  EXPECT_EQ(row.size(), 7u);
  EXPECT_TRUE(std::isnan(row[6]));
}

TEST(HingeJointsTest, EveryHingeInModelOrderAndNotTheFreeJoint) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const std::vector<int> hinges = HingeJoints(robot.model());
  ASSERT_EQ(hinges.size(), 32u);
  EXPECT_EQ(hinges.front(), 1);  // joint 0 is the root's free joint
  EXPECT_EQ(hinges.back(), robot.model()->njnt - 1);
}

}  // namespace
}  // namespace hbal
