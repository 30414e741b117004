#include "control/observer.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "model/util/error.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kDt = 1e-3;  // the control period

// the paper-like reduced model, k = 5: A = [0 I; −ΣG 0], B = [0; Σ], with one coupling term
void PaperLikeModel(MatrixXd* A, MatrixXd* B) {
  const int k = 5;
  VectorXd sigma(k);
  sigma << 0.0596, 0.107, 0.599, 0.661, 1.27;
  MatrixXd G = MatrixXd::Zero(k, k);
  G.diagonal() << -164, -100, -64, -66, 1.8;
  G(0, 3) = G(3, 0) = 12;
  A->setZero(2 * k, 2 * k);
  A->topRightCorner(k, k).setIdentity();
  A->bottomLeftCorner(k, k) = -(sigma.asDiagonal() * G);
  B->setZero(2 * k, k);
  B->bottomRows(k) = sigma.asDiagonal();
}

TEST(ObserverTest, DiscretizationIsTheExactZeroOrderHold) {
  MatrixXd A, B;
  PaperLikeModel(&A, &B);
  DiscreteModel model = Discretize(A, B, kDt);
  // Ad = exp(A dt); Bd = ∫ exp(A s) ds B by the trapezoid rule on 1000 panels (error ~ dt³/n²)
  EXPECT_LT((model.Ad - (A * kDt).exp()).norm(), 1e-12);
  MatrixXd integral = MatrixXd::Zero(A.rows(), A.cols());
  const int panels = 1000;
  for (int i = 0; i <= panels; ++i) {
    double weight = (i == 0 || i == panels) ? 0.5 : 1.0;
    integral += weight * (A * (kDt * i / panels)).exp() * (kDt / panels);
  }
  EXPECT_LT((model.Bd - integral * B).norm(), 1e-12 * B.norm());
}

TEST(ObserverTest, PlacedPolesWithinOneMicro) {
  MatrixXd A, B;
  PaperLikeModel(&A, &B);
  const int k = 5;
  const double z1 = std::exp(-40 * kDt), z2 = std::exp(-60 * kDt);
  Observer observer(A, B, kDt, -40, -60);
  MatrixXd C = MatrixXd::Zero(k, 2 * k);
  C.leftCols(k).setIdentity();
  const MatrixXd error_dynamics = observer.model().Ad - observer.predictor_gain() * C;
  Eigen::EigenSolver<MatrixXd> eigen(error_dynamics, false);
  std::vector<double> poles;
  for (const std::complex<double>& z : eigen.eigenvalues()) {
    EXPECT_LT(std::abs(z.imag()), 1e-6);
    poles.push_back(z.real());
  }
  std::sort(poles.begin(), poles.end());
  // the tolerance: the poles are where they were placed to 1e-6
  for (int i = 0; i < k; ++i) EXPECT_NEAR(poles[i], z2, 1e-6) << i;
  for (int i = k; i < 2 * k; ++i) EXPECT_NEAR(poles[i], z1, 1e-6) << i;
  // the current estimator's error (I − LC) Ad has the same poles: its spectral radius is z1
  const MatrixXd current = (MatrixXd::Identity(2 * k, 2 * k) - observer.gain() * C) *
                           observer.model().Ad;
  Eigen::EigenSolver<MatrixXd> current_eigen(current, false);
  EXPECT_NEAR(current_eigen.eigenvalues().cwiseAbs().maxCoeff(), z1, 1e-6);
}

TEST(ObserverTest, EstimateConvergesOnTheLinearModel) {
  MatrixXd A, B;
  PaperLikeModel(&A, &B);
  const int k = 5;
  Observer observer(A, B, kDt, -40, -60);
  // the true system starts moving; the observer starts at the right q with zero velocity
  VectorXd x(2 * k);
  x << 0.01, -0.02, 0.005, 0.0, 0.003, 0.1, 0.05, -0.2, 0.0, 0.1;
  observer.Reset(x.head(k));
  const DiscreteModel& model = observer.model();
  double first_error = 0;
  for (int step = 0; step < 300; ++step) {
    VectorXd u = VectorXd::Constant(k, 0.5 * std::sin(0.01 * step));
    const VectorXd& estimate = observer.Correct(x.head(k));
    if (step == 0) first_error = (estimate - x).norm();
    observer.Predict(u);
    x = model.Ad * x + model.Bd * u;
  }
  const VectorXd& estimate = observer.Correct(x.head(k));
  // after 0.3 s the slowest error mode has decayed by exp(−40 · 0.3) ≈ 6e-6; allow 1e-4 of it
  EXPECT_GT(first_error, 0.1);
  EXPECT_LT((estimate - x).norm(), 1e-4 * first_error);
}

TEST(ObserverTest, BadPolesAndPeriodThrow) {
  MatrixXd A, B;
  PaperLikeModel(&A, &B);
  EXPECT_THROW(Observer(A, B, kDt, 40, -60), Error);
  EXPECT_THROW(Observer(A, B, 0.0, -40, -60), Error);
  EXPECT_THROW(Observer(A, B.topRows(4), kDt, -40, -60), Error);
}

}  // namespace
}  // namespace hbal
