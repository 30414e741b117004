// non-negative least squares: min |C x − d| subject to x ≥ 0 (lawson and hanson 1974, ch. 23).
#ifndef HBAL_MODEL_NNLS_H_
#define HBAL_MODEL_NNLS_H_

#include <Eigen/Core>

namespace hbal {

struct NnlsResult {
  Eigen::VectorXd x;
  double residual = 0;  // |C x − d|
  bool converged = false;
};

// the active-set method: columns enter the passive set by the largest gradient, each subproblem
// is an unconstrained least squares on the passive columns (column-pivoting qr)
NnlsResult SolveNnls(const Eigen::MatrixXd& C, const Eigen::VectorXd& d, int max_iterations = 0);

}  // namespace hbal

#endif  // HBAL_MODEL_NNLS_H_
