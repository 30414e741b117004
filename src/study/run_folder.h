// runs one scenario file and writes its output folder: the part `hbal run` and `hbal check` share.
#ifndef HBAL_STUDY_RUN_FOLDER_H_
#define HBAL_STUDY_RUN_FOLDER_H_

#include <string>
#include <vector>

#include "render/scenario_recorder.h"
#include "scenario/report.h"
#include "scenario/simulation.h"

namespace hbal {

struct RunRequest {
  std::string scenario;  // yaml path
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied in order
  std::string out;       // output folder; OUT_ROOT/NAME when empty
  std::string out_root = "renders";
  std::string out_suffix;  // appended to OUT_ROOT/NAME (hbal sweep: _sweep/VALUE)
  bool render = true;    // snapshots, filmstrip and video
  bool plots = true;
  bool progress = true;  // progress bar or lines on stderr
  bool trajectory = true;  // trajectory.csv (studies keep only summary.json)
};

struct RunOutcome {
  std::string name;
  std::string out;
  bool passed = false;
  RunResult result;
  std::vector<ExpectationResult> expectations;
  Expectations expect;  // the scenario's, after its overrides
  RecorderOutput recorded;
};

RunOutcome RunScenarioFile(const RunRequest& request);

}  // namespace hbal

#endif  // HBAL_STUDY_RUN_FOLDER_H_
