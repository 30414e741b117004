// the ipopt backend of the qp interface: an interior-point solve of the dense qp.
//
// one Ipopt::IpoptApplication is made in the constructor and reused by every Solve(); it is
// silent (no console journal, print_level 0, sb yes, no ipopt.opt read) and is told that the
// problem is a qp (hessian_constant, jac_c_constant, jac_d_constant), so it asks once per solve
// for the exact hessian (lower triangle of (H + Hᵀ)/2) and jacobian [A_eq; A_in] as sparse
// triplets of their nonzero entries (all entries when dense). mu_strategy adaptive. infinite
// bounds are passed as ±2e19 (ipopt takes ±1e19 and beyond as absent). bounds are not relaxed
// (bound_relax_factor 0), so ipopt's constr_viol_tol is absolute and against the bounds as given.
//
// status mapping:
//   Solve_Succeeded, Solved_To_Acceptable_Level  -> kSolved, but only when x is finite and
//       qp.Violation(x) <= 10·feasibility_tolerance + 1e-12·(1 + s), s the largest |entry| of
//       b_eq, b_in and the finite bounds (the second term only covers the rounding of A x − b);
//       otherwise kFailed. with the defaults that is ~1e-7 absolute for right-hand sides of
//       order 1e3, inside the torque optimisation's 1e-6.
//   Infeasible_Problem_Detected (ipopt's local infeasibility), or lower > upper for some
//       variable (found before ipopt runs)  -> kInfeasible
//   anything else (iteration limit, restoration failure, too few degrees of freedom, an
//       exception inside ipopt, NaN)  -> kFailed; Solve() never throws for these.
// invalid sizes or NaN in the data make Solve() throw Error (ValidateQuadraticProgram).
// when every variable is fixed (lower == upper) ipopt is not run: x = lower, kSolved if it
// meets the constraints to the tolerance above, else kInfeasible.
//
// warm start (IpoptQpOptions::warm_start): when ipopt ended the previous Solve() kSolved and the
// new qp has the same numbers of variables, equalities and inequalities, ipopt starts from the
// previous primal-dual point (x, bound and constraint multipliers; warm_start_init_point yes,
// pushes 1e-8). if that run does not end kSolved the qp is solved again cold, so a warm start
// can cost time but not an answer. any other solve starts cold from x = 0 projected on the
// bounds. QpSolution::iterations is ipopt's iteration count, of both runs when there were two.
// when ipopt ran, QpSolution::x is its last point whatever the status (meaningful if kSolved).
//
// not thread-safe: use one solver per thread (and mumps, ipopt's linear solver here, is not
// known to be reentrant).
#ifndef HBAL_QP_IPOPT_QP_SOLVER_H_
#define HBAL_QP_IPOPT_QP_SOLVER_H_

#include <memory>
#include <string>

#include "qp/qp.h"

namespace hbal {

struct IpoptQpOptions {
  double tolerance = 1e-9;              // ipopt's tol (scaled overall optimality error)
  double feasibility_tolerance = 1e-8;  // ipopt's constr_viol_tol (absolute)
  int max_iterations = 200;             // ipopt's max_iter
  bool warm_start = true;               // start from the previous x, see above
};

class IpoptQpSolver : public QpSolver {
 public:
  explicit IpoptQpSolver(IpoptQpOptions options = {});
  ~IpoptQpSolver() override;

  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  std::string name() const override { return "ipopt"; }
  QpSolution Solve(const QuadraticProgram& qp) override;

  const IpoptQpOptions& options() const { return options_; }

 private:
  class Impl;  // keeps the ipopt headers out of this one

  IpoptQpOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hbal

#endif  // HBAL_QP_IPOPT_QP_SOLVER_H_
