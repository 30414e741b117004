#include "cli/printing.h"

#include <cstdio>

#include "scenario/report.h"
#include "study/outcome_lines.h"

namespace hbal {

void PrintOutcome(const RunOutcome& outcome) {
  for (const std::string& line : OutcomeLines(outcome)) std::printf("%s\n", line.c_str());
  std::printf("  output in %s\n", outcome.out.c_str());
}

bool PrintCheckTable(const std::vector<RunOutcome>& outcomes) {
  std::printf("%-28s %-7s %-5s %9s %9s %8s %7s %9s\n", "scenario", "result", "fell", "q_max",
              "final_q", "tilt", "failed", "realtime");
  bool all = true;
  for (const RunOutcome& o : outcomes) {
    const RunResult& r = o.result;
    std::printf("%-28s %-7s %-5s %9.4g %9.4g %8.4f %7d %9.3f\n", o.name.c_str(),
                o.passed ? "passed" : "FAILED", r.fell ? "yes" : "no", r.q_max, r.final_q,
                r.foot_tilt_max, r.failed_solves,
                r.timing.wall_seconds > 0 ? r.simulated / r.timing.wall_seconds : 0.0);
    for (const ExpectationResult& e : o.expectations) {
      if (!e.passed) {
        std::printf("  %s: %s = %.6g, limit %.6g\n", o.name.c_str(), e.name.c_str(), e.value,
                    e.limit);
      }
    }
    all = all && o.passed;
  }
  return all;
}

std::string TimeOrDash(double seconds) {
  if (seconds < 0) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", seconds);
  return text;
}

}  // namespace hbal
