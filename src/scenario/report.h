// what a run is judged by and what it leaves behind: the expectations, summary.json and
// trajectory.csv.
#ifndef HBAL_SCENARIO_REPORT_H_
#define HBAL_SCENARIO_REPORT_H_

#include <string>
#include <utility>
#include <vector>

#include "model/util/output_file.h"  // WriteFileAtomically, for the callers of this header
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal {

struct ExpectationResult {
  std::string name;
  double value = 0;
  double limit = 0;
  bool passed = false;
};

// every key of `expect`; `upright` is expected when the scenario does not say
std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const RunResult& result);
bool AllPassed(const std::vector<ExpectationResult>& expectations);
// expect.recovered's predicate (scenario.h): never fell and, over the run's end window, held
// still, flat and with the capture point inside by the stated margin; hbal limit's "survived"
bool Recovered(const Expectations& expect, const RunResult& result);

// the q-quantile by nearest rank, q in [0, 1]; 0 for no values
double Percentile(std::vector<double> values, double q);
inline double Median(std::vector<double> values) { return Percentile(std::move(values), 0.5); }

// summary.json's text: name, passed, fell, duration, expectations, timing and more
std::string SummaryJson(const Scenario& scenario, const RunResult& result,
                        const std::vector<ExpectationResult>& expectations);
// the same written to path, atomically
void WriteSummary(const Scenario& scenario, const RunResult& result,
                  const std::vector<ExpectationResult>& expectations, const std::string& path);
// trajectory.csv with a header row; atomic
void WriteTrajectoryCsv(const Trajectory& trajectory, const std::string& path);

// trajectory.csv as the run makes it (RunCallbacks::on_columns, on_row), in bounded memory;
// the file appears at Commit, and destroyed uncommitted it leaves nothing
class TrajectoryCsvWriter {
 public:
  explicit TrajectoryCsvWriter(const std::string& path);  // throws Error naming path
  void Header(const std::vector<std::string>& columns);
  void Row(const std::vector<double>& row);
  void Commit() { file_.Commit(); }  // throws Error naming path on a failed write

 private:
  AtomicFile file_;
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_REPORT_H_
