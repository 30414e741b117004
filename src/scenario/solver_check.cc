#include "scenario/solver_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "control/stopwatch.h"
#include "qp/qp_backends.h"

namespace hbal {

SolverCheck::SolverCheck(SolverFactory factory, double every, double timestep)
    : factory_(factory),
      period_(every > 0 ? std::max(1L, std::lround(every / timestep)) : 0) {}

bool SolverCheck::Due(long step) const { return period_ > 0 && step % period_ == 0; }

void SolverCheck::Check(const std::string& solver, const LoggedQp& logged) {
  if (logged.solution.status != QpStatus::kSolved) return;
  // every registered backend but the one that solved it
  for (const std::string& other : QpBackendNames()) {
    if (other != solver) CheckWith(other, logged);
  }
}

void SolverCheck::CheckWith(const std::string& other, const LoggedQp& logged) {
  std::unique_ptr<QpSolver>& checker = checkers_[other];
  if (!checker) {
    checker = factory_(other);
    result_.solvers.push_back(other);
  }
  // the controller's x on the problem its backend solved: all of x, or its corner forces
  const QuadraticProgram& qp = logged.solved;
  const Eigen::VectorXd x = logged.solution.x.tail(qp.variables());
  const double objective = qp.Objective(x);
  const auto start = std::chrono::steady_clock::now();
  const QpSolution check = checker->Solve(qp);
  result_.us.push_back(MicrosecondsSince(start));
  if (check.status != QpStatus::kSolved) {
    ++result_.failed;
    return;
  }
  result_.max_objective_difference =
      std::max(result_.max_objective_difference,
               std::abs(check.objective - objective) / std::max(1.0, std::abs(objective)));
  result_.max_solution_difference = std::max(
      result_.max_solution_difference, (check.x - x).norm() / std::max(1.0, x.norm()));
}

}  // namespace hbal
