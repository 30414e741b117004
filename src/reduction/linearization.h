// the linearised constrained dynamics about (θ₀, 0): Γ and Λ of eq. (10), whole or along the
// modes.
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

// central differences of eq. (7) in the tangent space, step epsilon (rad, m, rad/s, m/s):
// 4n evaluations of eq. (7)
Linearization Linearize(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos0,
                        const Eigen::VectorXd& tau0, const std::vector<int>& contact_bodies,
                        double epsilon = 1e-6);

// Γ Û and Λ Û, what eqs. (21)-(22) take of Γ and Λ
struct ModeLinearization {
  Eigen::MatrixXd GammaU;   // n x k
  Eigen::MatrixXd LambdaU;  // n x k
};

// the same central differences along each column of u (the modes): 4k evaluations of eq. (7)
// instead of 4n, shared among the threads of data (derive_workspace.h; the result does not depend
// on their number). Γ Û agrees with Linearize's Γ times Û to the differences' round-off (about
// 1e-8 relative for robot A: eq. 7 at θ₀ is a sum that nearly cancels)
ModeLinearization LinearizeAlongModes(const mjModel* m, const std::vector<mjData*>& data,
                                      const Eigen::VectorXd& qpos0, const Eigen::VectorXd& tau0,
                                      const std::vector<int>& contact_bodies,
                                      const Eigen::MatrixXd& u, double epsilon = 1e-6);

}  // namespace hbal

#endif  // HBAL_REDUCTION_LINEARIZATION_H_
