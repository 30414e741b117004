#include "model/constrained_dynamics.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "model/equality_constraints.h"
#include "model/mujoco_compat.h"
#include "model/util/bit_equal.h"
#include "model/util/error.h"

namespace hbal {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// J̇_C θ̇ from the velocity stage in d (mj_comVel: cvel, cdof_dot at θ, θ̇): the bodies'
// accelerations at θ̈ = 0 without gravity, the recursion of mj_rne, cacc = cacc_parent +
// Σ cdof_dot θ̇, moved from the com frame to each body's origin as mj_objectAcceleration does
// (the classical acceleration: plus ω × v), translational rows first
void ContactJacobianRate(const mjModel* m, const mjData* d, const std::vector<int>& contact_bodies,
                         Eigen::VectorXd* out) {
  Eigen::VectorXd& rate = *out;
  rate.resize(6 * contact_bodies.size());
  if (contact_bodies.empty()) return;
  // the bodies' accelerations, kept per thread: no allocation once sized
  thread_local Eigen::Matrix<double, 6, Eigen::Dynamic> cacc;
  thread_local std::vector<char> needed;
  cacc.resize(6, m->nbody);
  cacc.col(0).setZero();
  // only the contact bodies and their ancestors (a parent's id is below its children's)
  needed.assign(m->nbody, 0);
  for (int body : contact_bodies) {
    for (int b = body; b > 0 && !needed[b]; b = m->body_parentid[b]) needed[b] = 1;
  }
  for (int b = 1; b < m->nbody; ++b) {
    if (!needed[b]) continue;
    cacc.col(b) = cacc.col(m->body_parentid[b]);
    for (int j = m->body_dofadr[b]; j < m->body_dofadr[b] + m->body_dofnum[b]; ++j) {
      cacc.col(b) += Eigen::Map<const Eigen::Matrix<double, 6, 1>>(d->cdof_dot + 6 * j) *
                     d->qvel[j];
    }
  }
  for (size_t i = 0; i < contact_bodies.size(); ++i) {
    const int b = contact_bodies[i];
    // from the com of the body's tree to its origin: lin += rot × (p − c)
    const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) -
                                   Eigen::Map<const Eigen::Vector3d>(
                                       d->subtree_com + 3 * m->body_rootid[b]);
    const Eigen::Vector3d omega = Eigen::Map<const Eigen::Vector3d>(d->cvel + 6 * b);
    const Eigen::Vector3d velocity =
        Eigen::Map<const Eigen::Vector3d>(d->cvel + 6 * b + 3) + omega.cross(offset);
    const Eigen::Vector3d alpha = cacc.col(b).head<3>();
    rate.segment<3>(6 * i) = cacc.col(b).tail<3>() + alpha.cross(offset) + omega.cross(velocity);
    rate.segment<3>(6 * i + 3) = alpha;
  }
}

// M⁻¹'s lower triangle from mujoco's factor M = Lᵀ D L (qLD after mj_factorM; its layout
// differs by version, mjcompat::ForEachFactorEntry): M⁻¹ = Sᵀ S with
// S = D^-1/2 L⁻ᵀ, whose column i is zero but on i and its ancestors (the tree's sparsity: a few
// entries), then the lower triangle of SᵀS
Eigen::MatrixXd InverseInertiaLower(const mjModel* m, const mjData* d) {
  const int nv = m->nv;
  // column i of L⁻ᵀ solves Lᵀ x = e_i, from i upwards, each entry scaled by D_r^-1/2 once it is
  // final (the entries below r on the path have all been used)
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(nv, nv);
  for (int i = 0; i < nv; ++i) {
    double* column = s.col(i).data();
    column[i] = 1;
    for (int r = i; r >= 0; r = m->dof_parentid[r]) {
      const double x = column[r];  // final here: held in a register, not reloaded per store
      mjcompat::ForEachFactorEntry(m, d, r, [&](int a, double l) { column[a] -= l * x; });
      column[r] = x * mjcompat::FactorDiagonalSqrtInv(m, d, r);
    }
  }
  // M⁻¹(i, j) = Σ_r S(r, i) S(r, j) over r ≤ j ≤ i (an ancestor's index is below its
  // descendants'): the columns' heads, not the whole of SᵀS
  Eigen::MatrixXd m_inv(nv, nv);
  for (int j = 0; j < nv; ++j) {
    const auto column_j = s.col(j).head(j + 1);
    for (int i = j; i < nv; ++i) m_inv(i, j) = s.col(i).head(j + 1).dot(column_j);
  }
  return m_inv;
}

