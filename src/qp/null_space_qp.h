// the qp of the active-set qp solver with its equalities eliminated (x = x_p + Z z) and the
// coordinates of z that no inequality touches minimised out: what its dual method solves.
#ifndef HBAL_QP_NULL_SPACE_QP_H_
#define HBAL_QP_NULL_SPACE_QP_H_

#include <vector>

#include <Eigen/Core>

#include "qp/qp.h"
#include "qp/qp_linear_algebra.h"

namespace hbal {
namespace internal {

// Eliminate, Reduce and Condense, in that order, make  min ½zᵀSz + a_Sᵀz  s.t.  C_T z ≥ d, the
// problem of the dual method, and Expand gives x from its z; the buffers are kept from one qp to
// the next (active_set_qp_solver.h says how, with which tolerances)
class NullSpaceQp {
 public:
  // the equalities eliminated: x = x_p + Z z with the variables in the internal order
  // [free F; lu basic B; singleton E] and Z = [I; Z_B; Z_E]; false when x_p misses them by
  // more than tolerance (inconsistent equalities)
  bool Eliminate(const QuadraticProgram& qp, double tolerance);
  // the reduced problem: G = ZᵀHZ (lower triangle), a = Zᵀ(Hx_p + g), rows C z ≥ d with ids
  void Reduce(const QuadraticProgram& qp);
  // the coordinates of z that no row touches (U) minimised out: over the others (T), the
  // schur complement S = G_TT − G_TU G_UU⁻¹ G_UT, a_S, rows C_T, and S = L Lᵀ; false unless
  // G_UU and S are definite, with no pivot lost to rounding
  bool Condense();
  // z from z_T, then x, in the variables' own order
  void Expand(const Eigen::VectorXd& z_touched, Eigen::VectorXd* x);

  // after Condense: the dual method's problem
  const Eigen::MatrixXd& hessian_factor() const { return schur_; }     // L of S = L Lᵀ
  const Eigen::VectorXd& gradient() const { return schur_gradient_; }  // a_S
  const RowMatrix& rows() const { return touched_rows_; }              // C_T
  const Eigen::VectorXd& bounds() const { return bounds_; }            // d
  // a row's weight: 1 / its norm in x (for the shortfall the method compares)
  const Eigen::VectorXd& row_weights() const { return row_weights_; }
  // the constraint id of a row of C (ActiveSetQpSolver::active_set()), and the row of an id,
  // −1 when the id is no row (an infinite bound, or out of range)
  int id_of_row(int row) const { return ids_[row]; }
  int row_of_id(int id) const {
    return id >= 0 && id < static_cast<int>(row_of_id_.size()) ? row_of_id_[id] : -1;
  }

 private:
  // Eliminate without equalities: x = z
  bool EliminateNothing(int n);
  // Z = I: no equality was kept (none, or all dropped as dependent)
  bool NoEqualities() const { return basic_ == 0 && singletons_ == 0; }
  // G += Z_xᵀ H_xx Z_x for group x ≥ 1, through H_xx = WᵀW
  void AddCongruence(int x);
  // Z_E = T_F + T_B Z_B, made only when something needs it
  const RowMatrix& SingletonRows();
  void AddInequalities(const QuadraticProgram& qp);
  // A_in, b_in and the bounds byte for byte those C and d were last made from
  bool SameInequalities(const QuadraticProgram& qp) const;
  // S and a_S; false unless G_UU is definite
  bool MinimiseUntouched();
  // x from z
  void ExpandReduced(const Eigen::VectorXd& z, Eigen::VectorXd* x);

  // Eliminate: the groups F, B, E and their sizes
  int free_ = 0, basic_ = 0, singletons_ = 0;
  int size_[3] = {0, 0, 0}, offset_[3] = {0, 0, 0};
  std::vector<int> order_;           // internal position -> variable
  std::vector<int> position_;        // variable -> internal position
  std::vector<int> group_;           // variable -> 0 (F), 1 (B) or 2 (E)
  std::vector<int> block_index_[3];  // variables of F, B and E
  std::vector<int> singleton_row_;   // variable -> the A_eq row it is solved from (−1: none)
  std::vector<char> row_taken_;      // A_eq row -> some singleton takes it
  std::vector<char> constrained_;    // variable -> in some A_in row or finitely bounded
  std::vector<int> rows_left_, columns_left_, singles_;  // A_eq's after the singletons
  std::vector<int> lu_row_of_, lu_column_of_;            // the lu's permutations (RowPivotingLu)
  std::vector<char> avoid_;                              // the lu's columns not to pivot on
  Eigen::VectorXd row_max_;                              // A_eq's largest |entry| per row
  RowMatrix lu_;                      // A_eq(rows left, columns left), then its lu
  RowMatrix z_of_[3];                 // Z_B and Z_E (z_of_[0] unused: Z_F = I)
  bool have_singleton_rows_ = false;  // z_of_[2] made
  Eigen::MatrixXd t_free_, t_basic_;  // x_E = t + T_F x_F + T_B x_B
  Eigen::VectorXd t_;
  Eigen::VectorXd xp_;  // x_p, internal order
  Eigen::VectorXd x_internal_, x_full_, scratch_;

  // Reduce: (H + Hᵀ)/2 by groups, the reduced problem
  Eigen::MatrixXd h_block_[3][3];  // (H + Hᵀ)/2 by groups, x ≤ y
  Eigen::VectorXd h_diagonal_[3];  // H_xx when nothing is off its diagonal (h_block_[x][x] unused)
  bool nonzero_[3][3] = {};
  bool diagonal_[3] = {};
  Eigen::VectorXd factor_diagonal_;          // SemidefiniteFactor's buffer
  RowMatrix factor_, wz_, wt_, hz_;          // H_xx = WᵀW, W Z_x, W T_B, H Z
  Eigen::MatrixXd reduced_hessian_, cross_;  // G, a block of its cross terms
  Eigen::VectorXd reduced_gradient_, y_[3];  // a, y_x = g_x + Σ_y H_xy x_p,y
  RowMatrix inequality_rows_;                // C
  Eigen::VectorXd bounds_, row_weights_;     // d, 1 / |row in x|
  std::vector<int> ids_;                     // row of C -> constraint id
  std::vector<int> row_of_id_;               // constraint id -> row of C (−1: absent)
  // without equalities C and d depend on A_in, b_in and the bounds alone, and the torque
  // optimisation's pyramid rows are the same every tick: what they were made from, and whether
  // the last Condense left them whole in touched_rows_ (every coordinate touched), so that the
  // next Reduce of the same rows makes neither again
  Eigen::MatrixXd kept_a_in_;
  Eigen::VectorXd kept_b_in_, kept_lower_, kept_upper_;
  bool rows_kept_ = false;
  bool rows_reused_ = false;  // this Reduce reused them

  // Condense: U minimised out of T
  std::vector<int> untouched_, touched_;
  Eigen::MatrixXd l_untouched_, coupling_, schur_;  // L_U, K = L_U⁻¹G_UT, S (then its L)
  Eigen::VectorXd k_a_, schur_gradient_, z_full_;   // L_U⁻¹a_U, a_S, z
  RowMatrix touched_rows_;                          // C_T
};

}  // namespace internal
}  // namespace hbal

#endif  // HBAL_QP_NULL_SPACE_QP_H_
