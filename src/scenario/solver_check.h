// the other qp backend on a sample of a run's problems: its solve time (the ipopt time
// when the controller runs the active set) and how far its answers are from the controller's.
#ifndef HBAL_SCENARIO_SOLVER_CHECK_H_
#define HBAL_SCENARIO_SOLVER_CHECK_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "control/torque_optimization.h"
#include "qp/qp.h"

namespace hbal {

struct SolverCheckResult {
  std::vector<std::string> solvers;  // the checking backends used, in first-use order
  std::vector<double> us;            // wall time of each check solve
  int failed = 0;                    // checks the other backend did not solve
  // over the solved checks: |objective difference| / max(1, |objective|), and
  // |x difference| / max(1, |x|), on the problem the controller's backend solved
  double max_objective_difference = 0;
  double max_solution_difference = 0;
};

class SolverCheck {
 public:
  // makes a backend by name (control/qp_backends.h); every: s between checks, 0 = never
  using SolverFactory = std::unique_ptr<QpSolver> (*)(const std::string& name);
  SolverCheck(SolverFactory factory, double every, double timestep);

  // whether the step at this index is checked
  bool Due(long step) const;
  // solves logged.solved with every registered backend other than `solver` (the one that
  // solved it); a problem the controller did not solve is skipped
  void Check(const std::string& solver, const LoggedQp& logged);

  const SolverCheckResult& result() const { return result_; }

 private:
  void CheckWith(const std::string& other, const LoggedQp& logged);

  SolverFactory factory_;
  long period_;  // steps between checks, 0 = never
  std::map<std::string, std::unique_ptr<QpSolver>> checkers_;
  SolverCheckResult result_;
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_SOLVER_CHECK_H_
