#include "model/holding_torque.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/nnls.h"
#include "model/util/bit_equal.h"
#include "model/util/error.h"

namespace hbal {
namespace {

constexpr double kFriction = 1;          // μ of the pyramid the floor can give
constexpr double kBalanceWeight = 1e6;   // the balance rows against the least-norm rows
constexpr double kBalanceTolerance = 1e-8;  // relative balance residual of pushing forces

bool InsidePyramids(const Eigen::VectorXd& forces) {
  for (int c = 0; c < forces.size() / 3; ++c) {
    const Eigen::Vector3d f = forces.segment<3>(3 * c);
    if (f.z() < 0 || std::max(std::abs(f.x()), std::abs(f.y())) > kFriction * f.z()) return false;
  }
  return true;
}

// Sᵀ's factorisations: Z, the generalized directions no actuator reaches (the floating base for
// a humanoid), from its svd, and its complete orthogonal decomposition for τ. Sᵀ of joint motors
// is the same at every pose, and a derivation asks for τ at some 40 poses: the factors are kept
// per thread and made again only when Sᵀ changes (compared to the bit, so τ is the same as
// when they were made every call)
struct ActuationFactors {
  Eigen::MatrixXd st;
  Eigen::MatrixXd z;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
};

const ActuationFactors& FactorsOf(const Eigen::MatrixXd& st) {
  thread_local ActuationFactors factors;
  if (BitEqual(factors.st, st) && factors.st.size() > 0) return factors;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(st, Eigen::ComputeFullU);
  svd.setThreshold(1e-9);
  factors.z = svd.matrixU().rightCols(st.rows() - svd.rank());
  factors.cod.compute(st);
  factors.st = st;
  return factors;
}

// the least-norm point forces that balance the unactuated rows with every point in its
// friction pyramid: f = Eλ, λ ≥ 0 on the pyramid edges (±μ, ±μ, 1), by non-negative least
// squares with the balance rows weighted far above the norm rows
Eigen::VectorXd PyramidForces(const Eigen::MatrixXd& balance, const Eigen::VectorXd& load) {
  const int corners = static_cast<int>(balance.cols()) / 3;
  Eigen::MatrixXd edges = Eigen::MatrixXd::Zero(3 * corners, 4 * corners);
  for (int c = 0; c < corners; ++c) {
    for (int e = 0; e < 4; ++e) {
      edges.block<3, 1>(3 * c, 4 * c + e) =
          Eigen::Vector3d(e % 2 ? kFriction : -kFriction, e / 2 ? kFriction : -kFriction, 1);
    }
  }
  const double scale = kBalanceWeight / std::max(balance.norm(), 1e-12);
  Eigen::MatrixXd C(balance.rows() + 3 * corners, 4 * corners);
  C << scale * balance * edges, edges;
  Eigen::VectorXd d(C.rows());
  d << scale * load, Eigen::VectorXd::Zero(3 * corners);
  return edges * SolveNnls(C, d).x;
}

// the rule of holding_torque.h on the surfaces found at qpos, or on carried ones
ContactTorque ContactTorqueOn(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                              const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                              const std::vector<int>& contact_bodies,
                              const std::vector<ContactSurface>* carried) {
  // without actuators Sᵀ has no columns and nothing holds a pose (its svd would crash)
  if (m->nu == 0) {
    throw Error("the model has no actuators: a pose is held by their torques (add a motor per "
                "joint in <actuator>)");
  }
  ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, d, qpos, qvel, contact_bodies);
  // the surfaces found at qpos, or the given ones carried there
  std::vector<ContactSurface> surfaces;
  if (carried) {
    surfaces = *carried;
    UpdateContactSurfaces(m, d, &surfaces);
  } else {
    surfaces = FindContactSurfaces(m, d, contact_bodies);
  }
  Eigen::MatrixXd corner_jac = ContactPointJacobian(m, d, surfaces);

