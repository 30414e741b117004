#include "study/limit.h"

#include <cmath>
#include <cstdio>

#include "model/util/error.h"
#include "scenario/report.h"
#include "study/sweep.h"

namespace hbal {
namespace {

// one run at value; true when it survived
bool RunAt(const LimitRequest& request, double value) {
  const std::string text = FormatLimitValue(value);
  const RunOutcome outcome = RunWithValue(request.scenario, request.overrides,
                                          request.assignment, text, request.out_root, "_limit",
                                          request.trajectories);
  const bool survived = Recovered(outcome.expect, outcome.result);
  if (request.on_run) request.on_run(text, outcome, survived);
  return survived;
}

}  // namespace

std::string FormatLimitValue(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

LimitResult FindLimit(const LimitRequest& request) {
  if (!std::isfinite(request.low) || !std::isfinite(request.high) ||
      !(request.low < request.high)) {
    throw Error("limit: LOW must be below HIGH, both finite");
  }
  if (!(request.tolerance > 0)) throw Error("limit: --tolerance must be positive");
  FillTemplate(request.assignment, "0");  // checked before the first run
  LimitResult result;
  if (!RunAt(request, request.low)) {
    result.low_fails = true;
    result.fails = request.low;
    return result;
  }
  if (RunAt(request, request.high)) {
    result.high_survives = true;
    result.survived = request.high;
    return result;
  }
  double low = request.low, high = request.high;
  // 60 halvings at most: a tolerance below the numbers' resolution still ends
  for (int i = 0; i < 60 && high - low > request.tolerance; ++i) {
    const double middle = 0.5 * (low + high);
    (RunAt(request, middle) ? low : high) = middle;
  }
  result.survived = low;
  result.fails = high;
  return result;
}

}  // namespace hbal