// M dense from mujoco's sparse qM (the copy mj_fullM makes: the diagonal at dof_Madr[i], then
// M(i, a) for i's ancestors a, nearest first)
void DenseInertia(const mjModel* m, const mjData* d, Eigen::MatrixXd* dense) {
  const int nv = m->nv;
  dense->setZero(nv, nv);
  // where each entry of qM goes, for the tree it was made for (kept per thread: walking the
  // ancestors is a chain of dependent loads, the table a plain gather and scatter)
  thread_local std::vector<int> parent, madr, source, lower, upper;
  if (!(static_cast<int>(parent.size()) == nv &&
        std::equal(parent.begin(), parent.end(), m->dof_parentid) &&
        std::equal(madr.begin(), madr.end(), m->dof_Madr))) {
    parent.assign(m->dof_parentid, m->dof_parentid + nv);
    madr.assign(m->dof_Madr, m->dof_Madr + nv);
    source.clear();
    lower.clear();
    upper.clear();
    for (int i = 0; i < nv; ++i) {
      int entry = m->dof_Madr[i];
      for (int j = i; j >= 0; j = m->dof_parentid[j]) {
        source.push_back(entry++);
        lower.push_back(i + nv * j);  // (i, j): j is i or an ancestor, j ≤ i
        upper.push_back(j + nv * i);
      }
    }
  }
  double* out = dense->data();
  for (size_t k = 0; k < source.size(); ++k) out[lower[k]] = out[upper[k]] = d->qM[source[k]];
}

// the active joint couplings' rows below the contact rows of J_C (and J̇_C θ̇)
void AppendEqualityRows(const mjModel* m, const Eigen::VectorXd& qpos,
                        const Eigen::VectorXd& qvel, bool rates, ConstrainedDynamics* dyn) {
  const EqualityRows rows = ComputeEqualityRows(m, qpos, qvel);
  if (rows.J.rows() == 0) return;
  const Eigen::Index contact_rows = dyn->Jc.rows();
  dyn->Jc.conservativeResize(contact_rows + rows.J.rows(), Eigen::NoChange);
  dyn->Jc.bottomRows(rows.J.rows()) = rows.J;
  if (rates) {
    dyn->Jcdot_qvel.conservativeResize(contact_rows + rows.J.rows());
    dyn->Jcdot_qvel.tail(rows.J.rows()) = rows.Jdot_qvel;
  }
  dyn->equality_rows = static_cast<int>(rows.J.rows());
}

}  // namespace

Eigen::MatrixXd ContactJacobian(const mjModel* m, const mjData* d,
                                const std::vector<int>& contact_bodies) {
  Eigen::MatrixXd jac;
  ContactJacobian(m, d, contact_bodies, &jac);
  return jac;
}

void ContactJacobian(const mjModel* m, const mjData* d, const std::vector<int>& contact_bodies,
                     Eigen::MatrixXd* jac) {
  const int nv = m->nv;
  jac->resize(6 * contact_bodies.size(), nv);
  // mj_jacBody's row-major outputs, kept per thread: no allocation once sized
  thread_local RowMatrix jacp, jacr;
  jacp.resize(3, nv);
  jacr.resize(3, nv);
  for (size_t i = 0; i < contact_bodies.size(); ++i) {
    mj_jacBody(m, d, jacp.data(), jacr.data(), contact_bodies[i]);
    jac->middleRows(6 * i, 3) = jacp;
    jac->middleRows(6 * i + 3, 3) = jacr;
  }
}

