// what the commands print of their runs: a run's outcome, the table of hbal check, a time.
#ifndef HBAL_CLI_PRINTING_H_
#define HBAL_CLI_PRINTING_H_

#include <string>
#include <vector>

#include "study/run_folder.h"

namespace hbal {

// the run's verdict, expectations, solver check, joint limits, torque, capture point, pushes
void PrintOutcome(const RunOutcome& outcome);

// a row per run and its failed expectations; true when every run passed
bool PrintCheckTable(const std::vector<RunOutcome>& outcomes);

// a time in s to three decimals for the tables, "-" when negative (never happened)
std::string TimeOrDash(double seconds);

}  // namespace hbal

#endif  // HBAL_CLI_PRINTING_H_
