// the dual method of goldfarb and idnani for a strictly convex qp with inequalities only: the
// last stage of the active-set qp solver (see active_set_qp_solver.h).
#ifndef HBAL_QP_DUAL_METHOD_H_
#define HBAL_QP_DUAL_METHOD_H_

#include <vector>

#include <Eigen/Core>

#include "qp/qp_linear_algebra.h"

namespace hbal {
namespace internal {

// the dual method on  min ½zᵀGz + aᵀz  s.t.  c_jᵀz ≥ d_j,  c_j the rows of C. it keeps
// J = L⁻ᵀQ and upper triangular R with JᵀN = [R; 0], N the active rows as columns, so that the
// first q columns of J span G⁻¹ times their range and the others the directions that keep them.
class DualMethod {
 public:
  enum class Result { kOptimal, kInfeasible, kIterationLimit };

  // G = L Lᵀ; C and d must outlive the solve
  void Start(const Eigen::MatrixXd& L, const Eigen::VectorXd& a, const RowMatrix* C,
             const Eigen::VectorXd* d);
  // the minimiser with the given rows held as equalities, taken as the qp's when it is: its
  // multipliers ≥ 0 and no other row short by more than tolerance. a warm start whose active set
  // has not changed needs no factorisation of J then; false when the rows depend on each other
  // (as Force would find) or the minimiser fails either test: call Start then, or try again
  // with the rows changed as *repair says (when it is not null): the position in rows of the
  // most negative multiplier to drop (drop ≥ 0), else the most violated row to add (add ≥ 0)
  struct Repair {
    int drop = -1, add = -1;
  };
  bool SolveOnRows(const Eigen::MatrixXd& L, const Eigen::VectorXd& a, const RowMatrix* C,
                   const Eigen::VectorXd* d, const std::vector<int>& rows, double tolerance,
                   Repair* repair = nullptr);
  // puts row j in the active set without a step; false when it depends on the active rows
  bool Force(int j);
  // z and the multipliers of the minimiser on the active set, after dropping the row of most
  // negative multiplier until there is none
  void Settle(const Eigen::VectorXd& a);
  // steps until no row is short by more than tolerance
  Result Run(const Eigen::VectorXd& weight, double tolerance, int max_iterations, int* iterations);

  const Eigen::VectorXd& z() const { return z_; }
  int active_count() const { return q_; }
  int active(int k) const { return active_[k]; }
  double multiplier(int k) const { return u_[k]; }

 private:
  // with w_ = Jᵀc_p: rotates J so that c_p joins the span of its first q columns
  void Add(int p, double multiplier);
  void Drop(int k);

  const RowMatrix* C_ = nullptr;
  const Eigen::VectorXd* d_ = nullptr;
  int n_ = 0, q_ = 0;
  Eigen::MatrixXd J_, R_;
  Eigen::MatrixXd y_, gram_;  // SolveOnRows: L⁻¹C_Aᵀ and its gram (leading q columns of n)
  Eigen::VectorXd rows_u_;    // SolveOnRows: its rows' multipliers (leading q of n)
  Eigen::VectorXd z_, u_, w_, r_, step_, s_;
  std::vector<int> active_;
  std::vector<char> is_active_;
};

}  // namespace internal
}  // namespace hbal

#endif  // HBAL_QP_DUAL_METHOD_H_
