// hbal check: several scenario files run into OUT_ROOT/NAME each, and OUT_ROOT/index.html, a
// table of their verdicts linking each run's report.html.
#ifndef HBAL_STUDY_CHECK_RUNS_H_
#define HBAL_STUDY_CHECK_RUNS_H_

#include <string>
#include <vector>

#include "study/run_folder.h"

namespace hbal {

struct CheckRequest {
  std::vector<std::string> scenarios;  // yaml paths
  std::vector<std::string> overrides;  // --set KEY=VALUE in every scenario
  bool render = false;
  std::string out_root = "renders";
};

// the runs in order; OUT_ROOT/index.html written atomically after them. throws Error before any
// run when OUT_ROOT/index.html exists and hbal did not write it
std::vector<RunOutcome> RunCheck(const CheckRequest& request);

}  // namespace hbal

#endif  // HBAL_STUDY_CHECK_RUNS_H_
