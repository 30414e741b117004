#include "control/active_set_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Jacobi>

#include "model/error.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// a column singleton's pivot must be at least this fraction of its row's largest |entry|
constexpr double kSingletonPivot = 1e-2;
// an lu row with no entry above this fraction of the largest |entry| is dependent
constexpr double kRank = 1e-12;
// an lu pivot from a variable free of inequalities and bounds is taken over a larger one in
// another column down to this fraction of it (it keeps the constrained variables free in z)
constexpr double kPreferred = 0.1;
// a block of H is factored to this rank: pivots below this fraction of the first are rounding
constexpr double kFlat = 1e-13;
// a row depends on the active ones when its part outside their span (in the metric of G⁻¹) is
// below this fraction of the whole
constexpr double kDependent = 1e-10;
// a multiplier direction entry counts as positive above this fraction of the largest
constexpr double kPositive = 1e-13;
// the reduced hessian is singular when a cholesky pivot² is below this of its largest diagonal
constexpr double kSingular = 1e-14;
// products loop over the left factor's nonzeros when at most this fraction of it is nonzero
constexpr double kSparse = 0.25;

// out += a b, over a's nonzeros when a is sparse (b's rows are contiguous)
void AddProduct(const MatrixXd& a, const RowMatrix& b, RowMatrix* out) {
  if (a.size() == 0 || b.cols() == 0) return;
  const Eigen::Index nonzeros = (a.array() != 0).count();
  if (nonzeros > kSparse * static_cast<double>(a.size())) {
    out->noalias() += a * b;
    return;
  }
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::Index r = 0; r < a.rows(); ++r) {
      if (a(r, c) != 0) out->row(r) += a(r, c) * b.row(c);
    }
  }
}

// P A Q = L U in place (row-major for contiguous rows), by gaussian elimination row by row
// with the largest |entry| of each row as its pivot, taken from a column not marked in avoid
// when one is at least kPreferred of that largest. a row left with no entry above kRank times
// the largest of A depends on the rows before it and is moved to the end. row_of[i] and
// column_of[k] are the row and column of A at position i and k; returns the rank.
int RowPivotingLu(RowMatrix* a, const std::vector<char>& avoid, std::vector<int>* row_of,
                  std::vector<int>* column_of) {
  RowMatrix& m = *a;
  const int cols = static_cast<int>(m.cols());
  int rows = static_cast<int>(m.rows());  // rows from here on are dependent
  row_of->resize(rows);
  column_of->resize(cols);
  for (int i = 0; i < rows; ++i) (*row_of)[i] = i;
  for (int k = 0; k < cols; ++k) (*column_of)[k] = k;
  const double floor = kRank * m.cwiseAbs().maxCoeff();
  int k = 0;
  while (k < rows && k < cols) {
    const double* row = m.row(k).data();
    double best = 0, preferred = 0;
    int best_col = k, preferred_col = -1;
    for (int c = k; c < cols; ++c) {
      const double value = std::abs(row[c]);
      if (value > best) {
        best = value;
        best_col = c;
      }
      if (!avoid[(*column_of)[c]] && value > preferred) {
        preferred = value;
        preferred_col = c;
      }
    }
    if (!(best > floor)) {
      --rows;
      if (k != rows) {
        m.row(k).swap(m.row(rows));
        std::swap((*row_of)[k], (*row_of)[rows]);
      }
      continue;
    }
    const int pivot_col =
        preferred_col >= 0 && preferred >= kPreferred * best ? preferred_col : best_col;
    if (pivot_col != k) {
      m.col(k).swap(m.col(pivot_col));
      std::swap((*column_of)[k], (*column_of)[pivot_col]);
    }
    const int right = cols - k - 1;
    for (int i = k + 1; i < rows; ++i) {
      const double l = m(i, k) / m(k, k);
      m(i, k) = l;
      if (l != 0) m.row(i).tail(right) -= l * m.row(k).tail(right);
    }
    ++k;
  }
  return k;
}

// G = L Lᵀ in place (the lower triangle of g is read and L written over it); false unless
// every pivot L_jj² is at least kSingular times the largest diagonal entry of G
bool Cholesky(MatrixXd* g) {
  MatrixXd& m = *g;
  const int n = static_cast<int>(m.rows());
  if (n == 0) return true;
  const double top = m.diagonal().maxCoeff();
  for (int j = 0; j < n; ++j) {
    if (j > 0) {
      m.col(j).tail(n - j).noalias() -= m.bottomLeftCorner(n - j, j) * m.row(j).head(j).transpose();
    }
    const double pivot = m(j, j);
    if (!(pivot >= kSingular * top) || !(top > 0)) return false;
    const double l = std::sqrt(pivot);
    m(j, j) = l;
    m.col(j).tail(n - j - 1) /= l;
  }
  return true;
}

