#include "model/nnls.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/QR>

namespace hbal {
namespace {

// least squares on the passive columns, zero elsewhere
Eigen::VectorXd PassiveSolve(const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                             const std::vector<bool>& passive) {
  std::vector<int> columns;
  for (int j = 0; j < static_cast<int>(passive.size()); ++j) {
    if (passive[j]) columns.push_back(j);
  }
  Eigen::MatrixXd sub(C.rows(), columns.size());
  for (size_t i = 0; i < columns.size(); ++i) sub.col(i) = C.col(columns[i]);
  Eigen::VectorXd z_sub = sub.colPivHouseholderQr().solve(d);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(C.cols());
  for (size_t i = 0; i < columns.size(); ++i) z[columns[i]] = z_sub[i];
  return z;
}

}  // namespace

NnlsResult SolveNnls(const Eigen::MatrixXd& C, const Eigen::VectorXd& d, int max_iterations) {
  const int n = static_cast<int>(C.cols());
  if (max_iterations <= 0) max_iterations = 3 * n + 10;
  const double tolerance = 10 * std::numeric_limits<double>::epsilon() * C.norm() *
                           std::max(1.0, d.norm());
  NnlsResult result;
  result.x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(n, false);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    // the column whose gradient of −½|Cx − d|² is largest among the active ones
    const Eigen::VectorXd w = C.transpose() * (d - C * result.x);
    int best = -1;
    for (int j = 0; j < n; ++j) {
      if (!passive[j] && w[j] > tolerance && (best < 0 || w[j] > w[best])) best = j;
    }
    if (best < 0) {
      result.converged = true;
      break;
    }
    passive[best] = true;
    Eigen::VectorXd z = PassiveSolve(C, d, passive);
    // step back until the passive set is feasible
    for (int inner = 0; inner < n; ++inner) {
      double alpha = 1;
      bool negative = false;
      for (int j = 0; j < n; ++j) {
        if (passive[j] && z[j] <= 0) {
          negative = true;
          alpha = std::min(alpha, result.x[j] / (result.x[j] - z[j]));
        }
      }
      if (!negative) break;
      result.x += alpha * (z - result.x);
      for (int j = 0; j < n; ++j) {
        if (passive[j] && result.x[j] <= tolerance) {
          passive[j] = false;
          result.x[j] = 0;
        }
      }
      z = PassiveSolve(C, d, passive);
    }
    result.x = z;
  }
  result.residual = (C * result.x - d).norm();
  return result;
}

}  // namespace hbal
