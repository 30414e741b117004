#include "control/null_space_qp.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "control/qp.h"
#include "control/qp_linear_algebra.h"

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
  constrained.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    constrained[v] = std::isfinite(qp.lower[v]) || std::isfinite(qp.upper[v]) ||
                     (qp.A_in.rows() > 0 && !qp.A_in.col(v).isZero(0));
  }
  // column singletons take their rows, in column order
  singleton_row.assign(n, -1);
  row_taken.assign(m, 0);
  if (m > 0) {
    row_max.setZero(m);
    for (int c = 0; c < n; ++c) row_max = row_max.cwiseMax(A.col(c).cwiseAbs());
    for (int c = 0; c < n; ++c) {
      int count = 0, row = -1;
      const double* column = A.col(c).data();
      for (int r = 0; r < m && count < 2; ++r) {
        if (column[r] != 0) {
          ++count;
          row = r;
        }
      }
      if (count == 1 && !row_taken[row] &&
          std::abs(column[row]) >= kSingletonPivot * row_max[row]) {
        singleton_row[c] = row;
        row_taken[row] = 1;
      }
    }
  }
  columns_left.clear();
  singles.clear();
  for (int c = 0; c < n; ++c) (singleton_row[c] < 0 ? columns_left : singles).push_back(c);
  rows_left.clear();
  for (int r = 0; r < m; ++r) {
    if (!row_taken[r]) rows_left.push_back(r);
  }
  const int nv = static_cast<int>(columns_left.size());
  singletons = static_cast<int>(singles.size());

  // the rows left: P A Q = L U, kernel Q [−U₁₁⁻¹U₁₂; I], x_p = Q [U₁₁⁻¹L₁₁⁻¹(P b)₁; 0]
  order.clear();
  basic = 0;
  RowMatrix& z_basic = z_of[1];
  if (!rows_left.empty() && nv > 0) {
    rest = A(rows_left, columns_left);
    avoid.resize(nv);
    for (int k = 0; k < nv; ++k) avoid[k] = constrained[columns_left[k]];
    basic = RowPivotingLu(&rest, avoid, &row_of, &column_of);
    for (int k = basic; k < nv; ++k) order.push_back(columns_left[column_of[k]]);
    for (int k = 0; k < basic; ++k) order.push_back(columns_left[column_of[k]]);
    const auto U11 = rest.topLeftCorner(basic, basic).triangularView<Eigen::Upper>();
    z_basic = -rest.block(0, basic, basic, nv - basic);
    U11.solveInPlace(z_basic);
    scratch.resize(basic);
    for (int i = 0; i < basic; ++i) scratch[i] = qp.b_eq[rows_left[row_of[i]]];
    rest.topLeftCorner(basic, basic).triangularView<Eigen::UnitLower>().solveInPlace(scratch);
    U11.solveInPlace(scratch);
  } else {
    order = columns_left;
    z_basic.resize(0, nv);
    scratch.resize(0);
  }
  free = nv - basic;
  order.insert(order.end(), singles.begin(), singles.end());
  size[0] = free;
  size[1] = basic;
  size[2] = singletons;
  offset[0] = 0;
  offset[1] = free;
  offset[2] = free + basic;
  position.resize(n);
  group.resize(n);
  for (int b = 0; b < 3; ++b) block_index[b].clear();
  for (int k = 0; k < n; ++k) {
    const int b = k < free ? 0 : k < free + basic ? 1 : 2;
    position[order[k]] = k;
    group[order[k]] = b;
    block_index[b].push_back(order[k]);
  }

  // every singleton from its row: x_E = t + T_F x_F + T_B x_B
  t_free.resize(singletons, free);
  t_basic.resize(singletons, basic);
  t.resize(singletons);
  for (int e = 0; e < singletons; ++e) {
    const int j = singles[e], r = singleton_row[j];
    const double pivot = A(r, j);
    t[e] = qp.b_eq[r] / pivot;
    for (int k = 0; k < free; ++k) t_free(e, k) = -A(r, order[k]) / pivot;
    for (int k = 0; k < basic; ++k) t_basic(e, k) = -A(r, order[free + k]) / pivot;
  }
  have_z_single = false;
  xp.setZero(n);
  xp.segment(free, basic) = scratch;
  xp.tail(singletons) = t;
  if (basic > 0 && singletons > 0) xp.tail(singletons).noalias() += t_basic * scratch;

  // inconsistent equalities: x_p misses them
  if (m == 0) return true;
  scratch.setZero(free);
  ExpandReduced(scratch, &x_full);
  return (A * x_full - qp.b_eq).cwiseAbs().maxCoeff() <= tolerance;
}

const RowMatrix& NullSpaceQp::SingletonRows() {
  if (!have_z_single) {
    z_of[2] = t_free;
    if (basic > 0 && singletons > 0) AddProduct(t_basic, z_of[1], &z_of[2]);
    have_z_single = true;
  }
  return z_of[2];
}

