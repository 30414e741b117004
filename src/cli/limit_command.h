// hbal limit: the largest value of one scenario key (a push's force, say) that the robot
// survives, by bisection between a value it survives and one it does not (study/limit.h).
#ifndef HBAL_CLI_LIMIT_COMMAND_H_
#define HBAL_CLI_LIMIT_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

// the exit code goes to *exit_code: 0 once the limit is bracketed to the tolerance
void AddLimitCommand(CLI::App& app, int* exit_code);

}  // namespace hbal

#endif  // HBAL_CLI_LIMIT_COMMAND_H_
