// the dense kernels of the active-set qp solver: sparse-aware products, a row-pivoting lu with
// rank detection, and cholesky factorisations for definite and semidefinite matrices.
#ifndef HBAL_QP_QP_LINEAR_ALGEBRA_H_
#define HBAL_QP_QP_LINEAR_ALGEBRA_H_

#include <vector>

#include <Eigen/Core>

namespace hbal {
namespace internal {

// row-major, for kernels that walk rows
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// out += a b, over a's nonzeros when at most a quarter of a is nonzero (b's rows are contiguous)
void AddProduct(const Eigen::MatrixXd& a, const RowMatrix& b, RowMatrix* out);

// P A Q = L U in place (row-major for contiguous rows), by gaussian elimination row by row
// with the largest |entry| of each row as its pivot, taken from a column not marked in avoid
// when one is at least 0.1 of that largest. a row left with no entry above 1e-12 times the
// largest of A depends on the rows before it and is moved to the end. row_of[i] and
// column_of[k] are the row and column of A at position i and k; returns the rank.
int RowPivotingLu(RowMatrix* a, const std::vector<char>& avoid, std::vector<int>* row_of,
                  std::vector<int>* column_of);

// G = L Lᵀ in place (the lower triangle of g is read and L written over it); false unless
// every pivot L_jj² is at least 1e-14 times the largest diagonal entry of G
bool Cholesky(Eigen::MatrixXd* g);

// h ≈ WᵀW for a symmetric positive semidefinite h, W the first *rank rows of w, by cholesky
// with diagonal pivoting that stops when the largest diagonal left is at most 1e-13 of the
// first (what is left is rounding); false when h is not semidefinite (a diagonal left below
// −1e-13 of it); diagonal is a buffer for the diagonal left
bool SemidefiniteFactor(const Eigen::MatrixXd& h, Eigen::VectorXd* diagonal, RowMatrix* w,
                        int* rank_out);

}  // namespace internal
}  // namespace hbal

#endif  // HBAL_QP_QP_LINEAR_ALGEBRA_H_
