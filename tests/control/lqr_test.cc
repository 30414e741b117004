#include "control/lqr.h"

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd RandomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXd x(rows, cols);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  return x;
}

double MaxRealEigenvalue(const MatrixXd& x) {
  return Eigen::EigenSolver<MatrixXd>(x, false).eigenvalues().real().maxCoeff();
}

double MinSymmetricEigenvalue(const MatrixXd& x) {
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(x, Eigen::EigenvaluesOnly).eigenvalues()[0];
}

// the paper-like reduced model, k = 5: A = [0 I; −ΣG 0], B = [0; Σ]
void PaperLikeModel(MatrixXd* A, MatrixXd* B) {
  const int k = 5;
  VectorXd sigma(k), g(k);
  sigma << 0.0596, 0.107, 0.599, 0.661, 1.27;
  g << -164, -100, -64, -66, 1.8;
  *A = MatrixXd::Zero(2 * k, 2 * k);
  A->topRightCorner(k, k).setIdentity();
  A->bottomLeftCorner(k, k) = (-sigma.cwiseProduct(g)).asDiagonal();
  *B = MatrixXd::Zero(2 * k, k);
  B->bottomRows(k) = sigma.asDiagonal();
}

struct RandomSystem {
  MatrixXd A, B, Q, R;
};

// A with unstable eigenvalues, B random (generically controllable), Q = CᵀC + 1e-3 I
RandomSystem MakeRandomSystem(int n, int m, double r, unsigned seed) {
  std::mt19937 rng(seed);
  RandomSystem system;
  system.A = RandomMatrix(n, n, rng);
  // shift so that the largest real part of an eigenvalue is 0.5: open-loop unstable
  system.A.diagonal().array() += 0.5 - MaxRealEigenvalue(system.A);
  system.B = RandomMatrix(n, m, rng);
  const MatrixXd C = RandomMatrix(n / 2, n, rng);
  system.Q = C.transpose() * C + 1e-3 * MatrixXd::Identity(n, n);
  system.R = r * MatrixXd::Identity(m, m);
  return system;
}

// the solution by the eigenvector method: the stable eigenvectors [X₁; X₂] of H, S = X₂X₁⁻¹
MatrixXd EigenvectorCareSolution(const RandomSystem& s) {
  const int n = static_cast<int>(s.A.rows());
  MatrixXd H(2 * n, 2 * n);
  H << s.A, -s.B * s.R.inverse() * s.B.transpose(), -s.Q, -s.A.transpose();
  Eigen::EigenSolver<MatrixXd> eigen(H);
  Eigen::MatrixXcd stable(2 * n, n);
  int count = 0;
  for (int i = 0; i < 2 * n; ++i) {
    if (eigen.eigenvalues()[i].real() < 0 && count < n) {
      stable.col(count++) = eigen.eigenvectors().col(i);
    }
  }
  EXPECT_EQ(count, n);
  return (stable.bottomRows(n) * stable.topRows(n).inverse()).real();
}

