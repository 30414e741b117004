#include "reduction/mode_selection.h"

#include <string>

#include <Eigen/Eigenvalues>

#include "model/util/error.h"

namespace hbal {

std::string ModeSelectionName(ModeSelection selection) {
  return selection == ModeSelection::kSmallestSigma ? "smallest" : "largest";
}

ModeBasis SelectModes(const Eigen::MatrixXd& phi0, int k, ModeSelection selection,
                      double rank_tolerance) {
  const int n = static_cast<int>(phi0.rows());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(phi0);
  if (eigen.info() != Eigen::Success) throw Error("reduction: eigen-decomposition of Φ₀ failed");
  // eigen sorts ascending; eq. (11) wants descending
  ModeBasis basis;
  basis.singular_values = eigen.eigenvalues().reverse().cwiseMax(0.0);
  Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
  double largest = basis.singular_values[0];
  basis.rank = 0;
  while (basis.rank < n && basis.singular_values[basis.rank] > rank_tolerance * largest) {
    ++basis.rank;
  }
  if (k < 1 || k > basis.rank) {
    throw Error("order k = " + std::to_string(k) + " is out of range 1.." +
                std::to_string(basis.rank) + " (the rank of Φ₀)");
  }
  basis.Sigma.resize(k);
  basis.U.resize(n, k);
  for (int i = 0; i < k; ++i) {
    // eq. (27): σ_l, σ_{l-1}, ... for the largest inertias first
    int index = selection == ModeSelection::kSmallestSigma ? basis.rank - 1 - i : i;
    basis.indices.push_back(index);
    basis.Sigma[i] = basis.singular_values[index];
    Eigen::VectorXd column = vectors.col(index);
    Eigen::Index largest_entry;
    column.cwiseAbs().maxCoeff(&largest_entry);
    if (column[largest_entry] < 0) column = -column;
    basis.U.col(i) = column;
  }
  return basis;
}

}  // namespace hbal
