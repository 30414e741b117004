#include "control/observer.h"

#include <cmath>
#include <string>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

#include "model/util/error.h"

namespace hbal {

DiscreteModel Discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n) throw Error("observer: A and B sizes disagree");
  if (!(dt > 0)) throw Error("observer: the control period must be positive");
  // exp([A B; 0 0] dt) = [Ad Bd; 0 I]
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A * dt;
  augmented.topRightCorner(n, m) = B * dt;
  Eigen::MatrixXd exponential = augmented.exp();
  return {exponential.topLeftCorner(n, n), exponential.topRightCorner(n, m)};
}

Eigen::MatrixXd ObserverGain(const DiscreteModel& model, double z1, double z2) {
  const Eigen::Index k = model.Ad.rows() / 2;
  const Eigen::MatrixXd A11 = model.Ad.topLeftCorner(k, k);
  const Eigen::MatrixXd A12 = model.Ad.topRightCorner(k, k);
  const Eigen::MatrixXd A21 = model.Ad.bottomLeftCorner(k, k);
  const Eigen::MatrixXd A22 = model.Ad.bottomRightCorner(k, k);
  Eigen::FullPivLU<Eigen::MatrixXd> a12(A12);
  if (!a12.isInvertible()) throw Error("observer: A12 of the discrete model is singular");
  const Eigen::MatrixXd A12_inverse = a12.inverse();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(k, k);
  const Eigen::MatrixXd D = A12 * A22 * A12_inverse;
  const Eigen::MatrixXd F = (z1 + z2) * I - D;
  const Eigen::MatrixXd H = A22 * A12_inverse * F - z1 * z2 * A12_inverse;
  Eigen::MatrixXd gain(2 * k, k);
  gain << A11 - F, A21 - H;
  return gain;
}

Observer::Observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, double s1,
                   double s2)
    : k_(static_cast<int>(B.cols())), model_(Discretize(A, B, dt)) {
  if (A.rows() != 2 * k_) throw Error("observer: A must be 2k x 2k for a k-input model");
  if (!(s1 < 0 && s2 < 0)) {
    throw Error("observer: poles must be negative, not " + std::to_string(s1) + " and " +
                std::to_string(s2));
  }
  predictor_gain_ = ObserverGain(model_, std::exp(s1 * dt), std::exp(s2 * dt));
  gain_ = model_.Ad.partialPivLu().solve(predictor_gain_);
  x_bar_ = Eigen::VectorXd::Zero(2 * k_);
  x_hat_ = x_bar_;
}

void Observer::Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  x_bar_.setZero();
  x_bar_.head(k_) = q;
  if (qdot.size()) x_bar_.tail(k_) = qdot;
  x_hat_ = x_bar_;
}

// x̂ = x̄ + L (y − C x̄) and x̄⁺ = Ad x̂ + Bd u in the operations eigen does for them as written
// (the first term assigned, the product added), without its temporaries' allocations
const Eigen::VectorXd& Observer::Correct(const Eigen::VectorXd& y) {
  innovation_ = y - x_bar_.head(k_);
  x_hat_ = x_bar_;
  x_hat_.noalias() += gain_ * innovation_;
  return x_hat_;
}

void Observer::Predict(const Eigen::VectorXd& u) {
  x_bar_.noalias() = model_.Ad * x_hat_;
  x_bar_.noalias() += model_.Bd * u;
}

}  // namespace hbal
