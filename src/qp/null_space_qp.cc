#include "qp/null_space_qp.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "model/util/bit_equal.h"
#include "qp/qp.h"
#include "qp/qp_linear_algebra.h"

namespace hbal {
namespace internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// a column singleton's pivot must be at least this fraction of its row's largest |entry|
constexpr double kSingletonPivot = 1e-2;

}  // namespace

bool NullSpaceQp::Eliminate(const QuadraticProgram& qp, double tolerance) {
  const int n = qp.variables();
  const int m = static_cast<int>(qp.A_eq.rows());
  const MatrixXd& A = qp.A_eq;
  if (m == 0) return EliminateNothing(n);
  constrained_.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    constrained_[v] = std::isfinite(qp.lower[v]) || std::isfinite(qp.upper[v]) ||
                      (qp.A_in.rows() > 0 && !qp.A_in.col(v).isZero(0));
  }
  // column singletons take their rows, in column order
  singleton_row_.assign(n, -1);
  row_taken_.assign(m, 0);
  if (m > 0) {
    row_max_.setZero(m);
    for (int c = 0; c < n; ++c) row_max_ = row_max_.cwiseMax(A.col(c).cwiseAbs());
    for (int c = 0; c < n; ++c) {
      int count = 0, row = -1;
      const double* column = A.col(c).data();
      for (int r = 0; r < m && count < 2; ++r) {
        if (column[r] != 0) {
          ++count;
          row = r;
        }
      }
      if (count == 1 && !row_taken_[row] &&
          std::abs(column[row]) >= kSingletonPivot * row_max_[row]) {
        singleton_row_[c] = row;
        row_taken_[row] = 1;
      }
    }
  }
  columns_left_.clear();
  singles_.clear();
  for (int c = 0; c < n; ++c) (singleton_row_[c] < 0 ? columns_left_ : singles_).push_back(c);
  rows_left_.clear();
  for (int r = 0; r < m; ++r) {
    if (!row_taken_[r]) rows_left_.push_back(r);
  }
  const int nv = static_cast<int>(columns_left_.size());
  singletons_ = static_cast<int>(singles_.size());

  // the rows left: P A Q = L U, kernel Q [−U₁₁⁻¹U₁₂; I], x_p = Q [U₁₁⁻¹L₁₁⁻¹(P b)₁; 0]
  order_.clear();
  basic_ = 0;
  RowMatrix& z_basic = z_of_[1];
  if (!rows_left_.empty() && nv > 0) {
    lu_ = A(rows_left_, columns_left_);
    avoid_.resize(nv);
    for (int k = 0; k < nv; ++k) avoid_[k] = constrained_[columns_left_[k]];
    basic_ = RowPivotingLu(&lu_, avoid_, &lu_row_of_, &lu_column_of_);
    for (int k = basic_; k < nv; ++k) order_.push_back(columns_left_[lu_column_of_[k]]);
    for (int k = 0; k < basic_; ++k) order_.push_back(columns_left_[lu_column_of_[k]]);
    const auto U11 = lu_.topLeftCorner(basic_, basic_).triangularView<Eigen::Upper>();
    z_basic = -lu_.block(0, basic_, basic_, nv - basic_);
    U11.solveInPlace(z_basic);
    scratch_.resize(basic_);
    for (int i = 0; i < basic_; ++i) scratch_[i] = qp.b_eq[rows_left_[lu_row_of_[i]]];
    lu_.topLeftCorner(basic_, basic_).triangularView<Eigen::UnitLower>().solveInPlace(scratch_);
    U11.solveInPlace(scratch_);
  } else {
    order_ = columns_left_;
    z_basic.resize(0, nv);
    scratch_.resize(0);
  }
  free_ = nv - basic_;
  order_.insert(order_.end(), singles_.begin(), singles_.end());
  size_[0] = free_;
  size_[1] = basic_;
  size_[2] = singletons_;
  offset_[0] = 0;
  offset_[1] = free_;
  offset_[2] = free_ + basic_;
  position_.resize(n);
  group_.resize(n);
  for (int b = 0; b < 3; ++b) block_index_[b].clear();
  for (int k = 0; k < n; ++k) {
    const int b = k < free_ ? 0 : k < free_ + basic_ ? 1 : 2;
    position_[order_[k]] = k;
    group_[order_[k]] = b;
    block_index_[b].push_back(order_[k]);
  }

  // every singleton from its row: x_E = t + T_F x_F + T_B x_B
  t_free_.resize(singletons_, free_);
  t_basic_.resize(singletons_, basic_);
  t_.resize(singletons_);
  for (int e = 0; e < singletons_; ++e) {
    const int j = singles_[e], r = singleton_row_[j];
    const double pivot = A(r, j);
    t_[e] = qp.b_eq[r] / pivot;
    for (int k = 0; k < free_; ++k) t_free_(e, k) = -A(r, order_[k]) / pivot;
    for (int k = 0; k < basic_; ++k) t_basic_(e, k) = -A(r, order_[free_ + k]) / pivot;
  }
  have_singleton_rows_ = false;
  xp_.setZero(n);
  xp_.segment(free_, basic_) = scratch_;
  xp_.tail(singletons_) = t_;
  if (basic_ > 0 && singletons_ > 0) xp_.tail(singletons_).noalias() += t_basic_ * scratch_;

  // inconsistent equalities: x_p misses them
  if (m == 0) return true;
  scratch_.setZero(free_);
  ExpandReduced(scratch_, &x_full_);
  return (A * x_full_ - qp.b_eq).cwiseAbs().maxCoeff() <= tolerance;
}

