// the reduced model (eq. 3) under the same lqr and observer as the full robot: the prediction
// the full simulation is compared with (paper IV-C-2, figs. 6-8).
#ifndef HBAL_CONTROL_REDUCED_SIMULATION_H_
#define HBAL_CONTROL_REDUCED_SIMULATION_H_

#include <Eigen/Core>

#include "control/lqr.h"
#include "control/observer.h"

namespace hbal {

class ReducedSimulation {
 public:
  // the state x = (q, q̇) evolves exactly (zero-order hold) over each period dt; the observer
  // sees y = q and u = −K x̂, as on the robot
  ReducedSimulation(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                    const LinearQuadraticRegulatorResult& lqr, double dt, double s1, double s2);

  // x₀ = (Ûᵀ(θ_init ⊖ θ₀), Ûᵀθ̇_init); the observer starts at (q₀, 0) like the robot's
  void Reset(const Eigen::VectorXd& x0);
  // one period; returns the state after it
  const Eigen::VectorXd& Step();
  // the same with a disturbance w acting beside u through B (a push: w = Ûᵀ J_pᵀ F, its
  // generalised force in the reduced coordinates as eq. (28) maps Sᵀδτ); the observer, like the
  // robot's, does not know it
  const Eigen::VectorXd& Step(const Eigen::VectorXd& w);

  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::VectorXd& input() const { return u_; }

 private:
  int k_;
  Eigen::MatrixXd K_;
  Observer observer_;
  Eigen::VectorXd x_, u_;
};

}  // namespace hbal

#endif  // HBAL_CONTROL_REDUCED_SIMULATION_H_
