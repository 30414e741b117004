// the full-state observer of the reduced model (paper IV-B): it estimates x = (q, q̇) from the
// measured q alone (C = [1 0]), discretised with the control period.
#ifndef HBAL_CONTROL_OBSERVER_H_
#define HBAL_CONTROL_OBSERVER_H_

#include <Eigen/Core>

namespace hbal {

// x⁺ = Ad x + Bd u, the zero-order-hold discretisation of ẋ = Ax + Bu over dt
struct DiscreteModel {
  Eigen::MatrixXd Ad, Bd;
};
DiscreteModel Discretize(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// the predictor gain L_p that gives Ad − L_p C (C = [I 0], k outputs of 2k states) the
// characteristic matrix polynomial (z − z1)(z − z2) I: every mode's error has the poles z1, z2.
// with e1 the q error and w = A12 e2: e1⁺⁺ − (F + D) e1⁺ + (DF − A12 H) e1 = 0, D = A12A22A12⁻¹,
// F = A11 − L1, H = A21 − L2; F + D = (z1 + z2) I and DF − A12 H = z1 z2 I give L1 and L2.
// throws Error if A12 is singular (dt = 0).
Eigen::MatrixXd ObserverGain(const DiscreteModel& model, double z1, double z2);

// current-estimator form: Correct(y) uses the latest measurement, Predict(u) advances one period.
// x̂ = x̄ + L (y − C x̄), x̄⁺ = Ad x̂ + Bd u, L = Ad⁻¹ L_p: the error x̄ − x has the poles z1, z2.
class Observer {
 public:
  // A, B: the reduced model (eq. 3); s1, s2: continuous-time poles (1/s), z = exp(s dt)
  Observer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, double s1, double s2);

  // x̄ = (q, q̇), q̇ = 0 when not given
  void Reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot = Eigen::VectorXd());
  // x̂ from the prediction and the measured q, returned
  const Eigen::VectorXd& Correct(const Eigen::VectorXd& y);
  // x̄ for the next period from x̂ and the input applied during this one
  void Predict(const Eigen::VectorXd& u);

  const Eigen::VectorXd& estimate() const { return x_hat_; }
  const Eigen::VectorXd& prediction() const { return x_bar_; }
  const Eigen::MatrixXd& predictor_gain() const { return predictor_gain_; }
  const Eigen::MatrixXd& gain() const { return gain_; }
  const DiscreteModel& model() const { return model_; }
  int order() const { return k_; }

 private:
  int k_;
  DiscreteModel model_;
  Eigen::MatrixXd predictor_gain_, gain_;
  Eigen::VectorXd x_bar_, x_hat_;
  Eigen::VectorXd innovation_;  // y − C x̄
};

}  // namespace hbal

#endif  // HBAL_CONTROL_OBSERVER_H_
