#include "model/nnls.h"

#include <random>

#include <gtest/gtest.h>

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd Random(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  MatrixXd x(rows, cols);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  return x;
}

TEST(NnlsTest, InteriorSolutionIsTheLeastSquaresOne) {
  // d = C x* with x* > 0: the constraint is inactive and x = x* to round-off
  std::mt19937 rng(3);
  MatrixXd C = Random(12, 5, rng);
  VectorXd x_star = VectorXd::LinSpaced(5, 0.5, 2.5);
  NnlsResult r = SolveNnls(C, C * x_star);
  ASSERT_TRUE(r.converged);
  EXPECT_LT((r.x - x_star).norm(), 1e-10);
  EXPECT_LT(r.residual, 1e-10);
}

// the kkt conditions of nnls: x ≥ 0, w = Cᵀ(d − Cx) ≤ 0, and w_j = 0 where x_j > 0
TEST(NnlsTest, RandomProblemsMeetTheKktConditions) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 4 + trial % 20, cols = 2 + trial % 15;
    MatrixXd C = Random(rows, cols, rng);
    VectorXd d = Random(rows, 1, rng);
    NnlsResult r = SolveNnls(C, d);
    ASSERT_TRUE(r.converged) << trial;
    const VectorXd w = C.transpose() * (d - C * r.x);
    // 1e-9: round-off of O(1) data through a qr of at most 23 x 16
    EXPECT_GE(r.x.minCoeff(), 0.0) << trial;
    EXPECT_LE(w.maxCoeff(), 1e-9) << trial;
    for (int j = 0; j < cols; ++j) {
      if (r.x[j] > 0) {
        EXPECT_NEAR(w[j], 0.0, 1e-9) << trial << " " << j;
      }
    }
  }
}

TEST(NnlsTest, NegativeTargetGivesZero) {
  MatrixXd C = MatrixXd::Identity(3, 3);
  NnlsResult r = SolveNnls(C, -VectorXd::Ones(3));
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.x, VectorXd::Zero(3));
}

}  // namespace
}  // namespace hbal