void NullSpaceQp::AddCongruence(int x) {
  int rank = 0;
  if (diagonal[x] && h_diagonal[x].minCoeff() >= 0) {
    wz = h_diagonal[x].cwiseSqrt().asDiagonal() * (x == 1 ? z_of[1] : SingletonRows());
  } else if (diagonal[x]) {
    // not semidefinite: the plain congruence (the cholesky of G will tell)
    const RowMatrix& z = x == 1 ? z_of[1] : SingletonRows();
    hz = h_diagonal[x].asDiagonal() * z;
    G.noalias() += z.transpose() * hz;
    return;
  } else if (SemidefiniteFactor(h_block[x][x], &left, &factor, &rank)) {
    // W Z_E = W T_F + (W T_B) Z_B saves forming Z_E when W has few rows
    const auto W = factor.topRows(rank);
    if (x == 1 || have_z_single) {
      wz.noalias() = W * z_of[x];
    } else {
      wz.noalias() = W * t_free;
      if (basic > 0) {
        wt.noalias() = W * t_basic;
        wz.noalias() += wt * z_of[1];
      }
    }
  } else {
    // not semidefinite: the plain congruence (the cholesky of G will tell)
    const RowMatrix& z = x == 1 ? z_of[1] : SingletonRows();
    hz.noalias() = h_block[x][x] * z;
    G.noalias() += z.transpose() * hz;
    return;
  }
  G.selfadjointView<Eigen::Lower>().rankUpdate(wz.transpose());
}

void NullSpaceQp::Reduce(const QuadraticProgram& qp) {
  const int n = qp.variables();
  // which blocks of H are nonzero (and which diagonal blocks are diagonal), then those blocks
  // of (H + Hᵀ)/2; a column with nothing off its diagonal needs no entry by entry look
  for (auto& row : nonzero) std::fill(row, row + 3, false);
  std::fill(diagonal, diagonal + 3, true);
  for (int j = 0; j < n; ++j) {
    const auto column = qp.H.col(j);
    const int gj = group[j];
    const double off = std::max(j > 0 ? column.head(j).cwiseAbs().maxCoeff() : 0.0,
                                j + 1 < n ? column.tail(n - j - 1).cwiseAbs().maxCoeff() : 0.0);
    if (off == 0) {
      if (column[j] != 0) nonzero[gj][gj] = true;
      continue;
    }
    for (int i = 0; i < n; ++i) {
      if (column[i] == 0) continue;
      const int gi = group[i];
      nonzero[gi][gj] = nonzero[gj][gi] = true;
      if (gi == gj && i != j) diagonal[gj] = false;
    }
  }
  for (int x = 0; x < 3; ++x) {
    for (int y = x; y < 3; ++y) {
      if (size[x] == 0 || size[y] == 0) nonzero[x][y] = nonzero[y][x] = false;
      if (!nonzero[x][y]) continue;
      if (x == y && diagonal[x]) {
        h_diagonal[x] = qp.H.diagonal()(block_index[x]);
        continue;
      }
      MatrixXd& h = h_block[x][y];
      h.resize(size[x], size[y]);
      for (int c = 0; c < size[y]; ++c) {
        const int vc = block_index[y][c];
        for (int r = 0; r < size[x]; ++r) {
          const int vr = block_index[x][r];
          h(r, c) = 0.5 * (qp.H(vr, vc) + qp.H(vc, vr));
        }
      }
    }
  }

  // G = Σ_x Z_xᵀ H_xx Z_x + Σ_{x<y} (Z_xᵀ H_xy Z_y + its transpose), Z_F = I; lower triangle
  G.setZero(free, free);
  if (nonzero[0][0] && diagonal[0]) G.diagonal() = h_diagonal[0];
  if (nonzero[0][0] && !diagonal[0]) G = h_block[0][0];
  for (int x = 1; x < 3; ++x) {
    if (nonzero[x][x]) AddCongruence(x);
  }
  for (int x = 0; x < 3; ++x) {
    for (int y = x + 1; y < 3; ++y) {
      if (!nonzero[x][y]) continue;
      hz.setZero(size[x], free);
      AddProduct(h_block[x][y], y == 1 ? z_of[1] : SingletonRows(), &hz);
      if (x == 0) {
        cross = hz;
      } else {
        cross.noalias() = z_of[1].transpose() * hz;  // x = 1 < y
      }
      G += cross + cross.transpose();
    }
  }
  // a = Σ_x Z_xᵀ y_x with y_x = g_x + Σ_y H_xy x_p,y (x_p is zero on F)
  for (int x = 0; x < 3; ++x) {
    y[x] = qp.g(block_index[x]);
    for (int b = 1; b < 3; ++b) {
      if (!nonzero[x][b]) continue;
      const auto xp_b = xp.segment(offset[b], size[b]);
      if (x == b && diagonal[b]) {
        y[x] += h_diagonal[b].cwiseProduct(xp_b);
      } else if (x <= b) {
        y[x].noalias() += h_block[x][b] * xp_b;
      } else {
        y[x].noalias() += h_block[b][x].transpose() * xp_b;
      }
    }
  }
  // Z_Eᵀy_E = T_Fᵀy_E + Z_Bᵀ(T_Bᵀy_E)
  a = y[0];
  if (singletons > 0) {
    a.noalias() += t_free.transpose() * y[2];
    if (basic > 0) y[1].noalias() += t_basic.transpose() * y[2];
  }
  if (basic > 0) a.noalias() += z_of[1].transpose() * y[1];
  AddInequalities(qp);
}