// h ≈ WᵀW for a symmetric positive semidefinite h, W the first *rank rows of w, by cholesky
// with diagonal pivoting that stops when the largest diagonal left is at most kFlat of the
// first (what is left is rounding); false when h is not semidefinite (a diagonal left below
// −kFlat of it)
bool SemidefiniteFactor(const MatrixXd& h, VectorXd* diagonal, RowMatrix* w, int* rank_out) {
  const int n = static_cast<int>(h.rows());
  VectorXd& left = *diagonal;
  left = h.diagonal();
  w->setZero(n, n);
  const double top = n > 0 ? left.maxCoeff() : 0;
  int rank = 0;
  while (rank < n) {
    Eigen::Index p;
    const double pivot = left.maxCoeff(&p);
    if (!(pivot > kFlat * top)) break;
    // row rank of W: (h_p − Σ W_lp W_l) / √pivot over the rows l before it
    auto row = w->row(rank);
    row = h.row(p);
    if (rank > 0) row.noalias() -= w->col(p).head(rank).transpose() * w->topRows(rank);
    row /= std::sqrt(pivot);
    left -= row.transpose().cwiseAbs2();
    left[p] = 0;
    ++rank;
  }
  *rank_out = rank;
  return n == 0 || left.minCoeff() >= -kFlat * std::max(top, 0.0);
}

// the dual method on  min ½zᵀGz + aᵀz  s.t.  c_jᵀz ≥ d_j,  c_j the rows of C. it keeps
// J = L⁻ᵀQ and upper triangular R with JᵀN = [R; 0], N the active rows as columns, so that the
// first q columns of J span G⁻¹ times their range and the others the directions that keep them.
class DualMethod {
 public:
  enum class Result { kOptimal, kInfeasible, kIterationLimit };

  // G = L Lᵀ; C and d must outlive the solve
  void Start(const MatrixXd& L, const VectorXd& a, const RowMatrix* C, const VectorXd* d);
  // puts row j in the active set without a step; false when it depends on the active rows
  bool Force(int j);
  // z and the multipliers of the minimiser on the active set, after dropping the row of most
  // negative multiplier until there is none
  void Settle(const VectorXd& a);
  // steps until no row is short by more than tolerance
  Result Run(const VectorXd& weight, double tolerance, int max_iterations, int* iterations);

  const VectorXd& z() const { return z_; }
  int active_count() const { return q_; }
  int active(int k) const { return active_[k]; }
  double multiplier(int k) const { return u_[k]; }

 private:
  // with w_ = Jᵀc_p: rotates J so that c_p joins the span of its first q columns
  void Add(int p, double multiplier);
  void Drop(int k);

  const RowMatrix* C_ = nullptr;
  const VectorXd* d_ = nullptr;
  int n_ = 0, q_ = 0;
  MatrixXd J_, R_;
  VectorXd z_, u_, w_, r_, step_, s_;
  std::vector<int> active_;
  std::vector<char> is_active_;
};

void DualMethod::Start(const MatrixXd& L, const VectorXd& a, const RowMatrix* C,
                       const VectorXd* d) {
  C_ = C;
  d_ = d;
  n_ = static_cast<int>(a.size());
  q_ = 0;
  // J = L⁻ᵀ, upper triangular: column j solves Lᵀx = e_j
  J_.setZero(n_, n_);
  for (int j = 0; j < n_; ++j) {
    J_(j, j) = 1 / L(j, j);
    for (int i = j - 1; i >= 0; --i) {
      J_(i, j) = -L.col(i).segment(i + 1, j - i).dot(J_.col(j).segment(i + 1, j - i)) / L(i, i);
    }
  }
  R_.resize(n_, n_);
  u_.resize(n_);
  r_.resize(n_);
  step_.resize(n_);
  s_.resize(C->rows());
  active_.assign(n_, -1);
  is_active_.assign(C->rows(), 0);
  w_.noalias() = J_.transpose() * a;
  z_.noalias() = -J_ * w_;  // the unconstrained minimiser −G⁻¹a
}