bool NullSpaceQp::EliminateNothing(int n) {
  free_ = n;
  basic_ = singletons_ = 0;
  size_[0] = n;
  size_[1] = size_[2] = 0;
  offset_[0] = 0;
  offset_[1] = offset_[2] = n;
  order_.resize(n);
  position_.resize(n);
  group_.assign(n, 0);
  block_index_[0].resize(n);
  for (int k = 0; k < n; ++k) order_[k] = position_[k] = block_index_[0][k] = k;
  block_index_[1].clear();
  block_index_[2].clear();
  z_of_[1].resize(0, n);
  t_free_.resize(0, n);
  t_basic_.resize(0, 0);
  t_.resize(0);
  have_singleton_rows_ = false;
  xp_.setZero(n);
  return true;
}

const RowMatrix& NullSpaceQp::SingletonRows() {
  if (!have_singleton_rows_) {
    z_of_[2] = t_free_;
    if (basic_ > 0 && singletons_ > 0) AddProduct(t_basic_, z_of_[1], &z_of_[2]);
    have_singleton_rows_ = true;
  }
  return z_of_[2];
}

void NullSpaceQp::AddCongruence(int x) {
  int rank = 0;
  if (diagonal_[x] && h_diagonal_[x].minCoeff() >= 0) {
    wz_ = h_diagonal_[x].cwiseSqrt().asDiagonal() * (x == 1 ? z_of_[1] : SingletonRows());
  } else if (diagonal_[x]) {
    // not semidefinite: the plain congruence (the cholesky of G will tell)
    const RowMatrix& z = x == 1 ? z_of_[1] : SingletonRows();
    hz_ = h_diagonal_[x].asDiagonal() * z;
    reduced_hessian_.noalias() += z.transpose() * hz_;
    return;
  } else if (SemidefiniteFactor(h_block_[x][x], &factor_diagonal_, &factor_, &rank)) {
    // W Z_E = W T_F + (W T_B) Z_B saves forming Z_E when W has few rows
    const auto W = factor_.topRows(rank);
    if (x == 1 || have_singleton_rows_) {
      wz_.noalias() = W * z_of_[x];
    } else {
      wz_.noalias() = W * t_free_;
      if (basic_ > 0) {
        wt_.noalias() = W * t_basic_;
        wz_.noalias() += wt_ * z_of_[1];
      }
    }
  } else {
    // not semidefinite: the plain congruence (the cholesky of G will tell)
    const RowMatrix& z = x == 1 ? z_of_[1] : SingletonRows();
    hz_.noalias() = h_block_[x][x] * z;
    reduced_hessian_.noalias() += z.transpose() * hz_;
    return;
  }
  reduced_hessian_.selfadjointView<Eigen::Lower>().rankUpdate(wz_.transpose());
}