void NullSpaceQp::AddInequalities(const QuadraticProgram& qp) {
  const int n = qp.variables();
  const int m_in = static_cast<int>(qp.A_in.rows());
  int rows = m_in;
  for (int i = 0; i < n; ++i) rows += std::isfinite(qp.lower[i]) + std::isfinite(qp.upper[i]);
  C.resize(rows, free);
  d.resize(rows);
  weight.resize(rows);
  ids.resize(rows);
  row_of_id.assign(m_in + 2 * n, -1);

  // A_in Z ≥ b_in − A_in x_p, over the nonzeros of A_in
  if (m_in > 0) {
    auto top = C.topRows(m_in);
    top.setZero();
    d.head(m_in) = qp.b_in;
    for (int v = 0; v < n; ++v) {
      const int k = position[v], b = group[v];
      const double* column = qp.A_in.col(v).data();
      for (int j = 0; j < m_in; ++j) {
        const double value = column[j];
        if (value == 0) continue;
        if (b == 0) {
          top(j, k) += value;
        } else {
          top.row(j) += value * (b == 1 ? z_of[1] : SingletonRows()).row(k - offset[b]);
          d[j] -= value * xp[k];
        }
      }
    }
    weight.head(m_in) = qp.A_in.rowwise().norm();
    for (int j = 0; j < m_in; ++j) {
      weight[j] = weight[j] > 0 ? 1 / weight[j] : 1;
      ids[j] = row_of_id[j] = j;
    }
  }
  // Z_i ≥ l_i − x_p,i and −Z_i ≥ x_p,i − u_i
  int row = m_in;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1 : -1;
    for (int i = 0; i < n; ++i) {
      const double bound = side == 0 ? qp.lower[i] : qp.upper[i];
      if (!std::isfinite(bound)) continue;
      const int k = position[i], b = group[i];
      if (b == 0) {
        C.row(row).setZero();
        C(row, k) = sign;
      } else {
        C.row(row) = sign * (b == 1 ? z_of[1] : SingletonRows()).row(k - offset[b]);
      }
      d[row] = sign * (bound - xp[k]);
      weight[row] = 1;
      ids[row] = m_in + side * n + i;
      row_of_id[ids[row]] = row;
      ++row;
    }
  }
}

bool NullSpaceQp::Condense() {
  untouched.clear();
  touched.clear();
  for (int j = 0; j < free; ++j) (C.col(j).isZero(0) ? untouched : touched).push_back(j);
  c_touched = C(Eigen::all, touched);
  G.triangularView<Eigen::StrictlyUpper>() = G.transpose();
  S = G(touched, touched);
  a_s = a(touched);
  if (untouched.empty()) return true;
  // K = L_U⁻¹G_UT, S = G_TT − KᵀK, a_S = a_T − Kᵀ L_U⁻¹a_U
  l_untouched = G(untouched, untouched);
  if (!Cholesky(&l_untouched)) return false;
  const auto L = l_untouched.triangularView<Eigen::Lower>();
  k_a = a(untouched);
  L.solveInPlace(k_a);
  coupling = G(untouched, touched);
  if (touched.empty()) return true;
  L.solveInPlace(coupling);
  S.selfadjointView<Eigen::Lower>().rankUpdate(coupling.transpose(), -1);
  a_s.noalias() -= coupling.transpose() * k_a;
  return true;
}

void NullSpaceQp::Expand(const VectorXd& z_touched, VectorXd* x) {
  // z_U = −L_U⁻ᵀ(L_U⁻¹a_U + K z_T), the minimiser over U given z_T
  z_full.resize(free);
  z_full(touched) = z_touched;
  if (!untouched.empty()) {
    if (!touched.empty()) k_a.noalias() += coupling * z_touched;
    l_untouched.triangularView<Eigen::Lower>().transpose().solveInPlace(k_a);
    z_full(untouched) = -k_a;
  }
  ExpandReduced(z_full, x);
}

void NullSpaceQp::ExpandReduced(const VectorXd& z, VectorXd* x) {
  const int n = free + basic + singletons;
  x_int.resize(n);
  x_int.head(free) = z;
  x_int.segment(free, basic) = xp.segment(free, basic);
  if (basic > 0) x_int.segment(free, basic).noalias() += z_of[1] * z;
  // the singletons straight from their rows, given the others
  x_int.tail(singletons) = t;
  if (singletons > 0) {
    x_int.tail(singletons).noalias() += t_free * z;
    if (basic > 0) x_int.tail(singletons).noalias() += t_basic * x_int.segment(free, basic);
  }
  x->resize(n);
  for (int k = 0; k < n; ++k) (*x)[order[k]] = x_int[k];
}

}  // namespace internal
}  // namespace hbal