namespace {

void CheckState(const mjModel* m, Eigen::Ref<const Eigen::VectorXd> qpos,
                Eigen::Ref<const Eigen::VectorXd> qvel, const std::vector<int>& contact_bodies) {
  if (qpos.size() != m->nq || qvel.size() != m->nv) {
    throw Error("dynamics: qpos has " + std::to_string(qpos.size()) + " numbers (nq " +
                std::to_string(m->nq) + "), qvel " + std::to_string(qvel.size()) + " (nv " +
                std::to_string(m->nv) + ")");
  }
  if (!qpos.allFinite() || !qvel.allFinite()) throw Error("dynamics: qpos or qvel is not finite");
  for (int body : contact_bodies) {
    if (body <= 0 || body >= m->nbody) throw Error("dynamics: no body with id " +
                                                   std::to_string(body));
  }
}

// whether the cholesky of a gram matrix met no dependent row: every pivot above kDependentRow
// of its diagonal entry (the same test as DependentRows', on the factor already made)
bool PivotsIndependent(const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::MatrixXd& gram) {
  if (llt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd& l = llt.matrixLLT();
  for (Eigen::Index i = 0; i < gram.rows(); ++i) {
    if (!(l(i, i) * l(i, i) > kDependentRow * gram(i, i))) return false;
  }
  return true;
}

// 0 ... count − 1 without the ascending indices `removed`
std::vector<int> Complement(const std::vector<int>& removed, Eigen::Index count) {
  std::vector<int> kept;
  size_t next = 0;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    if (next < removed.size() && removed[next] == i) {
      ++next;
    } else {
      kept.push_back(i);
    }
  }
  return kept;
}

// eqs. (4)-(6) from d, whose stages are done at (qpos, qvel): M, h, Sᵀ, J_C, J̇_C θ̇ (the rates
// and h only when all)
void ReadEquationOfMotion(const mjModel* m, const mjData* d, Eigen::Ref<const Eigen::VectorXd> qpos,
                          Eigen::Ref<const Eigen::VectorXd> qvel,
                          const std::vector<int>& contact_bodies, bool all,
                          ConstrainedDynamics* out) {
  // every term assigned into out's own storage: no allocation when it has the sizes already
  ConstrainedDynamics& dyn = *out;
  const int nv = m->nv, nu = m->nu;
  // eq. (4): M θ̈ + h = Sᵀ τ + J_Cᵀ f_C (Φ alone does not need M dense)
  if (!all) {  // Φ alone: what it does not need left empty, as in a fresh ConstrainedDynamics
    dyn.M.resize(0, 0);
    dyn.h.resize(0);
    dyn.Jcdot_qvel.resize(0);
    dyn.phi.resize(0);
  }
  if (all) DenseInertia(m, d, &dyn.M);
  if (all) {
    dyn.h = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, nv) -
            Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, nv);
  }
  // eq. (5): generalized force = actuator_momentᵀ · actuator force
  // (a row-major nu x nv is Sᵀ's column-major layout: copied only when its bytes change)
  thread_local std::vector<mjtNum> moment;  // mujoco 3's sparse moments made dense
  const Eigen::Map<const Eigen::MatrixXd> st(mjcompat::DenseActuatorMoment(m, d, &moment), nv,
                                             nu);
  if (!BitEqual(dyn.St, st)) dyn.St = st;
  ContactJacobian(m, d, contact_bodies, &dyn.Jc);
  if (all) ContactJacobianRate(m, d, contact_bodies, &dyn.Jcdot_qvel);
  dyn.equality_rows = 0;
  if (m->neq > 0) AppendEqualityRows(m, qpos, qvel, all, &dyn);
}

}  // namespace

ConstrainedDynamics ComputeConstrainedDynamics(const mjModel* m, mjData* d,
                                               Eigen::Ref<const Eigen::VectorXd> qpos,
                                               Eigen::Ref<const Eigen::VectorXd> qvel,
                                               const std::vector<int>& contact_bodies,
                                               DynamicsTerms terms) {
  ConstrainedDynamics dyn;
  ComputeConstrainedDynamics(m, d, qpos, qvel, contact_bodies, terms, &dyn);
  return dyn;
}