void DualMethod::Add(int p, double multiplier) {
  for (int i = n_ - 1; i > q_; --i) {
    const double b = w_[i];
    if (b == 0) continue;
    const double a = w_[i - 1];
    const double h = std::sqrt(a * a + b * b);
    w_[i - 1] = h;
    w_[i] = 0;
    // columns (i−1, i) <- (c J_{i−1} + s J_i, c J_i − s J_{i−1})
    J_.applyOnTheRight(i - 1, i, Eigen::JacobiRotation<double>(a / h, -b / h));
  }
  R_.col(q_).head(q_ + 1) = w_.head(q_ + 1);
  active_[q_] = p;
  u_[q_] = multiplier;
  is_active_[p] = 1;
  ++q_;
}

void DualMethod::Drop(int k) {
  is_active_[active_[k]] = 0;
  for (int i = k; i + 1 < q_; ++i) {
    R_.col(i).head(i + 2) = R_.col(i + 1).head(i + 2);
    active_[i] = active_[i + 1];
    u_[i] = u_[i + 1];
  }
  --q_;
  // R is upper hessenberg from column k on: rotate the subdiagonal away
  for (int i = k; i < q_; ++i) {
    const double a = R_(i, i), b = R_(i + 1, i);
    if (b == 0) continue;
    const double h = std::sqrt(a * a + b * b);
    const Eigen::JacobiRotation<double> rows(a / h, b / h);
    R_(i, i) = h;
    R_(i + 1, i) = 0;
    if (i + 1 < q_) R_.block(i, i + 1, 2, q_ - i - 1).applyOnTheLeft(0, 1, rows);
    J_.applyOnTheRight(i, i + 1, Eigen::JacobiRotation<double>(a / h, -b / h));
  }
}

bool DualMethod::Force(int j) {
  if (is_active_[j] || q_ >= n_) return false;
  w_.noalias() = J_.transpose() * C_->row(j).transpose();
  const double outside = w_.tail(n_ - q_).squaredNorm();
  if (!(outside > kDependent * kDependent * w_.squaredNorm())) return false;
  Add(j, 0);
  return true;
}

void DualMethod::Settle(const VectorXd& a) {
  while (true) {
    // z = J₁R⁻ᵀd_A − J₂J₂ᵀa and u = R⁻¹(R⁻ᵀd_A + J₁ᵀa), from Gz + a = N u and Nᵀz = d_A
    const int q = q_, free = n_ - q_;
    for (int k = 0; k < q; ++k) r_[k] = (*d_)[active_[k]];
    const auto R = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
    R.transpose().solveInPlace(r_.head(q));
    w_.noalias() = J_.transpose() * a;
    z_.noalias() = J_.leftCols(q) * r_.head(q);
    z_.noalias() -= J_.rightCols(free) * w_.tail(free);
    u_.head(q) = r_.head(q) + w_.head(q);
    R.solveInPlace(u_.head(q));
    int worst = -1;
    for (int k = 0; k < q; ++k) {
      if (u_[k] < 0 && (worst < 0 || u_[k] < u_[worst])) worst = k;
    }
    if (worst < 0) return;
    Drop(worst);
  }
}

DualMethod::Result DualMethod::Run(const VectorXd& weight, double tolerance, int max_iterations,
                                   int* iterations) {
  const RowMatrix& C = *C_;
  const VectorXd& d = *d_;
  const int m = static_cast<int>(C.rows());
  while (true) {
    // the most violated row, by its shortfall over its norm
    s_.noalias() = C * z_;
    s_ -= d;
    int p = -1;
    double worst = 0;
    for (int j = 0; j < m; ++j) {
      if (is_active_[j] || s_[j] >= -tolerance) continue;
      const double score = -s_[j] * weight[j];
      if (score > worst) {
        worst = score;
        p = j;
      }
    }
    if (p < 0) return Result::kOptimal;

    // steps until row p is active: full when it can be reached, partial when an active
    // multiplier reaches 0 first (that row is dropped and p tried again)
    double slack = s_[p], multiplier = 0;
    while (true) {
      if (*iterations >= max_iterations) return Result::kIterationLimit;
      ++*iterations;
      const int q = q_, free = n_ - q_;
      w_.noalias() = J_.transpose() * C.row(p).transpose();
      const double outside = w_.tail(free).squaredNorm();
      const bool dependent = !(outside > kDependent * kDependent * w_.squaredNorm());
      // r = R⁻¹J₁ᵀc_p: how the active multipliers fall as p's rises
      r_.head(q) = w_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      const double floor = q > 0 ? kPositive * r_.head(q).cwiseAbs().maxCoeff() : 0;
      double partial = kInf;
      int leaving = -1;
      for (int k = 0; k < q; ++k) {
        if (r_[k] > floor && u_[k] / r_[k] < partial) {
          partial = u_[k] / r_[k];
          leaving = k;
        }
      }
      const double full = dependent ? kInf : std::max(0.0, -slack / outside);
      const double t = std::min(partial, full);
      // no step raises the dual: p cannot be met with the active rows
      if (t == kInf) return Result::kInfeasible;
      for (int k = 0; k < q; ++k) u_[k] = std::max(0.0, u_[k] - t * r_[k]);
      multiplier += t;
      if (!dependent) {
        step_.head(n_).noalias() = J_.rightCols(free) * w_.tail(free);
        z_ += t * step_;
      }
      if (full <= partial) {
        Add(p, multiplier);
        break;
      }
      u_[leaving] = 0;
      Drop(leaving);
      slack = C.row(p).dot(z_) - d[p];
    }
  }
}

}  // namespace

