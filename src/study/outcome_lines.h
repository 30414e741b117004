// the console summary of a run: its verdict, expectations, solver check, joint limits, torques,
// capture point and pushes, line by line (hbal run prints them; report.html shows them).
#ifndef HBAL_STUDY_OUTCOME_LINES_H_
#define HBAL_STUDY_OUTCOME_LINES_H_

#include <string>
#include <vector>

#include "study/run_folder.h"

namespace hbal {

// the first line "NAME: passed" or "NAME: FAILED", the others indented by two spaces
std::vector<std::string> OutcomeLines(const RunOutcome& outcome);

}  // namespace hbal

#endif  // HBAL_STUDY_OUTCOME_LINES_H_