  // Z: the generalized directions no actuator reaches (the floating base for a humanoid)
  const ActuationFactors& actuation = FactorsOf(dyn.St);
  const Eigen::MatrixXd& z = actuation.z;

  // least-norm point forces balancing the unactuated rows of eq. (4)
  Eigen::VectorXd load = dyn.M * qacc + dyn.h;
  Eigen::MatrixXd balance = z.transpose() * corner_jac.transpose();
  Eigen::VectorXd unactuated = z.transpose() * load;
  // the model's joint couplings (the last rows of J_C) add their forces λ, free: Zᵀ(Mθ̈ + h) =
  // ZᵀJ_pᵀf + ZᵀJ_eqᵀλ. their range is projected out of the balance (P = I − B_λB_λ⁺), f is
  // found as without them, and λ = B_λ⁺(Zᵀ(Mθ̈ + h) − ZᵀJ_pᵀf)
  const int ne = dyn.equality_rows;
  const Eigen::MatrixXd equality_jac = dyn.Jc.bottomRows(ne);
  Eigen::MatrixXd lambda_balance, projector;  // B_λ = ZᵀJ_eqᵀ, P
  if (ne > 0) {
    lambda_balance = z.transpose() * equality_jac.transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> lambda_svd(lambda_balance, Eigen::ComputeThinU);
    lambda_svd.setThreshold(1e-9);
    const Eigen::MatrixXd range = lambda_svd.matrixU().leftCols(lambda_svd.rank());
    projector = Eigen::MatrixXd::Identity(range.rows(), range.rows()) - range * range.transpose();
    balance = projector * balance;
    unactuated = projector * unactuated;
  }
  Eigen::VectorXd forces = balance.completeOrthogonalDecomposition().solve(unactuated);
  // a floor only pushes: when the least-norm forces pull or slip, the least-norm forces within
  // the friction pyramids instead (the same where the first are inside them)
  // (when no such forces balance the pose, e.g. a com beyond the soles, the least-norm forces
  // stay and FloorCanHold() says so)
  if (!InsidePyramids(forces)) {
    Eigen::VectorXd pushing = PyramidForces(balance, unactuated);
    if ((balance * pushing - unactuated).norm() <= kBalanceTolerance * unactuated.norm()) {
      forces = pushing;
    }
  }
  // actuated rows: Sᵀ τ = M θ̈ + h − J_pᵀ f (− J_eqᵀλ)
  ContactTorque result;
  result.surfaces = std::move(surfaces);
  result.corner_forces = forces;
  Eigen::VectorXd actuated = load - corner_jac.transpose() * forces;
  if (ne > 0) {
    result.equality_forces = lambda_balance.completeOrthogonalDecomposition().solve(
        z.transpose() * load - z.transpose() * (corner_jac.transpose() * forces));
    actuated -= equality_jac.transpose() * result.equality_forces;
  }
  result.tau = actuation.cod.solve(actuated);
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

}  // namespace

ContactTorque ComputeContactTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                                   const std::vector<int>& contact_bodies) {
  return ContactTorqueOn(m, d, qpos, qvel, qacc, contact_bodies, nullptr);
}

ContactTorque ComputeContactTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                                   const std::vector<ContactSurface>& surfaces) {
  std::vector<int> bodies;
  for (const ContactSurface& surface : surfaces) bodies.push_back(surface.body);
  return ContactTorqueOn(m, d, qpos, qvel, qacc, bodies, &surfaces);
}

ContactTorque ComputeHoldingTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const std::vector<int>& contact_bodies) {
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(m->nv);
  return ComputeContactTorque(m, d, qpos, zero, zero, contact_bodies);
}

ContactTorque ComputeHoldingTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const std::vector<ContactSurface>& surfaces) {
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(m->nv);
  return ComputeContactTorque(m, d, qpos, zero, zero, surfaces);
}

}  // namespace hbal
