// hbal run: run a scenario file and judge it.
#ifndef HBAL_CLI_RUN_COMMAND_H_
#define HBAL_CLI_RUN_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

// the exit code goes to *exit_code: 0 iff every expectation passed
void AddRunCommand(CLI::App& app, int* exit_code);

}  // namespace hbal

#endif  // HBAL_CLI_RUN_COMMAND_H_
