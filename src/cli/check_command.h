// hbal check: run several scenario files and print a table of their verdicts.
#ifndef HBAL_CLI_CHECK_COMMAND_H_
#define HBAL_CLI_CHECK_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

// the exit code goes to *exit_code: 0 iff every scenario passed
void AddCheckCommand(CLI::App& app, int* exit_code);

}  // namespace hbal

#endif  // HBAL_CLI_CHECK_COMMAND_H_
