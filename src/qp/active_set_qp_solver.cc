#include "qp/active_set_qp_solver.h"

#include <limits>
#include <vector>

#include "qp/dual_method.h"
#include "qp/null_space_qp.h"
#include "qp/qp.h"

namespace hbal {

using internal::DualMethod;
using internal::NullSpaceQp;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// changes of the warm rows, one row each, before the dual method starts from them
constexpr int kRepairs = 2;

}  // namespace

struct ActiveSetQpSolver::Workspace {
  NullSpaceQp problem;        // the qp on the null space of its equalities
  DualMethod dual;            // on the inequalities of that qp
  std::vector<int> warm_ids;  // active_set() of the solve before
  std::vector<int> warm_rows;  // their rows in this qp's C
  Eigen::VectorXd hessian_product, row_product;  // H x; A_eq x or A_in x
};

ActiveSetQpSolver::ActiveSetQpSolver(ActiveSetQpOptions options)
    : options_(options), work_(new Workspace) {}

ActiveSetQpSolver::~ActiveSetQpSolver() = default;

QpSolution ActiveSetQpSolver::Solve(const QuadraticProgram& qp) {
  QpSolution solution;
  SolveInto(qp, &solution);
  return solution;
}

const Eigen::VectorXd& ActiveSetQpSolver::NoMultipliers() {
  static const Eigen::VectorXd* none = new Eigen::VectorXd;
  return *none;
}

bool ActiveSetQpSolver::SolveOnWarmRows(double tolerance) {
  NullSpaceQp& problem = work_->problem;
  std::vector<int>& rows = work_->warm_rows;
  // an active set that changed is mostly a row away from the last one: the row of most negative
  // multiplier dropped, or the most violated row added, a few times before the dual method
  for (int attempt = 0; attempt <= kRepairs; ++attempt) {
    DualMethod::Repair repair;
    if (work_->dual.SolveOnRows(problem.hessian_factor(), problem.gradient(), &problem.rows(),
                                &problem.bounds(), rows, tolerance, &repair)) {
      return true;
    }
    if (repair.drop >= 0) {
      rows.erase(rows.begin() + repair.drop);
    } else if (repair.add >= 0) {
      rows.push_back(repair.add);
    } else {
      return false;  // dependent rows
    }
  }
  return false;
}

void ActiveSetQpSolver::SolveInto(const QuadraticProgram& qp, QpSolution* out) {
  ValidateQuadraticProgram(qp);
  NullSpaceQp& problem = work_->problem;
  DualMethod& dual = work_->dual;
  std::vector<int>& warm_ids = work_->warm_ids;
  const int n = qp.variables();
  const bool warm = options_.warm_start && previous_variables_ == n &&
                    previous_equalities_ == qp.A_eq.rows() &&
                    previous_inequalities_ == qp.A_in.rows();
  // room for every row the problem has, so that no later active set grows them
  const std::size_t rows = qp.A_in.rows() + 2 * static_cast<std::size_t>(n);
  warm_ids.reserve(rows);
  work_->warm_rows.reserve(rows);
  active_set_.reserve(rows);
  warm_ids.assign(active_set_.begin(), active_set_.end());
  previous_variables_ = previous_equalities_ = previous_inequalities_ = -1;
  active_set_.clear();
  solved_ = false;  // the multipliers are shown only after kSolved, which sets them in place
  QpSolution& solution = *out;
  solution.status = QpStatus::kFailed;
  solution.objective = 0;
  solution.iterations = 0;
  for (int i = 0; i < n; ++i) {
    if (qp.lower[i] > qp.upper[i] || qp.lower[i] == kInf || qp.upper[i] == -kInf) {
      solution.status = QpStatus::kInfeasible;
      return;
    }
  }
  const double tolerance = options_.feasibility_tolerance * (1 + qp.RightHandSideScale());
  if (!problem.Eliminate(qp, tolerance)) {
    solution.status = QpStatus::kInfeasible;
    return;
  }
  problem.Reduce(qp);

  // the reduced hessian must be positive definite, with no pivot lost to rounding
  if (!problem.Condense()) return;
  // a warm start whose rows are still the active set ends here, with no dual step
  std::vector<int>& warm_rows = work_->warm_rows;
  warm_rows.clear();
  if (warm) {
    for (int id : warm_ids) {
      if (problem.row_of_id(id) >= 0) warm_rows.push_back(problem.row_of_id(id));
    }
  }
  if (!warm || !SolveOnWarmRows(0.5 * tolerance)) {
    dual.Start(problem.hessian_factor(), problem.gradient(), &problem.rows(), &problem.bounds());
    if (warm) {
      for (int row : warm_rows) dual.Force(row);
      dual.Settle(problem.gradient());
    }
    const DualMethod::Result result = dual.Run(problem.row_weights(), 0.5 * tolerance,
                                               options_.max_iterations, &solution.iterations);
    if (result == DualMethod::Result::kInfeasible) {
      solution.status = QpStatus::kInfeasible;
      return;
    }
    if (result != DualMethod::Result::kOptimal) return;
  }

  problem.Expand(dual.z(), &solution.x);
  solution.objective = qp.Objective(solution.x, &work_->hessian_product);
  if (!solution.x.allFinite() || !(qp.Violation(solution.x, &work_->row_product) <= tolerance)) {
    return;
  }
  solution.status = QpStatus::kSolved;
  solved_ = true;

  const int m_in = static_cast<int>(qp.A_in.rows());
  inequality_multipliers_.setZero(m_in);
  lower_multipliers_.setZero(n);
  upper_multipliers_.setZero(n);
  for (int k = 0; k < dual.active_count(); ++k) {
    const int id = problem.id_of_row(dual.active(k));
    const double u = dual.multiplier(k);
    if (id < m_in) {
      inequality_multipliers_[id] = u;
    } else if (id < m_in + n) {
      lower_multipliers_[id - m_in] = u;
    } else {
      upper_multipliers_[id - m_in - n] = u;
    }
    active_set_.push_back(id);
  }
  previous_variables_ = n;
  previous_equalities_ = qp.A_eq.rows();
  previous_inequalities_ = m_in;
}

}  // namespace hbal
