#include "model/constrained_dynamics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "model/error.h"
#include "model/tangent.h"

namespace hbal {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// sets qpos and runs the position-dependent kinematics that mj_jac needs
void SetKinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos) {
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

// J̇_C θ̇ by a central difference of J_C along θ̇ in the tangent space; the step is scaled so
// that the pose moves by about 1e-6 whatever |θ̇| is.
Eigen::VectorXd ContactJacobianRate(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                    const Eigen::VectorXd& qvel,
                                    const std::vector<int>& contact_bodies) {
  const int rows = 6 * static_cast<int>(contact_bodies.size());
  double speed = qvel.norm();
  if (rows == 0 || speed == 0) return Eigen::VectorXd::Zero(rows);
  double step = 1e-6 / speed;
  SetKinematics(m, d, IntegratePose(m, qpos, qvel, step));
  Eigen::MatrixXd jac_plus = ContactJacobian(m, d, contact_bodies);
  SetKinematics(m, d, IntegratePose(m, qpos, qvel, -step));
  Eigen::MatrixXd jac_minus = ContactJacobian(m, d, contact_bodies);
  return (jac_plus - jac_minus) * qvel / (2 * step);
}

}  // namespace

Eigen::MatrixXd ContactJacobian(const mjModel* m, const mjData* d,
                                const std::vector<int>& contact_bodies) {
  const int nv = m->nv;
  Eigen::MatrixXd jac(6 * contact_bodies.size(), nv);
  RowMatrix jacp(3, nv), jacr(3, nv);
  for (size_t i = 0; i < contact_bodies.size(); ++i) {
    mj_jacBody(m, d, jacp.data(), jacr.data(), contact_bodies[i]);
    jac.middleRows(6 * i, 3) = jacp;
    jac.middleRows(6 * i + 3, 3) = jacr;
  }
  return jac;
}

ConstrainedDynamics ComputeConstrainedDynamics(const mjModel* m, mjData* d,
                                               const Eigen::VectorXd& qpos,
                                               const Eigen::VectorXd& qvel,
                                               const std::vector<int>& contact_bodies,
                                               DynamicsTerms terms) {
  const int nv = m->nv, nu = m->nu;
  if (qpos.size() != m->nq || qvel.size() != nv) {
    throw Error("dynamics: qpos has " + std::to_string(qpos.size()) + " numbers (nq " +
                std::to_string(m->nq) + "), qvel " + std::to_string(qvel.size()) + " (nv " +
                std::to_string(nv) + ")");
  }
  if (!qpos.allFinite() || !qvel.allFinite()) throw Error("dynamics: qpos or qvel is not finite");
  for (int body : contact_bodies) {
    if (body <= 0 || body >= m->nbody) throw Error("dynamics: no body with id " +
                                                   std::to_string(body));
  }
  ConstrainedDynamics dyn;
  const bool all = terms != DynamicsTerms::kPhiOnly;
  if (all) dyn.Jcdot_qvel = ContactJacobianRate(m, d, qpos, qvel, contact_bodies);

  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d->qvel, nv) = qvel;
  if (terms == DynamicsTerms::kEquationOfMotion && m->ntendon == 0) {
    // the stages of mj_fwdPosition and mj_fwdVelocity that M, h, Sᵀ and J_C come from, in their
    // order, without collision and constraints (the same numbers, see the tests)
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_transmission(m, d);
    mj_comVel(m, d);
    mj_passive(m, d);
    mj_rne(m, d, 0, d->qfrc_bias);
  } else {
    mj_fwdPosition(m, d);
    if (all) mj_fwdVelocity(m, d);
  }

  // eq. (4): M θ̈ + h = Sᵀ τ + J_Cᵀ f_C
  RowMatrix dense(nv, nv);
  mj_fullM(m, dense.data(), d->qM);
  dyn.M = dense;
  if (all) {
    dyn.h = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, nv) -
            Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, nv);
  }
  // eq. (5): generalized force = actuator_momentᵀ · actuator force
  dyn.St = Eigen::Map<const RowMatrix>(d->actuator_moment, nu, nv).transpose();
  dyn.Jc = ContactJacobian(m, d, contact_bodies);
  if (terms == DynamicsTerms::kEquationOfMotion) return dyn;

  // eq. (7) with the cholesky factor of M; J_C M⁻¹ J_Cᵀ is factored, never inverted
  Eigen::LLT<Eigen::MatrixXd> m_llt(dyn.M);
  if (m_llt.info() != Eigen::Success) throw Error("dynamics: M is not positive definite");
  Eigen::MatrixXd m_inv = m_llt.solve(Eigen::MatrixXd::Identity(nv, nv));
  if (contact_bodies.empty()) {
    dyn.Phi = m_inv;
  } else {
    Eigen::MatrixXd x = m_llt.solve(dyn.Jc.transpose());  // M⁻¹ J_Cᵀ
    Eigen::LLT<Eigen::MatrixXd> a_llt(dyn.Jc * x);         // J_C M⁻¹ J_Cᵀ
    if (a_llt.info() != Eigen::Success) {
      throw Error("dynamics: the contact constraints are not independent at this pose "
                  "(J_C is rank-deficient)");
    }
    dyn.Phi = m_inv - x * a_llt.solve(x.transpose());
    if (all) dyn.phi = -x * a_llt.solve(dyn.Jcdot_qvel);
  }
  dyn.Phi = (0.5 * (dyn.Phi + dyn.Phi.transpose())).eval();
  if (all) {
    if (contact_bodies.empty()) dyn.phi = Eigen::VectorXd::Zero(nv);
    dyn.phi -= dyn.Phi * dyn.h;
  }
  return dyn;
}

int SymmetricRank(const Eigen::MatrixXd& symmetric, double relative_tolerance) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& values = eigen.eigenvalues();
  double largest = values.cwiseAbs().maxCoeff();
  int rank = 0;
  for (int i = 0; i < values.size(); ++i) rank += values[i] > relative_tolerance * largest;
  return rank;
}

}  // namespace hbal