void NullSpaceQp::Reduce(const QuadraticProgram& qp) {
  const int n = qp.variables();
  if (NoEqualities()) {
    // no equalities: Z = I, x_p = 0, so G = (H + Hᵀ)/2 and a = g, entry for entry as below
    reduced_hessian_.noalias() = 0.5 * (qp.H + qp.H.transpose());
    reduced_gradient_ = qp.g;
    rows_reused_ = rows_kept_ && SameInequalities(qp);
    if (!rows_reused_) {
      AddInequalities(qp);
      kept_a_in_ = qp.A_in;
      kept_b_in_ = qp.b_in;
      kept_lower_ = qp.lower;
      kept_upper_ = qp.upper;
    }
    return;
  }
  rows_reused_ = false;
  // which blocks of H are nonzero (and which diagonal blocks are diagonal), then those blocks
  // of (H + Hᵀ)/2; a column with nothing off its diagonal needs no entry by entry look
  for (auto& row : nonzero_) std::fill(row, row + 3, false);
  std::fill(diagonal_, diagonal_ + 3, true);
  for (int j = 0; j < n; ++j) {
    const auto column = qp.H.col(j);
    const int gj = group_[j];
    const double off = std::max(j > 0 ? column.head(j).cwiseAbs().maxCoeff() : 0.0,
                                j + 1 < n ? column.tail(n - j - 1).cwiseAbs().maxCoeff() : 0.0);
    if (off == 0) {
      if (column[j] != 0) nonzero_[gj][gj] = true;
      continue;
    }
    for (int i = 0; i < n; ++i) {
      if (column[i] == 0) continue;
      const int gi = group_[i];
      nonzero_[gi][gj] = nonzero_[gj][gi] = true;
      if (gi == gj && i != j) diagonal_[gj] = false;
    }
  }
  for (int x = 0; x < 3; ++x) {
    for (int y = x; y < 3; ++y) {
      if (size_[x] == 0 || size_[y] == 0) nonzero_[x][y] = nonzero_[y][x] = false;
      if (!nonzero_[x][y]) continue;
      if (x == y && diagonal_[x]) {
        h_diagonal_[x] = qp.H.diagonal()(block_index_[x]);
        continue;
      }
      MatrixXd& h = h_block_[x][y];
      h.resize(size_[x], size_[y]);
      for (int c = 0; c < size_[y]; ++c) {
        const int vc = block_index_[y][c];
        for (int r = 0; r < size_[x]; ++r) {
          const int vr = block_index_[x][r];
          h(r, c) = 0.5 * (qp.H(vr, vc) + qp.H(vc, vr));
        }
      }
    }
  }

  // G = Σ_x Z_xᵀ H_xx Z_x + Σ_{x<y} (Z_xᵀ H_xy Z_y + its transpose), Z_F = I; lower triangle
  reduced_hessian_.setZero(free_, free_);
  if (nonzero_[0][0] && diagonal_[0]) reduced_hessian_.diagonal() = h_diagonal_[0];
  if (nonzero_[0][0] && !diagonal_[0]) reduced_hessian_ = h_block_[0][0];
  for (int x = 1; x < 3; ++x) {
    if (nonzero_[x][x]) AddCongruence(x);
  }
  for (int x = 0; x < 3; ++x) {
    for (int y = x + 1; y < 3; ++y) {
      if (!nonzero_[x][y]) continue;
      hz_.setZero(size_[x], free_);
      AddProduct(h_block_[x][y], y == 1 ? z_of_[1] : SingletonRows(), &hz_);
      if (x == 0) {
        cross_ = hz_;
      } else {
        cross_.noalias() = z_of_[1].transpose() * hz_;  // x = 1 < y
      }
      reduced_hessian_ += cross_ + cross_.transpose();
    }
  }
  // a = Σ_x Z_xᵀ y_x with y_x = g_x + Σ_y H_xy x_p,y (x_p is zero on F)
  for (int x = 0; x < 3; ++x) {
    y_[x] = qp.g(block_index_[x]);
    for (int b = 1; b < 3; ++b) {
      if (!nonzero_[x][b]) continue;
      const auto xp_b = xp_.segment(offset_[b], size_[b]);
      if (x == b && diagonal_[b]) {
        y_[x] += h_diagonal_[b].cwiseProduct(xp_b);
      } else if (x <= b) {
        y_[x].noalias() += h_block_[x][b] * xp_b;
      } else {
        y_[x].noalias() += h_block_[b][x].transpose() * xp_b;
      }
    }
  }
  // Z_Eᵀy_E = T_Fᵀy_E + Z_Bᵀ(T_Bᵀy_E)
  reduced_gradient_ = y_[0];
  if (singletons_ > 0) {
    reduced_gradient_.noalias() += t_free_.transpose() * y_[2];
    if (basic_ > 0) y_[1].noalias() += t_basic_.transpose() * y_[2];
  }
  if (basic_ > 0) reduced_gradient_.noalias() += z_of_[1].transpose() * y_[1];
  AddInequalities(qp);
}

