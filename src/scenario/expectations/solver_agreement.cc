// solver_agreement: the other qp backends' objective on the problems the solver check solved
// again within this of the controller's (relative, max(1, |objective|)); on by default, false:
// off. judged only when the check solved something (the run's SolverCheck, solver_check.h,
// every scenario.solver_check s); summary.json's solver_check
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"
#include "scenario/report.h"

namespace hbal {
namespace {

class SolverAgreement : public Expectation {
 public:
  void Read(MapReader& expect) override {
    if (!expect.Has("solver_agreement")) return;
    // a tolerance, or false: off
    const YAML::Node value = expect.Get("solver_agreement");
    bool on = true;
    if (YAML::convert<bool>::decode(value, on) && !on) {
      tolerance_.reset();
    } else {
      double tolerance = 0;
      expect.ReadPositive("solver_agreement", &tolerance);
      tolerance_ = tolerance;
    }
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    // only when the other backend solved something: with solver_check 0 nothing is compared
    const SolverCheckResult& check = result.solver_check;
    if (tolerance_ && !check.us.empty()) {
      out->push_back(AtMost("solver_agreement", check.max_objective_difference, *tolerance_));
    }
  }
  void Summarise(const Scenario& scenario, const RunResult& result,
                 nlohmann::json* summary) const override {
    const SolverCheckResult& c = result.solver_check;
    (*summary)["solver_check"] = {{"every", scenario.solver_check},
                                  {"solvers", c.solvers},
                                  {"solves", c.us.size()},
                                  {"failed", c.failed},
                                  {"us_median", Median(c.us)},
                                  {"us_p99", Percentile(c.us, 0.99)},
                                  {"max_objective_difference", c.max_objective_difference},
                                  {"max_solution_difference", c.max_solution_difference}};
  }

 private:
  // measured at most 1.2e-12 over the scenarios, so 1e-6 is far above round-off and far below
  // a wrong answer
  std::optional<double> tolerance_ = 1e-6;
};

}  // namespace

std::unique_ptr<Expectation> MakeSolverAgreementExpectation() {
  return std::make_unique<SolverAgreement>();
}

}  // namespace hbal