struct ActiveSetQpSolver::Workspace {
  // the equalities eliminated: x = x_p + Z z with the variables in the internal order
  // [free F; lu basic B; singleton E] and Z = [I; Z_B; Z_E]
  bool Eliminate(const QuadraticProgram& qp, double tolerance);
  // the reduced problem: G = ZᵀHZ (lower triangle), a = Zᵀ(Hx_p + g), rows C z ≥ d with ids
  void Reduce(const QuadraticProgram& qp);
  // the coordinates of z that no row touches (U) minimised out: over the others (T), the
  // schur complement S = G_TT − G_TU G_UU⁻¹ G_UT, a_S, rows C_T; false unless G_UU is definite
  bool Condense();
  // z from z_T, then x, in the variables' own order
  void Expand(const VectorXd& z_touched, VectorXd* x);
  // x from z
  void ExpandReduced(const VectorXd& z, VectorXd* x);

  // G += Z_xᵀ H_xx Z_x for group x ≥ 1, through H_xx = WᵀW
  void AddCongruence(int x);
  // Z_E = T_F + T_B Z_B, made only when something needs it
  const RowMatrix& SingletonRows();
  void AddInequalities(const QuadraticProgram& qp);

  int free = 0, basic = 0, singletons = 0;
  int size[3] = {0, 0, 0}, offset[3] = {0, 0, 0};
  std::vector<int> order;          // internal position -> variable
  std::vector<int> position;       // variable -> internal position
  std::vector<int> group;          // variable -> 0 (F), 1 (B) or 2 (E)
  std::vector<int> singleton_row;  // variable -> the A_eq row it is solved from (−1: none)
  std::vector<char> row_taken;
  std::vector<char> constrained;  // variable -> in some A_in row or finitely bounded
  std::vector<int> rows_left, columns_left, singles, row_of, column_of;
  std::vector<char> avoid;
  std::vector<int> block_index[3];  // variables of F, B and E
  VectorXd row_max, xp, x_int, x_full, scratch;
  RowMatrix rest;            // A_eq(rows left, columns left), then its lu
  RowMatrix z_of[3];         // Z_B and Z_E (z_of[0] unused: Z_F = I)
  MatrixXd t_free, t_basic;  // x_E = t + T_F x_F + T_B x_B
  VectorXd t;

  MatrixXd h_block[3][3];  // (H + Hᵀ)/2 by groups, x ≤ y
  VectorXd h_diagonal[3];  // H_xx when nothing is off its diagonal (h_block[x][x] unused)
  bool nonzero[3][3] = {};
  bool diagonal[3] = {};
  bool have_z_single = false;
  VectorXd left;
  RowMatrix factor, wz, wt, hz;
  MatrixXd G, cross;
  VectorXd a, y[3];
  RowMatrix C;
  VectorXd d, weight;
  std::vector<int> untouched, touched;
  MatrixXd l_untouched, coupling, S;  // L_U, K = L_U⁻¹G_UT, S
  VectorXd k_a, a_s, z_full;
  RowMatrix c_touched;
  std::vector<int> ids;        // row of C -> constraint id (see active_set())
  std::vector<int> row_of_id;  // constraint id -> row of C (−1: absent)
  DualMethod dual;
  std::vector<int> warm_ids;
};

