// the active-set backend of the qp interface: the dual method of goldfarb and idnani ("a
// numerically stable dual method for solving strictly convex quadratic programs", math.
// programming 27, 1983) on the problem left once the equalities are eliminated.
//
// equalities, exactly (null-space method): x = x_p + Z z with A_eq Z = 0 and A_eq x_p = b_eq,
// so every z meets them to rounding. a column of A_eq with one nonzero, at least 1e-2 of its
// row's largest |entry|, takes that row: the row gives the variable from the others (as the
// equation of motion gives τ). the rows left are eliminated one by one, each pivoting on its
// largest entry (on a variable free of inequalities and bounds when one is within 10% of it),
// and Z gets their kernel [−U₁₁⁻¹U₁₂; I]. a row that is left with nothing above 1e-12 of the
// matrix's largest |entry| depends on the others and is dropped; if x_p then misses
// A_eq x = b_eq by more than the tolerance below, the solve is kInfeasible.
//
// hessian: only (H + Hᵀ)/2 is read. G = ZᵀHZ is formed by blocks, each semidefinite block as
// WᵀW from a cholesky with pivoting stopped at its numerical rank, so the rank-k τ block of the
// torque optimisation costs k rows. H need not be definite: only G must be (H positive definite
// on the null space of A_eq; with W_τ = 0 the equation of motion fixes τ from θ̈ and f, and
// there it is). nothing is added to H: the coordinates of z that no inequality touches are
// minimised out exactly (schur complement, cholesky of their block of G), and the dual method
// runs on the rest (the 24 corner forces of the torque optimisation, out of 44). both
// choleskys must keep every pivot² above 1e-14 of their largest diagonal entry, otherwise the
// solve is kFailed: a problem that is not strictly convex on its equalities is not taken.
//
// inequalities: A_in rows and finite bounds become rows c_jᵀz ≥ d_j of that problem (infinite
// bounds are dropped; lower > upper is kInfeasible at once). from the unconstrained minimiser
// the method adds the most violated row (shortfall over its norm in x) until none is short by
// more than half the tolerance, keeping the minimiser on the active rows with multipliers ≥ 0;
// a row that cannot be met by any step that raises the dual (it depends on the active rows and
// no active multiplier can give way) proves the problem infeasible: kInfeasible.
//
// tolerance: with s the largest |entry| of b_eq, b_in and the finite bounds, a constraint is met
// when it is short by at most feasibility_tolerance·(1 + s), absolute in its own units. kSolved
// comes only with qp.Violation(x) within that; otherwise kFailed.
//
// warm start (ActiveSetQpOptions::warm_start): after a kSolved solve the active rows are kept
// (the ids of active_set()). when the next qp has the same numbers of variables, equalities and
// inequalities, those rows enter the factorisation first, as equalities (one that is absent, an
// infinite bound now, or depends on those before it is skipped); then the minimiser on them is
// computed and the row of most negative multiplier dropped until none is negative. that is a
// valid start of the dual method (a minimiser on its active rows with multipliers ≥ 0), which
// goes on as from cold and ends at the same unique minimiser. first, though, the minimiser with
// all those rows held as equalities is computed by itself (a cholesky of their gram in the
// metric of G⁻¹, as small as the rows are few): when its multipliers are ≥ 0 and no other row
// is short by more than half the tolerance, it satisfies the optimality conditions and is the
// solution, with no dual step (what a controller's next qp usually finds: the same contacts
// loaded, the same pyramid faces active). when it is not, the row of most negative multiplier
// is dropped from those rows (none negative: the most violated row is added) and the minimiser
// on them tried again, twice at most (a corner that lifts or lands changes the set by a row or
// two); the dual method starts from the rows as they are left.
//
// QpSolution::iterations counts the dual method's steps, each of which adds or drops one row;
// the warm start's forced rows and drops are not counted (they cost about one step each, less
// the search over the rows). max_iterations exceeded is kFailed. Solve() throws Error on
// invalid sizes or NaN (ValidateQuadraticProgram) and never otherwise. deterministic; not
// thread-safe (one solver per thread): buffers are kept from one solve to the next.
#ifndef HBAL_QP_ACTIVE_SET_QP_SOLVER_H_
#define HBAL_QP_ACTIVE_SET_QP_SOLVER_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qp/qp.h"

namespace hbal {

struct ActiveSetQpOptions {
  int max_iterations = 500;             // dual steps per solve
  double feasibility_tolerance = 1e-9;  // relative to 1 + the largest |right-hand side|
  bool warm_start = true;               // start from the previous active set, see above
};

class ActiveSetQpSolver : public QpSolver {
 public:
  explicit ActiveSetQpSolver(ActiveSetQpOptions options = {});
  ~ActiveSetQpSolver() override;

  ActiveSetQpSolver(const ActiveSetQpSolver&) = delete;
  ActiveSetQpSolver& operator=(const ActiveSetQpSolver&) = delete;

  std::string name() const override { return "active_set"; }
  QpSolution Solve(const QuadraticProgram& qp) override;
  // no heap allocation once the problem's sizes have been seen (the same sizes, the same
  // active-set size or smaller)
  void SolveInto(const QuadraticProgram& qp, QpSolution* solution) override;

  const ActiveSetQpOptions& options() const { return options_; }

  // of the last kSolved solve (empty otherwise): the multipliers ≥ 0 of the A_in rows, of the
  // lower and of the upper bounds (0 when inactive or infinite), such that
  // Hx + g − A_inᵀλ − μ_lower + μ_upper lies in the range of A_eqᵀ
  const Eigen::VectorXd& inequality_multipliers() const {
    return solved_ ? inequality_multipliers_ : NoMultipliers();
  }
  const Eigen::VectorXd& lower_multipliers() const {
    return solved_ ? lower_multipliers_ : NoMultipliers();
  }
  const Eigen::VectorXd& upper_multipliers() const {
    return solved_ ? upper_multipliers_ : NoMultipliers();
  }
  // ids of the active rows of the last kSolved solve: j for A_in row j, m_in + i for the lower
  // bound of x_i, m_in + n + i for its upper bound
  const std::vector<int>& active_set() const { return active_set_; }

 private:
  struct Workspace;  // the buffers of a solve, kept out of this header
  static const Eigen::VectorXd& NoMultipliers();  // what the accessors show unless solved_
  // the minimiser on the warm rows (work_'s), repaired a row at a time; false: the dual method
  // starts from the rows as they are left
  bool SolveOnWarmRows(double tolerance);

  ActiveSetQpOptions options_;
  std::unique_ptr<Workspace> work_;
  Eigen::VectorXd inequality_multipliers_, lower_multipliers_, upper_multipliers_;
  bool solved_ = false;  // the last solve was kSolved
  std::vector<int> active_set_;
  // sizes of the problem active_set_ belongs to (−1: none)
  Eigen::Index previous_variables_ = -1, previous_equalities_ = -1, previous_inequalities_ = -1;
};

}  // namespace hbal

#endif  // HBAL_QP_ACTIVE_SET_QP_SOLVER_H_
