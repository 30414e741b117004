#include "reduction/linearization.h"

#include "model/constrained_dynamics.h"
#include "model/tangent.h"
#include "reduction/derive_workspace.h"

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

ModeLinearization LinearizeAlongModes(const mjModel* m, const std::vector<mjData*>& data,
                                      const Eigen::VectorXd& qpos0, const Eigen::VectorXd& tau0,
                                      const std::vector<int>& contact_bodies,
                                      const Eigen::MatrixXd& u, double epsilon) {
  const int nv = m->nv, k = static_cast<int>(u.cols());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  // evaluation 4j + s: mode j, s = 0, 1 the pose ± ε Û_j, s = 2, 3 the velocity ± ε Û_j
  std::vector<Eigen::VectorXd> values(4 * k);
  ParallelFor(4 * k, data, [&](int i, mjData* d) {
    const Eigen::VectorXd step = u.col(i / 4) * (i % 2 == 0 ? epsilon : -epsilon);
    if (i % 4 < 2) {
      values[i] = ComputeConstrainedDynamics(m, d, IntegratePose(m, qpos0, step), zero,
                                             contact_bodies).Acceleration(tau0);
    } else {
      values[i] = ComputeConstrainedDynamics(m, d, qpos0, step, contact_bodies).phi;
    }
  });
  ModeLinearization lin;
  lin.GammaU.resize(nv, k);
  lin.LambdaU.resize(nv, k);
  for (int j = 0; j < k; ++j) {
    lin.GammaU.col(j) = (values[4 * j] - values[4 * j + 1]) / (2 * epsilon);
    lin.LambdaU.col(j) = (values[4 * j + 2] - values[4 * j + 3]) / (2 * epsilon);
  }
  return lin;
}

}  // namespace hbal