bool NullSpaceQp::SameInequalities(const QuadraticProgram& qp) const {
  return BitEqual(qp.A_in, kept_a_in_) && BitEqual(qp.b_in, kept_b_in_) &&
         BitEqual(qp.lower, kept_lower_) && BitEqual(qp.upper, kept_upper_);
}

void NullSpaceQp::AddInequalities(const QuadraticProgram& qp) {
  rows_kept_ = false;  // d and the ids are made again here (MinimiseUntouched may keep them)
  const int n = qp.variables();
  const int m_in = static_cast<int>(qp.A_in.rows());
  int rows = m_in;
  for (int i = 0; i < n; ++i) rows += std::isfinite(qp.lower[i]) + std::isfinite(qp.upper[i]);
  inequality_rows_.resize(rows, free_);
  bounds_.resize(rows);
  row_weights_.resize(rows);
  ids_.resize(rows);
  row_of_id_.assign(m_in + 2 * n, -1);

  // A_in Z ≥ b_in − A_in x_p, over the nonzeros of A_in (A_in itself when Z = I: + 0 makes a
  // −0 the +0 the sum gives)
  if (m_in > 0 && NoEqualities()) {
    inequality_rows_.topRows(m_in) = qp.A_in.array() + 0.0;
    bounds_.head(m_in) = qp.b_in;
  } else if (m_in > 0) {
    auto top = inequality_rows_.topRows(m_in);
    top.setZero();
    bounds_.head(m_in) = qp.b_in;
    for (int v = 0; v < n; ++v) {
      const int k = position_[v], b = group_[v];
      const double* column = qp.A_in.col(v).data();
      for (int j = 0; j < m_in; ++j) {
        const double value = column[j];
        if (value == 0) continue;
        if (b == 0) {
          top(j, k) += value;
        } else {
          top.row(j) += value * (b == 1 ? z_of_[1] : SingletonRows()).row(k - offset_[b]);
          bounds_[j] -= value * xp_[k];
        }
      }
    }
  }
  if (m_in > 0) {
    row_weights_.head(m_in) = qp.A_in.rowwise().norm();
    for (int j = 0; j < m_in; ++j) {
      row_weights_[j] = row_weights_[j] > 0 ? 1 / row_weights_[j] : 1;
      ids_[j] = row_of_id_[j] = j;
    }
  }
  // Z_i ≥ l_i − x_p,i and −Z_i ≥ x_p,i − u_i
  int row = m_in;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1 : -1;
    for (int i = 0; i < n; ++i) {
      const double bound = side == 0 ? qp.lower[i] : qp.upper[i];
      if (!std::isfinite(bound)) continue;
      const int k = position_[i], b = group_[i];
      if (b == 0) {
        inequality_rows_.row(row).setZero();
        inequality_rows_(row, k) = sign;
      } else {
        inequality_rows_.row(row) =
            sign * (b == 1 ? z_of_[1] : SingletonRows()).row(k - offset_[b]);
      }
      bounds_[row] = sign * (bound - xp_[k]);
      row_weights_[row] = 1;
      ids_[row] = m_in + side * n + i;
      row_of_id_[ids_[row]] = row;
      ++row;
    }
  }
}

