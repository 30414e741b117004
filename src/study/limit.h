// the largest value of one scenario key (a push's force, say) that the robot survives, by
// bisection between a value it survives and one it does not (hbal limit, a study's bisect).
#ifndef HBAL_STUDY_LIMIT_H_
#define HBAL_STUDY_LIMIT_H_

#include <functional>
#include <string>
#include <vector>

#include "study/run_folder.h"

namespace hbal {

struct LimitRequest {
  std::string scenario;
  std::string assignment;  // KEY=TEMPLATE
  double low = 0, high = 0;
  double tolerance = 1;
  std::vector<std::string> overrides;  // --set, applied before the searched one
  std::string out_root = "renders";
  bool trajectories = true;   // each run's trajectory.csv
  // each run as it ends: the value (as set), its outcome, whether it survived
  std::function<void(const std::string&, const RunOutcome&, bool)> on_run;
};

// the bracket found: survived < fails, tolerance apart; or LOW already fails, or HIGH survives
struct LimitResult {
  double survived = 0, fails = 0;
  bool low_fails = false;
  bool high_survives = false;
};

// a value as the runs set it and the tables print it (%.10g)
std::string FormatLimitValue(double value);

// bisects request.assignment between low and high; throws Error for bad input. survived is
// expect.recovered's predicate (scenario/report.h: Recovered) with the scenario's recovery
// limits: never fell, and still, flat and with the capture point inside at the end
LimitResult FindLimit(const LimitRequest& request);

}  // namespace hbal

#endif  // HBAL_STUDY_LIMIT_H_
