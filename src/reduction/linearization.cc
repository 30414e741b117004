#include "reduction/linearization.h"

#include "model/constrained_dynamics.h"
#include "model/tangent.h"

namespace hbal {

Linearization Linearize(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos0,
                        const Eigen::VectorXd& tau0, const std::vector<int>& contact_bodies,
                        double epsilon) {
  const int nv = m->nv;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  Linearization lin;
  lin.Gamma.resize(nv, nv);
  lin.Lambda.resize(nv, nv);
  for (int i = 0; i < nv; ++i) {
    Eigen::VectorXd step = Eigen::VectorXd::Unit(nv, i) * epsilon;
    // eq. (10): δθ̈ = Γ δθ + Λ δθ̇ + Φ₀ Sᵀ δτ
    Eigen::VectorXd plus = ComputeConstrainedDynamics(m, d, IntegratePose(m, qpos0, step), zero,
                                                      contact_bodies).Acceleration(tau0);
    Eigen::VectorXd minus = ComputeConstrainedDynamics(m, d, IntegratePose(m, qpos0, -step),
                                                       zero, contact_bodies).Acceleration(tau0);
    lin.Gamma.col(i) = (plus - minus) / (2 * epsilon);
    Eigen::VectorXd phi_plus = ComputeConstrainedDynamics(m, d, qpos0, step, contact_bodies).phi;
    Eigen::VectorXd phi_minus = ComputeConstrainedDynamics(m, d, qpos0, -step, contact_bodies).phi;
    lin.Lambda.col(i) = (phi_plus - phi_minus) / (2 * epsilon);
  }
  return lin;
}

}  // namespace hbal