bool NullSpaceQp::Condense() { return MinimiseUntouched() && Cholesky(&schur_); }

bool NullSpaceQp::MinimiseUntouched() {
  // (without equalities Reduce made G = (H + Hᵀ)/2 whole: symmetric to the bit already)
  if (!NoEqualities()) {
    reduced_hessian_.triangularView<Eigen::StrictlyUpper>() = reduced_hessian_.transpose();
  }
  if (rows_reused_) {
    // the rows of the last solve, still whole in touched_rows_: every coordinate touched
    schur_.swap(reduced_hessian_);
    schur_gradient_.swap(reduced_gradient_);
    return true;
  }
  untouched_.clear();
  touched_.clear();
  for (int j = 0; j < free_; ++j)
    (inequality_rows_.col(j).isZero(0) ? untouched_ : touched_).push_back(j);
  rows_kept_ = NoEqualities() && untouched_.empty();
  if (untouched_.empty()) {
    // every coordinate touched: C_T = C, S = G (the buffers trade places, nothing is copied)
    touched_rows_.swap(inequality_rows_);
    schur_.swap(reduced_hessian_);
    schur_gradient_.swap(reduced_gradient_);
    return true;
  }
  touched_rows_ = inequality_rows_(Eigen::all, touched_);
  schur_ = reduced_hessian_(touched_, touched_);
  schur_gradient_ = reduced_gradient_(touched_);
  // K = L_U⁻¹G_UT, S = G_TT − KᵀK, a_S = a_T − Kᵀ L_U⁻¹a_U
  l_untouched_ = reduced_hessian_(untouched_, untouched_);
  if (!Cholesky(&l_untouched_)) return false;
  const auto L = l_untouched_.triangularView<Eigen::Lower>();
  k_a_ = reduced_gradient_(untouched_);
  L.solveInPlace(k_a_);
  coupling_ = reduced_hessian_(untouched_, touched_);
  if (touched_.empty()) return true;
  L.solveInPlace(coupling_);
  schur_.selfadjointView<Eigen::Lower>().rankUpdate(coupling_.transpose(), -1);
  schur_gradient_.noalias() -= coupling_.transpose() * k_a_;
  return true;
}

void NullSpaceQp::Expand(const VectorXd& z_touched, VectorXd* x) {
  // z_U = −L_U⁻ᵀ(L_U⁻¹a_U + K z_T), the minimiser over U given z_T
  z_full_.resize(free_);
  // entry by entry: an indexed view would copy the index vector
  for (size_t j = 0; j < touched_.size(); ++j) z_full_[touched_[j]] = z_touched[j];
  if (!untouched_.empty()) {
    if (!touched_.empty()) k_a_.noalias() += coupling_ * z_touched;
    l_untouched_.triangularView<Eigen::Lower>().transpose().solveInPlace(k_a_);
    for (size_t j = 0; j < untouched_.size(); ++j) z_full_[untouched_[j]] = -k_a_[j];
  }
  ExpandReduced(z_full_, x);
}

void NullSpaceQp::ExpandReduced(const VectorXd& z, VectorXd* x) {
  const int n = free_ + basic_ + singletons_;
  x_internal_.resize(n);
  x_internal_.head(free_) = z;
  x_internal_.segment(free_, basic_) = xp_.segment(free_, basic_);
  if (basic_ > 0) x_internal_.segment(free_, basic_).noalias() += z_of_[1] * z;
  // the singletons straight from their rows, given the others
  x_internal_.tail(singletons_) = t_;
  if (singletons_ > 0) {
    x_internal_.tail(singletons_).noalias() += t_free_ * z;
    if (basic_ > 0) {
      x_internal_.tail(singletons_).noalias() += t_basic_ * x_internal_.segment(free_, basic_);
    }
  }
  x->resize(n);
  for (int k = 0; k < n; ++k) (*x)[order_[k]] = x_internal_[k];
}

}  // namespace internal
}  // namespace hbal