void ComputeConstrainedDynamics(const mjModel* m, mjData* d,
                                Eigen::Ref<const Eigen::VectorXd> qpos,
                                Eigen::Ref<const Eigen::VectorXd> qvel,
                                const std::vector<int>& contact_bodies, DynamicsTerms terms,
                                ConstrainedDynamics* out) {
  CheckState(m, qpos, qvel, contact_bodies);
  const int nv = m->nv;
  ConstrainedDynamics& dyn = *out;
  const bool all = terms != DynamicsTerms::kPhiOnly;

  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d->qvel, nv) = qvel;
  if (m->ntendon == 0) {
    // the stages of mj_fwdPosition and mj_fwdVelocity that M, h, Sᵀ and J_C come from, in their
    // order, without collision and constraints (the same numbers, see the tests): Φ needs only
    // the position stages
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mjcompat::ComputeInertia(m, d);  // mj_crb (2.2)
    mj_transmission(m, d);
    if (all) {
      mj_comVel(m, d);
      mj_passive(m, d);
      mj_rne(m, d, 0, d->qfrc_bias);
    }
  } else {
    mj_fwdPosition(m, d);
    if (all) mj_fwdVelocity(m, d);
  }
  ReadEquationOfMotion(m, d, qpos, qvel, contact_bodies, all, &dyn);
  if (terms == DynamicsTerms::kEquationOfMotion) {
    dyn.Phi.resize(0, 0);
    dyn.phi.resize(0);
    return;
  }

  // eq. (7) from mujoco's sparse factor of M (InverseInertiaLower); J_C M⁻¹ J_Cᵀ is factored,
  // never inverted
  if (m->ntendon == 0) mj_factorM(m, d);  // else mj_fwdPosition did
  for (int i = 0; i < nv; ++i) {
    const double pivot = mjcompat::FactorDiagonal(m, d, i);
    if (!(pivot > 0) || !std::isfinite(pivot)) throw Error("dynamics: M is not positive definite");
  }
  Eigen::MatrixXd m_inv = InverseInertiaLower(m, d);
  dyn.dependent_rows.clear();
  if (dyn.Jc.rows() > 0) {
    // M⁻¹ J_Cᵀ
    Eigen::MatrixXd x = m_inv.selfadjointView<Eigen::Lower>() * dyn.Jc.transpose();
    Eigen::MatrixXd gram = dyn.Jc * x;  // J_C M⁻¹ J_Cᵀ
    Eigen::LLT<Eigen::MatrixXd> a_llt(gram);  // = L Lᵀ
    const Eigen::VectorXd* rate = &dyn.Jcdot_qvel;
    Eigen::VectorXd kept_rate;
    if (!PivotsIndependent(a_llt, gram)) {
      // dependent rows (a leg without an ankle roll): Φ and φ from the independent ones, the
      // same matrices (the constraints they impose are all of J_C's)
      dyn.dependent_rows = DependentRows(gram);
      const std::vector<int> kept = Complement(dyn.dependent_rows, dyn.Jc.rows());
      x = Eigen::MatrixXd(x(Eigen::all, kept));
      gram = Eigen::MatrixXd(gram(kept, kept));
      a_llt.compute(gram);
      if (all) {
        kept_rate = dyn.Jcdot_qvel(kept);
        rate = &kept_rate;
      }
    }
    // M⁻¹ J_Cᵀ (J_C M⁻¹ J_Cᵀ)⁻¹ J_C M⁻¹ = Wᵀ W with Wᵀ = M⁻¹ J_Cᵀ L⁻ᵀ, solved column by column
    // with axpys down its contiguous columns (Eigen's blocked solve costs 7x at 12 x 12)
    if (x.cols() > 0) {
      Eigen::MatrixXd wt = x;
      const Eigen::MatrixXd& l = a_llt.matrixLLT();
      for (Eigen::Index j = 0; j < wt.cols(); ++j) {
        for (Eigen::Index k = 0; k < j; ++k) wt.col(j) -= l(j, k) * wt.col(k);
        wt.col(j) /= l(j, j);
      }
      m_inv.selfadjointView<Eigen::Lower>().rankUpdate(wt, -1);
      if (all) dyn.phi = -x * a_llt.solve(*rate);
    } else if (all) {
      dyn.phi = Eigen::VectorXd::Zero(nv);
    }
  }
  // one triangle, copied to the other: Φ is symmetric to the last bit
  m_inv.triangularView<Eigen::StrictlyUpper>() = m_inv.transpose();
  dyn.Phi = std::move(m_inv);
  if (all) {
    if (dyn.Jc.rows() == 0) dyn.phi = Eigen::VectorXd::Zero(nv);
    dyn.phi -= dyn.Phi * dyn.h;
  }
}

ConstrainedDynamics EquationOfMotionFromData(const mjModel* m, const mjData* d,
                                             const std::vector<int>& contact_bodies) {
  ConstrainedDynamics dyn;
  EquationOfMotionFromData(m, d, contact_bodies, &dyn);
  return dyn;
}

void EquationOfMotionFromData(const mjModel* m, const mjData* d,
                              const std::vector<int>& contact_bodies, ConstrainedDynamics* dyn) {
  const Eigen::Map<const Eigen::VectorXd> qpos(d->qpos, m->nq), qvel(d->qvel, m->nv);
  CheckState(m, qpos, qvel, contact_bodies);
  ReadEquationOfMotion(m, d, qpos, qvel, contact_bodies, true, dyn);
  dyn->Phi.resize(0, 0);
  dyn->phi.resize(0);
}

std::vector<int> DependentRows(const Eigen::MatrixXd& gram) {
  const Eigen::Index n = gram.rows();
  // l.row(i) holds row i of the factor over the kept rows so far (column c: the c-th kept row)
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> kept, dependent;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (size_t c = 0; c < kept.size(); ++c) {
      const int r = kept[c];
      const Eigen::Index t = static_cast<Eigen::Index>(c);
      l(i, t) = (gram(i, r) - l.row(i).head(t).dot(l.row(r).head(t))) / l(r, t);
    }
    const Eigen::Index width = static_cast<Eigen::Index>(kept.size());
    const double pivot = gram(i, i) - l.row(i).head(width).squaredNorm();
    if (pivot > kDependentRow * gram(i, i)) {
      l(i, width) = std::sqrt(pivot);
      kept.push_back(static_cast<int>(i));
    } else {
      l.row(i).setZero();
      dependent.push_back(static_cast<int>(i));
    }
  }
  return dependent;
}

std::vector<int> IndependentRows(const Eigen::MatrixXd& jc) {
  Eigen::MatrixXd scaled = jc;
  for (Eigen::Index i = 0; i < scaled.rows(); ++i) {
    const double norm = scaled.row(i).norm();
    if (norm > 0) scaled.row(i) /= norm;
  }
  return Complement(DependentRows(scaled * scaled.transpose()), jc.rows());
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