bool ActiveSetQpSolver::Workspace::Eliminate(const QuadraticProgram& qp, double tolerance) {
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

const RowMatrix& ActiveSetQpSolver::Workspace::SingletonRows() {
  if (!have_z_single) {
    z_of[2] = t_free;
    if (basic > 0 && singletons > 0) AddProduct(t_basic, z_of[1], &z_of[2]);
    have_z_single = true;
  }
  return z_of[2];
}

void ActiveSetQpSolver::Workspace::AddCongruence(int x) {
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

void ActiveSetQpSolver::Workspace::Reduce(const QuadraticProgram& qp) {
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

void ActiveSetQpSolver::Workspace::AddInequalities(const QuadraticProgram& qp) {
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

bool ActiveSetQpSolver::Workspace::Condense() {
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

void ActiveSetQpSolver::Workspace::Expand(const VectorXd& z_touched, VectorXd* x) {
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

void ActiveSetQpSolver::Workspace::ExpandReduced(const VectorXd& z, VectorXd* x) {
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

ActiveSetQpSolver::ActiveSetQpSolver(ActiveSetQpOptions options)
    : options_(options), work_(new Workspace) {}

ActiveSetQpSolver::~ActiveSetQpSolver() = default;

QpSolution ActiveSetQpSolver::Solve(const QuadraticProgram& qp) {
  ValidateQuadraticProgram(qp);
  Workspace& w = *work_;
  const int n = qp.variables();
  const bool warm = options_.warm_start && previous_variables_ == n &&
                    previous_equalities_ == qp.A_eq.rows() &&
                    previous_inequalities_ == qp.A_in.rows();
  w.warm_ids.assign(active_set_.begin(), active_set_.end());
  previous_variables_ = previous_equalities_ = previous_inequalities_ = -1;
  active_set_.clear();
  inequality_multipliers_.resize(0);
  lower_multipliers_.resize(0);
  upper_multipliers_.resize(0);

  QpSolution solution;
  for (int i = 0; i < n; ++i) {
    if (qp.lower[i] > qp.upper[i] || qp.lower[i] == kInf || qp.upper[i] == -kInf) {
      solution.status = QpStatus::kInfeasible;
      return solution;
    }
  }
  const double tolerance = options_.feasibility_tolerance * (1 + qp.RightHandSideScale());
  if (!w.Eliminate(qp, tolerance)) {
    solution.status = QpStatus::kInfeasible;
    return solution;
  }
  w.Reduce(qp);

  // the reduced hessian must be positive definite, with no pivot lost to rounding
  if (!w.Condense() || !Cholesky(&w.S)) return solution;
  w.dual.Start(w.S, w.a_s, &w.c_touched, &w.d);
  if (warm) {
    for (int id : w.warm_ids) {
      if (id >= 0 && id < static_cast<int>(w.row_of_id.size()) && w.row_of_id[id] >= 0) {
        w.dual.Force(w.row_of_id[id]);
      }
    }
    w.dual.Settle(w.a_s);
  }
  const DualMethod::Result result =
      w.dual.Run(w.weight, 0.5 * tolerance, options_.max_iterations, &solution.iterations);
  if (result == DualMethod::Result::kInfeasible) {
    solution.status = QpStatus::kInfeasible;
    return solution;
  }
  if (result != DualMethod::Result::kOptimal) return solution;

  w.Expand(w.dual.z(), &solution.x);
  solution.objective = qp.Objective(solution.x);
  if (!solution.x.allFinite() || !(qp.Violation(solution.x) <= tolerance)) return solution;
  solution.status = QpStatus::kSolved;

  const int m_in = static_cast<int>(qp.A_in.rows());
  inequality_multipliers_.setZero(m_in);
  lower_multipliers_.setZero(n);
  upper_multipliers_.setZero(n);
  for (int k = 0; k < w.dual.active_count(); ++k) {
    const int id = w.ids[w.dual.active(k)];
    const double u = w.dual.multiplier(k);
    if (id < m_in) {
      inequality_multipliers_[id] = u;
    } else if (id < m_in + n) {
      lower_multipliers_[id - m_in] = u;
    } else {
      upper_multipliers_[id - m_in - n] = u;
    }
    active_set_.push_back(id);
  }
  previous_variables_ = n;
  previous_equalities_ = qp.A_eq.rows();
  previous_inequalities_ = m_in;
  return solution;
}

}  // namespace hbal
