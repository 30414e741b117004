// the qp of the active-set qp solver with its equalities eliminated (x = x_p + Z z) and the
// coordinates of z that no inequality touches minimised out: what its dual method solves.
#ifndef HBAL_CONTROL_NULL_SPACE_QP_H_
#define HBAL_CONTROL_NULL_SPACE_QP_H_

#include <vector>

#include <Eigen/Core>

#include "control/qp.h"
#include "control/qp_linear_algebra.h"

namespace hbal {
namespace internal {

// Eliminate, Reduce and Condense, in that order, make  min ½zᵀSz + a_Sᵀz  s.t.  C_T z ≥ d  (S,
// a_s, c_touched, d; weight, ids and row_of_id) and Expand gives x from its z; the buffers are
// kept from one qp to the next (active_set_qp_solver.h says how, with which tolerances)
struct NullSpaceQp {
  // the equalities eliminated: x = x_p + Z z with the variables in the internal order
  // [free F; lu basic B; singleton E] and Z = [I; Z_B; Z_E]
  bool Eliminate(const QuadraticProgram& qp, double tolerance);
  // the reduced problem: G = ZᵀHZ (lower triangle), a = Zᵀ(Hx_p + g), rows C z ≥ d with ids
  void Reduce(const QuadraticProgram& qp);
  // the coordinates of z that no row touches (U) minimised out: over the others (T), the
  // schur complement S = G_TT − G_TU G_UU⁻¹ G_UT, a_S, rows C_T; false unless G_UU is definite
  bool Condense();
  // z from z_T, then x, in the variables' own order
  void Expand(const Eigen::VectorXd& z_touched, Eigen::VectorXd* x);
  // x from z
  void ExpandReduced(const Eigen::VectorXd& z, Eigen::VectorXd* x);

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
  Eigen::VectorXd row_max, xp, x_int, x_full, scratch;
  RowMatrix rest;                   // A_eq(rows left, columns left), then its lu
  RowMatrix z_of[3];                // Z_B and Z_E (z_of[0] unused: Z_F = I)
  Eigen::MatrixXd t_free, t_basic;  // x_E = t + T_F x_F + T_B x_B
  Eigen::VectorXd t;

  Eigen::MatrixXd h_block[3][3];  // (H + Hᵀ)/2 by groups, x ≤ y
  Eigen::VectorXd h_diagonal[3];  // H_xx when nothing is off its diagonal (h_block[x][x] unused)
  bool nonzero[3][3] = {};
  bool diagonal[3] = {};
  bool have_z_single = false;
  Eigen::VectorXd left;
  RowMatrix factor, wz, wt, hz;
  Eigen::MatrixXd G, cross;
  Eigen::VectorXd a, y[3];
  RowMatrix C;
  Eigen::VectorXd d, weight;
  std::vector<int> untouched, touched;
  Eigen::MatrixXd l_untouched, coupling, S;  // L_U, K = L_U⁻¹G_UT, S
  Eigen::VectorXd k_a, a_s, z_full;
  RowMatrix c_touched;
  std::vector<int> ids;        // row of C -> constraint id (see ActiveSetQpSolver::active_set())
  std::vector<int> row_of_id;  // constraint id -> row of C (−1: absent)
};

}  // namespace internal
}  // namespace hbal

#endif  // HBAL_CONTROL_NULL_SPACE_QP_H_
