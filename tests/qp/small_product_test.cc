#include "qp/small_product.h"

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;

// a k-term dot product in any order is within k ε Σ|a_i b_i| of the exact one (and of any
// other order's): each entry is held to twice that, entry by entry
void ExpectProductWithin(const MatrixXd& got, const MatrixXd& expected, const MatrixXd& a_abs_b,
                         int k) {
  ASSERT_EQ(got.rows(), expected.rows());
  ASSERT_EQ(got.cols(), expected.cols());
  const double eps = std::numeric_limits<double>::epsilon();
  for (int j = 0; j < got.cols(); ++j) {
    for (int i = 0; i < got.rows(); ++i) {
      EXPECT_LE(std::abs(got(i, j) - expected(i, j)), 2 * k * eps * a_abs_b(i, j) + 1e-300)
          << "(" << i << ", " << j << ")";
    }
  }
}

// tools/install-deps.sh installs libxsmm-dev on debian amd64: a build there without it lost the
// tick's kernels silently
#if defined(__x86_64__)
TEST(SmallProductTest, LibxsmmIsBuiltInOnAmd64) { EXPECT_TRUE(SmallProduct::Available()); }
#endif

// the tick's shapes: M_a B̃ᵀ (38 x 5 over 32), A Aᵀ (18 x 18 over 38), A[Kᵀ θ̈*], GᵀG
TEST(SmallProductTest, IsEigensProductOnTheTicksShapes) {
  struct Shape {
    int m, n, k;
    bool transposed;
  };
  for (const Shape& s : {Shape{38, 5, 32, false}, Shape{18, 18, 38, true}, Shape{18, 6, 38, false},
                         Shape{25, 25, 11, true}, Shape{5, 24, 32, true}, Shape{3, 2, 1, false}}) {
    const MatrixXd a = MatrixXd::Random(s.m, s.k);
    const MatrixXd b = s.transposed ? MatrixXd::Random(s.n, s.k) : MatrixXd::Random(s.k, s.n);
    const MatrixXd b_as_is = s.transposed ? MatrixXd(b.transpose()) : b;
    SmallProduct product(s.transposed ? SmallProduct::Right::kTransposed
                                      : SmallProduct::Right::kAsIs);
    MatrixXd c(s.m, s.n);
    product.Run(a, b, c);
    SCOPED_TRACE(testing::Message() << s.m << " x " << s.n << " over " << s.k);
    // libxsmm makes a kernel for each of these wherever it is built in (debian amd64)
    EXPECT_EQ(product.generated(), SmallProduct::Available());
    ExpectProductWithin(c, a * b_as_is, a.cwiseAbs() * b_as_is.cwiseAbs(), s.k);
  }
}

// blocks of bigger matrices keep their strides; accumulate adds; a new shape is a new kernel
TEST(SmallProductTest, BlocksAccumulationAndAShapeThatChanges) {
  const MatrixXd big_a = MatrixXd::Random(40, 40), big_b = MatrixXd::Random(40, 40);
  MatrixXd big_c = MatrixXd::Random(40, 40);
  const MatrixXd c0 = big_c;
  SmallProduct product(SmallProduct::Right::kTransposed, /*accumulate=*/true);
  product.Run(big_a.block(1, 2, 7, 9), big_b.block(3, 4, 6, 9), big_c.block(5, 6, 7, 6));
  const MatrixXd expected =
      c0.block(5, 6, 7, 6) + big_a.block(1, 2, 7, 9) * big_b.block(3, 4, 6, 9).transpose();
  MatrixXd bound = c0.block(5, 6, 7, 6).cwiseAbs() +
                   big_a.block(1, 2, 7, 9).cwiseAbs() * big_b.block(3, 4, 6, 9).cwiseAbs().transpose();
  ExpectProductWithin(big_c.block(5, 6, 7, 6), expected, bound, 10);
  // nothing outside the block written
  MatrixXd outside = big_c - c0;
  outside.block(5, 6, 7, 6).setZero();
  EXPECT_EQ(outside.cwiseAbs().maxCoeff(), 0);

  // the same object on another shape: that shape's product, not the first one's
  const MatrixXd a = MatrixXd::Random(12, 4), b = MatrixXd::Random(9, 4);
  MatrixXd c = MatrixXd::Zero(12, 9);
  product.Run(a, b, c);
  ExpectProductWithin(c, a * b.transpose(), a.cwiseAbs() * b.cwiseAbs().transpose(), 4);
}

// an empty inner dimension is a zero product (Eigen's, no kernel); sizes that disagree throw
TEST(SmallProductTest, EmptyAndMismatchedShapes) {
  SmallProduct product;
  MatrixXd c = MatrixXd::Constant(3, 2, 7.0);
  product.Run(MatrixXd(3, 0), MatrixXd(0, 2), c);
  EXPECT_FALSE(product.generated());
  EXPECT_EQ(c.cwiseAbs().maxCoeff(), 0);
  EXPECT_THROW(product.Run(MatrixXd::Zero(3, 4), MatrixXd::Zero(5, 2), c), Error);
  SmallProduct transposed(SmallProduct::Right::kTransposed);
  EXPECT_THROW(transposed.Run(MatrixXd::Zero(3, 4), MatrixXd::Zero(4, 2), c), Error);
}

}  // namespace
}  // namespace hbal
