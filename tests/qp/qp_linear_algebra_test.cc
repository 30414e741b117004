#include "qp/qp_linear_algebra.h"

#include <algorithm>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "qp_test_util.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using internal::RowMatrix;
using testing::RandomMatrix;

// the first rows of P A Q, P and Q as the lu gives them in row_of and column_of
MatrixXd PermutedRows(const MatrixXd& a, int rows, const std::vector<int>& row_of,
                      const std::vector<int>& column_of) {
  MatrixXd permuted(rows, a.cols());
  for (int i = 0; i < rows; ++i) {
    for (int k = 0; k < a.cols(); ++k) permuted(i, k) = a(row_of[i], column_of[k]);
  }
  return permuted;
}

// a 4 x 6 matrix of rank 3, its row 2 a combination of rows 0 and 1: that row is found
// dependent and moved last, and the other rows are P A Q = L U
TEST(QpLinearAlgebraTest, RowPivotingLuFindsTheDependentRow) {
  std::mt19937 rng(3);
  MatrixXd a = RandomMatrix(4, 6, rng);
  a.row(2) = a.row(0) - 2 * a.row(1);
  RowMatrix lu = a;
  std::vector<int> row_of, column_of;
  const int rank = internal::RowPivotingLu(&lu, std::vector<char>(6, 0), &row_of, &column_of);
  EXPECT_EQ(rank, 3);
  EXPECT_EQ(row_of[3], 2);
  std::vector<int> columns = column_of;
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(columns, std::vector<int>({0, 1, 2, 3, 4, 5}));
  const MatrixXd l = lu.topLeftCorner(rank, rank).triangularView<Eigen::UnitLower>();
  const MatrixXd u = lu.topRows(rank).triangularView<Eigen::Upper>();
  const MatrixXd expected = PermutedRows(a, rank, row_of, column_of);
  // gaussian elimination of a 3-row matrix with entries O(1) and pivots the largest of their
  // rows: rounding only, some ulps of the largest entry
  EXPECT_LT((l * u - expected).cwiseAbs().maxCoeff(), 1e-13 * a.cwiseAbs().maxCoeff());
}

// a row that is another but for 1e-9 of it stands (rank 2); but for 1e-14, below the 1e-12 of
// the largest |entry| that counts, it is dependent (rank 1)
TEST(QpLinearAlgebraTest, RowPivotingLuRankThreshold) {
  for (const double gap : {1e-9, 1e-14}) {
    MatrixXd a(2, 3);
    a << 1, 0.5, 0.25, 1, 0.5, 0.25 + gap;
    RowMatrix lu = a;
    std::vector<int> row_of, column_of;
    const int rank = internal::RowPivotingLu(&lu, std::vector<char>(3, 0), &row_of, &column_of);
    EXPECT_EQ(rank, gap > 1e-12 ? 2 : 1) << "gap " << gap;
  }
}

// the pivot of row [1 0.5] is taken from column 1 when column 0 is to be avoided (0.5 is at
// least 0.1 of the largest), but not that of [1 0.05]
TEST(QpLinearAlgebraTest, RowPivotingLuPrefersColumnsNotAvoided) {
  const std::vector<char> avoid = {1, 0};
  for (const double second : {0.5, 0.05}) {
    RowMatrix lu(1, 2);
    lu << 1, second;
    std::vector<int> row_of, column_of;
    ASSERT_EQ(internal::RowPivotingLu(&lu, avoid, &row_of, &column_of), 1);
    EXPECT_EQ(column_of[0], second >= 0.1 ? 1 : 0) << "second entry " << second;
  }
}

// a definite matrix is L Lᵀ; a singular one, or one whose smallest pivot² is below 1e-14 of
// the largest diagonal entry, is refused
TEST(QpLinearAlgebraTest, CholeskyFactorsDefiniteAndRefusesSingular) {
  std::mt19937 rng(5);
  const MatrixXd b = RandomMatrix(6, 6, rng);
  const MatrixXd g = b * b.transpose() + MatrixXd::Identity(6, 6);
  MatrixXd l = g;
  ASSERT_TRUE(internal::Cholesky(&l));
  const MatrixXd lower = l.triangularView<Eigen::Lower>();
  // cholesky of a 6 x 6 matrix of condition ~1e2: rounding only, some ulps of its entries
  EXPECT_LT((lower * lower.transpose() - g).cwiseAbs().maxCoeff(), 1e-13 * g.cwiseAbs().maxCoeff());

  MatrixXd singular(3, 3);
  singular << 1, 1, 0, 1, 1, 0, 0, 0, 1;  // rows 0 and 1 alike: the second pivot is exactly 0
  EXPECT_FALSE(internal::Cholesky(&singular));
  for (const double small : {1e-13, 1e-15}) {
    MatrixXd diagonal = VectorXd::Constant(2, 1).asDiagonal();
    diagonal(1, 1) = small;
    EXPECT_EQ(internal::Cholesky(&diagonal), small >= 1e-14) << "pivot² " << small;
  }
}

// h = BᵀB with B 2 x 5 has rank 2: W has 2 rows and WᵀW = h; an indefinite h is refused
TEST(QpLinearAlgebraTest, SemidefiniteFactorOfRankDeficientMatrix) {
  std::mt19937 rng(11);
  const MatrixXd b = RandomMatrix(2, 5, rng);
  const MatrixXd h = b.transpose() * b;
  VectorXd diagonal;
  RowMatrix w;
  int rank = -1;
  ASSERT_TRUE(internal::SemidefiniteFactor(h, &diagonal, &w, &rank));
  EXPECT_EQ(rank, 2);
  const MatrixXd top = w.topRows(rank);
  // two pivoted cholesky steps on entries O(1): the diagonal left is rounding, ~1e-16 of the
  // largest, far under the 1e-13 stop; WᵀW agrees with h to some ulps of its largest entry
  EXPECT_LT((top.transpose() * top - h).cwiseAbs().maxCoeff(), 1e-13 * h.cwiseAbs().maxCoeff());

  MatrixXd indefinite = MatrixXd::Zero(2, 2);
  indefinite << 1, 0, 0, -1;
  EXPECT_FALSE(internal::SemidefiniteFactor(indefinite, &diagonal, &w, &rank));
  EXPECT_TRUE(internal::SemidefiniteFactor(MatrixXd::Zero(3, 3), &diagonal, &w, &rank));
  EXPECT_EQ(rank, 0);
}

// out += a b over a's nonzeros (a sparse) or as one product (a dense): the same sum
TEST(QpLinearAlgebraTest, AddProductSparseAndDense) {
  std::mt19937 rng(13);
  const RowMatrix b = RandomMatrix(4, 3, rng);
  const RowMatrix start = RandomMatrix(5, 3, rng);
  MatrixXd sparse = MatrixXd::Zero(5, 4);  // 3 nonzeros of 20: the loop over them
  sparse(0, 1) = 2;
  sparse(3, 0) = -1.5;
  sparse(4, 3) = 0.25;
  const MatrixXd dense = RandomMatrix(5, 4, rng);
  for (const MatrixXd& a : {sparse, dense}) {
    RowMatrix out = start;
    internal::AddProduct(a, b, &out);
    const MatrixXd expected = start + a * b;
    // sums of at most 4 products of entries O(1) in another order: rounding only
    EXPECT_LT((MatrixXd(out) - expected).cwiseAbs().maxCoeff(), 1e-14 * (1 + expected.norm()));
  }
}

}  // namespace
}  // namespace hbal
