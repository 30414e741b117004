// the linearised constrained dynamics about (θ₀, 0): Γ and Λ of eq. (10).
#ifndef HBAL_REDUCTION_LINEARIZATION_H_
#define HBAL_REDUCTION_LINEARIZATION_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

struct Linearization {
  Eigen::MatrixXd Gamma;   // Γ = ∂(Φ Sᵀ τ₀ + φ)/∂θ at θ̇ = 0, n x n
  Eigen::MatrixXd Lambda;  // Λ = ∂φ/∂θ̇, n x n
};

// central differences of eq. (7) in the tangent space, step epsilon (rad, m, rad/s, m/s)
Linearization Linearize(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos0,
                        const Eigen::VectorXd& tau0, const std::vector<int>& contact_bodies,
                        double epsilon = 1e-6);

}  // namespace hbal

#endif  // HBAL_REDUCTION_LINEARIZATION_H_
