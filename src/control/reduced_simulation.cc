#include "control/reduced_simulation.h"

namespace hbal {

ReducedSimulation::ReducedSimulation(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                     const LinearQuadraticRegulatorResult& lqr, double dt,
                                     double s1, double s2)
    : k_(static_cast<int>(B.cols())),
      K_(lqr.K),
      observer_(A, B, dt, s1, s2),
      x_(Eigen::VectorXd::Zero(2 * k_)),
      u_(Eigen::VectorXd::Zero(k_)) {}

void ReducedSimulation::Reset(const Eigen::VectorXd& x0) {
  x_ = x0;
  observer_.Reset(x0.head(k_));
}

const Eigen::VectorXd& ReducedSimulation::Step() {
  u_ = -K_ * observer_.Correct(x_.head(k_));
  observer_.Predict(u_);
  const DiscreteModel& model = observer_.model();
  x_ = model.Ad * x_ + model.Bd * u_;
  return x_;
}

const Eigen::VectorXd& ReducedSimulation::Step(const Eigen::VectorXd& w) {
  const Eigen::VectorXd& x = Step();
  // the zero-order hold is linear in the input: w's part added to the same step's
  x_.noalias() += observer_.model().Bd * w;
  return x;
}

}  // namespace hbal
