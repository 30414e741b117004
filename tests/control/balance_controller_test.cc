#include "control/balance_controller.h"

#include <gtest/gtest.h>

#include "model/error.h"

namespace hbal {
namespace {

TEST(LqrWeightsTest, ScalarsFillEveryModeAndListsGiveOneEach) {
  ControlParameters p;  // the paper's: Q = diag(100, 1e-3), R = 1e-2
  Eigen::MatrixXd q = LqrStateWeight(p, 3);
  Eigen::VectorXd expected(6);
  expected << 100, 100, 100, 1e-3, 1e-3, 1e-3;
  EXPECT_EQ(q, Eigen::MatrixXd(expected.asDiagonal()));
  EXPECT_EQ(LqrInputWeight(p, 3), Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 3) * 1e-2));

  p.q_weights = {1, 2, 3};
  p.r_weights = {4, 5, 6};
  expected << 1, 2, 3, 1e-3, 1e-3, 1e-3;
  EXPECT_EQ(LqrStateWeight(p, 3), Eigen::MatrixXd(expected.asDiagonal()));
  EXPECT_EQ(LqrInputWeight(p, 3), Eigen::MatrixXd(Eigen::Vector3d(4, 5, 6).asDiagonal()));
}

TEST(LqrWeightsTest, AListOfTheWrongLengthIsAnError) {
  ControlParameters p;
  p.qdot_weights = {1, 2};
  EXPECT_THROW(LqrStateWeight(p, 3), Error);
  p.qdot_weights.clear();
  p.r_weights = {1, 2, 3, 4};
  EXPECT_THROW(LqrInputWeight(p, 3), Error);
}

}  // namespace
}  // namespace hbal