// closed forms are exact, so 1e-10 leaves only rounding of O(1) numbers
TEST(LqrTest, DoubleIntegratorMatchesClosedForm) {
  MatrixXd A(2, 2), B(2, 1), S(2, 2), K(1, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  S << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
  K << 1, std::sqrt(3.0);
  const LinearQuadraticRegulatorResult lqr =
      LinearQuadraticRegulator(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_LT((lqr.S - S).norm(), 1e-10);
  EXPECT_LT((lqr.K - K).norm(), 1e-10);
}

// s = (a r + r √(a² + b² q / r)) / b², relative to 1e-10
TEST(LqrTest, ScalarSystemMatchesClosedForm) {
  const std::vector<std::vector<double>> cases = {
      {1, 1, 1, 1}, {-2, 0.5, 3, 0.1}, {5, -2, 0.01, 4}, {0, 1, 100, 0.01}, {30, 0.1, 1, 1}};
  for (const std::vector<double>& c : cases) {
    const double a = c[0], b = c[1], q = c[2], r = c[3];
    const double s = (a * r + r * std::sqrt(a * a + b * b * q / r)) / (b * b);
    const LinearQuadraticRegulatorResult lqr = LinearQuadraticRegulator(
        MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b), MatrixXd::Constant(1, 1, q),
        MatrixXd::Constant(1, 1, r));
    EXPECT_NEAR(lqr.S(0, 0), s, 1e-10 * s) << "a " << a << " b " << b;
    EXPECT_NEAR(lqr.K(0, 0), b * s / r, 1e-10 * std::abs(b * s / r)) << "a " << a << " b " << b;
  }
}

// the solver's own bound 1e-9 on the residual; stability and definiteness are exact properties
TEST(LqrTest, RandomStabilisableSystems) {
  const int sizes[][2] = {{4, 2}, {6, 2}, {6, 3}, {10, 2}, {10, 3}};
  const double weights[] = {0.01, 0.1, 1};
  unsigned seed = 1;
  for (const auto& size : sizes) {
    for (double r : weights) {
      const RandomSystem s = MakeRandomSystem(size[0], size[1], r, seed++);
      ASSERT_GT(MaxRealEigenvalue(s.A), 0) << "seed " << seed - 1;
      const LinearQuadraticRegulatorResult lqr = LinearQuadraticRegulator(s.A, s.B, s.Q, s.R);
      EXPECT_LE(CareResidual(s.A, s.B, s.Q, s.R, lqr.S), 1e-9) << "seed " << seed - 1;
      EXPECT_LT(MaxRealEigenvalue(s.A - s.B * lqr.K), 0) << "seed " << seed - 1;
      EXPECT_EQ((lqr.S - lqr.S.transpose()).norm(), 0);
      EXPECT_GT(MinSymmetricEigenvalue(lqr.S), 0) << "seed " << seed - 1;
    }
  }
}

// two methods with different rounding; both are backward stable here, so 1e-8 relative
TEST(LqrTest, AgreesWithEigenvectorMethod) {
  unsigned seed = 100;
  for (int n : {4, 6, 10}) {
    for (int m : {2, 3}) {
      const RandomSystem s = MakeRandomSystem(n, m, 0.1, seed++);
      const MatrixXd S = LinearQuadraticRegulator(s.A, s.B, s.Q, s.R).S;
      const MatrixXd reference = EigenvectorCareSolution(s);
      EXPECT_LT((S - reference).norm(), 1e-8 * reference.norm()) << "n " << n << " m " << m;
    }
  }
}

TEST(LqrTest, UnstabilisableSystemThrows) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  EXPECT_THROW(LinearQuadraticRegulator(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)),
               Error);
}

// the weights of IV-C on a k = 5 model: Q spans five decades, R is small
TEST(LqrTest, PaperLikeReducedModel) {
  MatrixXd A, B;
  PaperLikeModel(&A, &B);
  VectorXd q(10);
  q << VectorXd::Constant(5, 100), VectorXd::Constant(5, 1e-3);
  const MatrixXd Q = q.asDiagonal();
  const MatrixXd R = 1e-2 * MatrixXd::Identity(5, 5);
  const LinearQuadraticRegulatorResult lqr = LinearQuadraticRegulator(A, B, Q, R);
  EXPECT_LE(CareResidual(A, B, Q, R, lqr.S), 1e-9);
  EXPECT_LT(MaxRealEigenvalue(A - B * lqr.K), 0);
  EXPECT_EQ(lqr.K.rows(), 5);
  EXPECT_EQ(lqr.K.cols(), 10);
}

TEST(LqrTest, BadInputsThrow) {
  const MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1);
  const MatrixXd Q = MatrixXd::Identity(2, 2), R = MatrixXd::Identity(1, 1);
  EXPECT_THROW(LinearQuadraticRegulator(MatrixXd::Ones(2, 3), B, Q, R), Error);
  EXPECT_THROW(LinearQuadraticRegulator(A, MatrixXd::Ones(3, 1), Q, R), Error);
  EXPECT_THROW(LinearQuadraticRegulator(A, B, MatrixXd::Identity(3, 3), R), Error);
  EXPECT_THROW(LinearQuadraticRegulator(A, B, Q, MatrixXd::Identity(2, 2)), Error);
  EXPECT_THROW(LinearQuadraticRegulator(A, B, Q, -R), Error);
  EXPECT_THROW(LinearQuadraticRegulator(A, B, -Q, R), Error);
  MatrixXd asymmetric = Q;
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(LinearQuadraticRegulator(A, B, asymmetric, R), Error);
  MatrixXd nan = A;
  nan(0, 0) = std::nan("");
  EXPECT_THROW(LinearQuadraticRegulator(nan, B, Q, R), Error);
}

}  // namespace
}  // namespace hbal
