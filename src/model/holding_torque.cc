#include "model/holding_torque.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "model/constrained_dynamics.h"
#include "model/sole.h"

namespace hbal {

ContactTorque ComputeContactTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                                   const std::vector<int>& contact_bodies) {
  const int nv = m->nv;
  ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, d, qpos, qvel, contact_bodies);
  std::vector<Sole> soles;
  for (int body : contact_bodies) soles.push_back(FindSole(m, d, body));
  Eigen::MatrixXd corner_jac = CornerJacobian(m, d, soles);

  // Z: the generalized directions no actuator reaches (the floating base for a humanoid)
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(dyn.St, Eigen::ComputeFullU);
  svd.setThreshold(1e-9);
  Eigen::MatrixXd z = svd.matrixU().rightCols(nv - svd.rank());

  // least-norm corner forces balancing the unactuated rows of eq. (4)
  Eigen::VectorXd load = dyn.M * qacc + dyn.h;
  Eigen::MatrixXd balance = z.transpose() * corner_jac.transpose();
  Eigen::VectorXd forces = balance.completeOrthogonalDecomposition().solve(z.transpose() * load);
  // actuated rows: Sᵀ τ = M θ̈ + h − J_pᵀ f
  ContactTorque result;
  result.corner_forces = forces;
  result.tau = dyn.St.completeOrthogonalDecomposition().solve(load - corner_jac.transpose() *
                                                              forces);
  result.acceleration_residual = (dyn.Acceleration(result.tau) - qacc).norm();

  result.min_normal_force = forces.size() ? std::numeric_limits<double>::infinity() : 0.0;
  result.max_friction_ratio = 0;
  for (int c = 0; c < forces.size() / 3; ++c) {
    Eigen::Vector3d f = forces.segment<3>(3 * c);
    result.min_normal_force = std::min(result.min_normal_force, f.z());
    double ratio = std::max(std::abs(f.x()), std::abs(f.y())) / std::max(f.z(), 1e-12);
    result.max_friction_ratio = std::max(result.max_friction_ratio, ratio);
  }
  return result;
}

ContactTorque ComputeHoldingTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const std::vector<int>& contact_bodies) {
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(m->nv);
  return ComputeContactTorque(m, d, qpos, zero, zero, contact_bodies);
}

}  // namespace hbal
