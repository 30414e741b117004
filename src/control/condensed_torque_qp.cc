#include "control/condensed_torque_qp.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "control/torque_optimization.h"
#include "model/constrained_dynamics.h"
#include "model/util/bit_equal.h"

namespace hbal {
namespace {

// a diagonal entry of R below this fraction of the largest: [M_b; J_C] has dependent rows
constexpr double kRank = 1e-12;
// a joint coupling's force λ that moves θ̈ less than this fraction of the largest entry of F
// (ζ₁ = ζ₁₀ + F f) does not show in the cost: the condensed qp would be singular in it
constexpr double kLambdaRank = 1e-9;

}  // namespace

bool CondensedTorqueQp::FindActuatedRows(const Eigen::MatrixXd& st) {
  const int n = static_cast<int>(st.rows()), nu = static_cast<int>(st.cols());
  actuated_row_.assign(nu, -1);
  driven_.assign(n, 0);
  gear_.resize(nu);
  for (int i = 0; i < nu; ++i) {
    for (int r = 0; r < n; ++r) {
      if (st(r, i) == 0) continue;
      if (actuated_row_[i] >= 0 || driven_[r]) return false;
      actuated_row_[i] = r;
      driven_[r] = 1;
      gear_[i] = st(r, i);
    }
    if (actuated_row_[i] < 0) return false;
  }
  base_row_.clear();
  for (int r = 0; r < n; ++r) {
    if (!driven_[r]) base_row_.push_back(r);
  }
  gear_inverse_ = gear_.cwiseInverse();
  actuated_block_ = nu > 0;
  for (int i = 1; i < nu; ++i) actuated_block_ &= actuated_row_[i] == actuated_row_[0] + i;
  return true;
}

bool CondensedTorqueQp::Formulate(const TorqueProblemTerms& terms,
                                  const Eigen::MatrixXd& input_map, const Eigen::VectorXd& tau0,
                                  const TorqueWeights& weights) {
  const ConstrainedDynamics& dyn = *terms.dynamics;
  // the unknowns: the point forces f and, for the model's joint couplings, their forces λ (J_eq,
  // the last rows of J_C, below J_p): free and unweighted, else treated as f is
  const int ne = dyn.equality_rows;
  const int nc = static_cast<int>(terms.corner_jacobian.rows());
  const Eigen::MatrixXd* unknowns = &terms.corner_jacobian;
  if (ne > 0) {
    stacked_.resize(nc + ne, terms.corner_jacobian.cols());
    stacked_ << terms.corner_jacobian, dyn.Jc.bottomRows(ne);
    unknowns = &stacked_;
  }
  const Eigen::MatrixXd& jp = *unknowns;
  if (weights.w_tau != 0 || !(weights.w_a > 0) || !(weights.w_u > 0)) {
    return false;
  }
  // Sᵀ of joint motors is the same every step
  if (!BitEqual(st_, dyn.St)) {
    st_ = dyn.St;
    structured_ = FindActuatedRows(st_);
    input_map_.resize(0, 0);  // B̃ made again below
  }
  if (!structured_) return false;
  const int n = static_cast<int>(dyn.M.rows()), nu = static_cast<int>(dyn.St.cols());
  const int nf = static_cast<int>(jp.rows());
  const int k = static_cast<int>(input_map.rows());
  const int nb = n - nu;
  w_a_ = weights.w_a;

  // τ = D⁻¹(M_a θ̈ + h_a − J_p,aᵀ f) from the actuated rows of eq. (4), so ÛᵀSᵀτ = B̃(...) = K θ̈ +
  // ... with B̃ = ÛᵀSᵀD⁻¹ and K = B̃ M_a (M is symmetric: M_aᵀ is M's actuated columns)
  if (!actuated_block_) {
    m_actuated_ = dyn.M(Eigen::all, actuated_row_);
    j_actuated_ = jp(Eigen::all, actuated_row_);
  }
  const Eigen::Ref<const Eigen::MatrixXd> m_a = Actuated(dyn.M, m_actuated_);
  const Eigen::Ref<const Eigen::MatrixXd> j_a = Actuated(jp, j_actuated_);
  // (B̃ is made again only when ÛᵀSᵀ or D change)
  if (!BitEqual(input_map_, input_map)) {
    input_map_ = input_map;
    b_negated_ = -(input_map * gear_inverse_.asDiagonal());
    b_scaled_t_ = -b_negated_.transpose();
  }
  kt_.resize(n, k + 1);
  kt_product_.Run(m_a, b_scaled_t_, kt_.leftCols(k));
  kt_.col(k) = terms.qacc_star;

  // A = [J_C; M_b] and the cholesky of A Aᵀ (BuildConstraintRows)
  const int m = BuildConstraintRows(dyn, nullptr);
  // J_C's rows that depend on the rows before them (legs without an ankle roll) left out: the
  // others impose the same constraint (6), and the point forces in f are all kept
  if (!ContactRowsIndependent(m)) {
    jc_rows_ = IndependentRows(dyn.Jc);
    BuildConstraintRows(dyn, &jc_rows_);
  } else {
    jc_rows_.clear();
  }
  const int mc = static_cast<int>(a_.rows()) - nb;  // J_C's rows in A
  const int p = nb + mc;
  if (n - p < 0) return false;
  if (gram_llt_.info() != Eigen::Success) return false;
  const auto l = gram_llt_.matrixL();
  const auto l_diagonal = gram_llt_.matrixLLT().diagonal();
  if (p > 0 && !(l_diagonal.minCoeff() > kRank * l_diagonal.maxCoeff())) return false;
  // [F ζ₁₀] = L⁻¹[A_f c]: F = [0; L_bb⁻¹A_f,b] (L_bb the base rows' diagonal block of L)
  // (F's zero rows are set when the sizes change: nothing else writes them)
  if (f_map_.rows() != p || f_map_.cols() != nf + 1 || zero_rows_ != mc) {
    f_map_.setZero(p, nf + 1);
    zero_rows_ = mc;
  }
  for (int i = 0; i < mc; ++i) {
    f_map_(i, nf) = row_scale_[i] * -dyn.Jcdot_qvel[jc_rows_.empty() ? i : jc_rows_[i]];
  }
  for (int j = 0; j < nb; ++j) {
    const double scale = row_scale_[mc + j];
    f_map_.row(mc + j).head(nf) = scale * jp.col(base_row_[j]).transpose();
    f_map_(mc + j, nf) = scale * -dyn.h[base_row_[j]];
  }
  gram_llt_.matrixLLT()
      .bottomRightCorner(nb, nb)
      .triangularView<Eigen::Lower>()
      .solveInPlace(f_map_.bottomLeftCorner(nb, nf));
  l.solveInPlace(f_map_.col(nf));
  // λ must show in θ̈ (a coupling with an unactuated joint): between two motors it would trade
  // against τ freely, and H would be singular
  if (ne > 0) {
    const Eigen::VectorXd sigma = f_map_.middleCols(nc, ne).jacobiSvd().singularValues();
    if (!(sigma.minCoeff() > kLambdaRank * f_map_.leftCols(nf).cwiseAbs().maxCoeff())) {
      return false;
    }
  }
  zeta10_ = f_map_.col(nf);
  // Q₁ᵀ[Kᵀ θ̈*] = [K₁ᵀ t₁]; with Q₂ the rest of an orthonormal basis, U_w = K Q₂ and t₂ = Q₂ᵀθ̈*
  // are needed only in [U_w t₂]ᵀ[U_w t₂] = [Kᵀ θ̈*]ᵀ[Kᵀ θ̈*] − [K₁ᵀ t₁]ᵀ[K₁ᵀ t₁]
  rotated_.resize(p, k + 1);
  rotated_product_.Run(a_, kt_, rotated_);
  l.solveInPlace(rotated_);
  const auto t1 = rotated_.col(k);
  gram_k_.noalias() = kt_.transpose() * kt_;
  gram_k_.noalias() -= rotated_.transpose() * rotated_;

  // ÛᵀSᵀτ = U_w ζ₂ + U_f f + u₀; with ū = u* + ÛᵀSᵀτ₀ (eq. 30), s = U_f f + δ is the residual at
  // the best ζ₂ − t₂ = −U_wᵀN s / W_a, where it costs ½sᵀN s. [U_f δ] = K₁[F ζ₁₀] − B̃[J_p,aᵀ 0]
  // + (0, B̃h_a − ū + U_w t₂)
  rotated_t_ = rotated_.leftCols(k).transpose();
  u_f_.resize(k, nf + 1);
  u_f_product_.Run(rotated_t_, f_map_, u_f_);
  input_product_.Run(b_negated_, j_a, u_f_.leftCols(nf));
  // h_a entry by entry (an indexed view would copy actuated_row_); Expand uses it too
  h_actuated_.resize(nu);
  for (int i = 0; i < nu; ++i) h_actuated_[i] = dyn.h[actuated_row_[i]];
  u_f_.col(nf).noalias() -= b_negated_ * h_actuated_;
  u_f_.col(nf) -= terms.u_star;
  u_f_.col(nf).noalias() -= input_map * tau0;
  u_f_.col(nf) += gram_k_.col(k).head(k);
  n_inverse_ = gram_k_.topLeftCorner(k, k) / w_a_;
  n_inverse_.diagonal().array() += 1 / weights.w_u;
  n_llt_.compute(n_inverse_);
  if (n_llt_.info() != Eigen::Success) return false;
  v_ = u_f_;
  n_llt_.matrixL().solveInPlace(v_);  // L_N⁻¹[U_f δ]

  // ½fᵀH f + gᵀf: H = W_a FᵀF + U_fᵀN U_f + W_c, g = W_a Fᵀ(ζ₁₀ − t₁) + U_fᵀN δ (eq. 29), as the
  // first nf rows and the last row of W_a[F ζ₁₀−t₁]ᵀ[F ζ₁₀−t₁] + [U_f δ]ᵀN[U_f δ]; F is zero on
  // J_C's rows, so the first term sums over the base rows only (h_'s last diagonal entry, which
  // would need the others, is not used): h_ = GᵀG with G = [√W_a F_b; V], both triangles
  f_map_.col(nf) -= t1;
  g_t_.resize(nf + 1, nb + k);
  g_t_.leftCols(nb) = std::sqrt(w_a_) * f_map_.bottomRows(nb).transpose();
  g_t_.rightCols(k) = v_.transpose();
  h_.resize(nf + 1, nf + 1);
  hessian_product_.Run(g_t_, g_t_, h_);
  Eigen::MatrixXd& h = qp_.H;
  h = h_.topLeftCorner(nf, nf);
  PointForceWeights(terms, &point_weights_);
  h.diagonal().head(nc) += point_weights_;
  h.triangularView<Eigen::StrictlyUpper>() = h.transpose();
  qp_.g = h_.row(nf).head(nf).transpose();

  // the friction pyramids and f_z ≥ 0, the same every step
  const int corners = nc / 3;
  if (corners != corners_ || nf != unknowns_ || weights.friction != friction_) {
    const double inf = std::numeric_limits<double>::infinity();
    qp_.A_eq.resize(0, nf);
    qp_.b_eq.resize(0);
    qp_.A_in = FrictionPyramidRows(corners, weights.friction, nf, 0);
    qp_.b_in.setZero(4 * corners);
    qp_.lower.setConstant(nf, -inf);
    qp_.upper.setConstant(nf, inf);
    for (int c = 0; c < corners; ++c) qp_.lower[3 * c + 2] = 0;
    corners_ = corners;
    unknowns_ = nf;
    friction_ = weights.friction;
  }
  return true;
}

int CondensedTorqueQp::BuildConstraintRows(const ConstrainedDynamics& dyn,
                                           const std::vector<int>* rows) {
  // A θ̈ = c + A_f f with A = [J_C; M_b]: J_C θ̈ = −J̇_C θ̇ (eq. 6), M_b θ̈ = J_p,bᵀ f − h_b
  // (eq. 4), every row scaled to |A_i| = 1 (A kept as it is, not Aᵀ: its products are then the
  // kernels' own, A Aᵀ and A[Kᵀ θ̈*]). A Aᵀ = L Lᵀ makes Q₁ = AᵀL⁻ᵀ orthonormal with
  // Aᵀ = Q₁Lᵀ, so ζ₁ = Q₁ᵀθ̈ = L⁻¹(c + A_f f); Q₁ is never formed. J_C's rows come first: A_f is
  // zero on them, so F = L⁻¹A_f is zero there too and only the base rows' corner of L is solved
  const int n = static_cast<int>(dyn.M.rows()), nb = static_cast<int>(base_row_.size());
  const int m = rows ? static_cast<int>(rows->size()) : static_cast<int>(dyn.Jc.rows());
  const int p = nb + m;
  a_.resize(p, n);
  if (rows) {
    a_.topRows(m) = dyn.Jc(*rows, Eigen::all);
  } else {
    a_.topRows(m) = dyn.Jc;
  }
  for (int j = 0; j < nb; ++j) a_.row(m + j) = dyn.M.col(base_row_[j]).transpose();  // symmetric
  row_scale_ = a_.rowwise().norm().cwiseInverse();
  a_.array().colwise() *= row_scale_.array();
  gram_.resize(p, p);
  gram_product_.Run(a_, a_, gram_);
  gram_llt_.compute(gram_);
  return m;
}

bool CondensedTorqueQp::ContactRowsIndependent(int m) const {
  if (gram_llt_.info() != Eigen::Success) return false;
  // the rows are scaled to norm 1: the gram's diagonal is 1 (DependentRows' test)
  const auto l_diagonal = gram_llt_.matrixLLT().diagonal();
  for (int i = 0; i < m; ++i) {
    if (!(l_diagonal[i] * l_diagonal[i] > kDependentRow)) return false;
  }
  return true;
}

Eigen::Ref<const Eigen::MatrixXd> CondensedTorqueQp::Actuated(
    const Eigen::MatrixXd& a, const Eigen::MatrixXd& gathered) const {
  if (actuated_block_) return a.middleCols(actuated_row_[0], actuated_row_.size());
  return gathered;
}

void CondensedTorqueQp::Expand(const TorqueProblemTerms& terms, const Eigen::VectorXd& f,
                               Eigen::VectorXd* qacc, Eigen::VectorXd* tau) {
  const ConstrainedDynamics& dyn = *terms.dynamics;
  const Eigen::MatrixXd& jp = dyn.equality_rows > 0 ? stacked_ : terms.corner_jacobian;
  const int k = static_cast<int>(kt_.cols()) - 1;
  const auto l = gram_llt_.matrixL();
  // v = θ̈* − KᵀN s / W_a, θ̈ = Q₁ζ₁ + (I − Q₁Q₁ᵀ)v = v + Q₁(ζ₁ − Q₁ᵀv), ζ₁ = ζ₁₀ + F f
  const int nf = static_cast<int>(f.size());
  scratch_ = u_f_.col(nf);
  scratch_.noalias() += u_f_.leftCols(nf) * f;
  n_llt_.solveInPlace(scratch_);  // N s
  scratch_ /= w_a_;
  *qacc = kt_.col(k);
  qacc->noalias() -= kt_.leftCols(k) * scratch_;
  zeta_.noalias() = a_ * *qacc;
  l.solveInPlace(zeta_);
  zeta_ = zeta10_ - zeta_;
  zeta_.noalias() += f_map_.leftCols(nf) * f;
  l.transpose().solveInPlace(zeta_);
  qacc->noalias() += a_.transpose() * zeta_;
  tau->noalias() = Actuated(dyn.M, m_actuated_).transpose() * *qacc;
  *tau += h_actuated_;
  tau->noalias() -= Actuated(jp, j_actuated_).transpose() * f;
  *tau = tau->cwiseQuotient(gear_);
}

}  // namespace hbal
