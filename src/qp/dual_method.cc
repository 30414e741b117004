#include "qp/dual_method.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Jacobi>

namespace hbal {
namespace internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// a row depends on the active ones when its part outside their span (in the metric of G⁻¹) is
// below this fraction of the whole
constexpr double kDependent = 1e-10;
// a multiplier direction entry counts as positive above this fraction of the largest
constexpr double kPositive = 1e-13;

}  // namespace

void DualMethod::Start(const MatrixXd& L, const VectorXd& a, const RowMatrix* C,
                       const VectorXd* d) {
  C_ = C;
  d_ = d;
  n_ = static_cast<int>(a.size());
  q_ = 0;
  // J = L⁻ᵀ, upper triangular: (L⁻¹)ᵀ, L⁻¹ by one blocked triangular solve
  J_.setIdentity(n_, n_);
  L.triangularView<Eigen::Lower>().solveInPlace(J_);
  J_.transposeInPlace();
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

bool DualMethod::SolveOnRows(const MatrixXd& L, const VectorXd& a, const RowMatrix* C,
                             const VectorXd* d, const std::vector<int>& rows, double tolerance,
                             Repair* repair) {
  Repair none;
  Repair& fix = repair ? *repair : none;
  fix = Repair();
  const int n = static_cast<int>(a.size()), q = static_cast<int>(rows.size());
  if (q > n) return false;
  const auto l = L.triangularView<Eigen::Lower>();
  // G z + a = C_Aᵀu and C_A z = d_A: with Y = L⁻¹C_Aᵀ and b = L⁻¹a, YᵀY u = d_A + Yᵀb and
  // z = L⁻ᵀ(Y u − b)
  // Y, its gram and u in the leading columns of n-wide buffers: the same storage whatever q
  // is, no allocation from one tick to the next
  if (y_.rows() != n || y_.cols() != n) y_.resize(n, n);
  if (gram_.rows() != n || gram_.cols() != n) gram_.resize(n, n);
  rows_u_.resize(n);
  auto y = y_.leftCols(q);
  auto r = rows_u_.head(q);
  for (int k = 0; k < q; ++k) y.col(k) = C->row(rows[k]).transpose();
  l.solveInPlace(y);
  w_ = a;
  l.solveInPlace(w_);
  gram_.topLeftCorner(q, q).noalias() = y.transpose() * y;
  for (int k = 0; k < q; ++k) r[k] = (*d)[rows[k]];
  r.noalias() += y.transpose() * w_;
  // independent rows: each keeps more than kDependent of its norm outside the rows before it
  // (a cholesky pivot of YᵀY is that distance), as Force asks
  for (int j = 0; j < q; ++j) {
    const double whole = gram_(j, j);
    for (int k = 0; k < j; ++k) gram_(j, j) -= gram_(j, k) * gram_(j, k);
    if (!(gram_(j, j) > kDependent * kDependent * whole)) return false;
    gram_(j, j) = std::sqrt(gram_(j, j));
    for (int i = j + 1; i < q; ++i) {
      for (int k = 0; k < j; ++k) gram_(i, j) -= gram_(i, k) * gram_(j, k);
      gram_(i, j) /= gram_(j, j);
    }
  }
  const auto g = gram_.topLeftCorner(q, q).triangularView<Eigen::Lower>();
  g.solveInPlace(r);
  g.transpose().solveInPlace(r);  // u
  for (int k = 0; k < q; ++k) {
    if (!(r[k] >= 0) && (fix.drop < 0 || r[k] < r[fix.drop])) fix.drop = k;
  }
  if (fix.drop >= 0) return false;
  step_ = -w_;
  step_.noalias() += y * r;
  l.transpose().solveInPlace(step_);  // z
  s_.noalias() = *C * step_;
  s_ -= *d;
  is_active_.assign(C->rows(), 0);
  for (int k : rows) is_active_[k] = 1;
  for (int j = 0; j < C->rows(); ++j) {
    if (!is_active_[j] && !(s_[j] >= -tolerance) && (fix.add < 0 || s_[j] < s_[fix.add])) {
      fix.add = j;
    }
  }
  if (fix.add >= 0) return false;
  // the method's state, as a run ending on these rows leaves it (but J and R, not made)
  C_ = C;
  d_ = d;
  n_ = n;
  q_ = q;
  z_ = step_;
  u_.resize(n);
  u_.head(q) = r;
  active_.assign(n, -1);
  std::copy(rows.begin(), rows.end(), active_.begin());
  return true;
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

}  // namespace internal
}  // namespace hbal
