#include "qp/qp_linear_algebra.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace hbal {
namespace internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// an lu row with no entry above this fraction of the largest |entry| is dependent
constexpr double kRank = 1e-12;
// an lu pivot from a variable free of inequalities and bounds is taken over a larger one in
// another column down to this fraction of it (it keeps the constrained variables free in z)
constexpr double kPreferred = 0.1;
// a semidefinite matrix is factored to this rank: pivots below this fraction of the first are
// rounding
constexpr double kFlat = 1e-13;
// a matrix is singular when a cholesky pivot² is below this of its largest diagonal
constexpr double kSingular = 1e-14;
// products loop over the left factor's nonzeros when at most this fraction of it is nonzero
constexpr double kSparse = 0.25;

}  // namespace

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

}  // namespace internal
}  // namespace hbal
