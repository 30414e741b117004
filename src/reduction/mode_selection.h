// the modes of a reduced model: eigen-decomposition of Φ₀ (eq. 11) and the choice of k
// singular values (eqs. 12, 24-27).
#ifndef HBAL_REDUCTION_MODE_SELECTION_H_
#define HBAL_REDUCTION_MODE_SELECTION_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hbal {

enum class ModeSelection {
  kSmallestSigma,  // the paper's choice: k smallest non-zero σ, the largest inertias
  kLargestSigma,   // the standard truncation, for comparison
};

struct ModeBasis {
  Eigen::VectorXd singular_values;  // all n σ of Φ₀, descending (eq. 11)
  int rank = 0;                     // l, the number of non-zero σ
  std::vector<int> indices;         // kept σ as indices into singular_values, mode order
  Eigen::VectorXd Sigma;            // Σ̂ diagonal, k, mode 1 first
  Eigen::MatrixXd U;                // Û, n x k, orthonormal columns
};

// Φ₀ is symmetric psd, so its symmetric eigen-decomposition is its svd. σ counts as zero
// below rank_tolerance times the largest. each vector's sign makes its largest entry positive.
// throws Error when k is not in 1..l.
ModeBasis SelectModes(const Eigen::MatrixXd& phi0, int k, ModeSelection selection,
                      double rank_tolerance = 1e-9);

std::string ModeSelectionName(ModeSelection selection);

}  // namespace hbal

#endif  // HBAL_REDUCTION_MODE_SELECTION_H_
