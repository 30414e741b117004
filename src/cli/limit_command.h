// hbal limit: the largest value of one scenario key (a push's force, say) that the robot
// survives, by bisection between a value it survives and one it does not.
#ifndef HBAL_CLI_LIMIT_COMMAND_H_
#define HBAL_CLI_LIMIT_COMMAND_H_

#include <CLI/CLI.hpp>

#include "scenario/simulation.h"

namespace hbal {

// survived: never fell, and the com's capture point never left the support polygon (which
// tells a run on its way down before its duration ends)
bool Survived(const RunResult& result);

// the exit code goes to *exit_code: 0 once the limit is bracketed to the tolerance
void AddLimitCommand(CLI::App& app, int* exit_code);

}  // namespace hbal

#endif  // HBAL_CLI_LIMIT_COMMAND_H_
