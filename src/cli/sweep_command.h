// hbal sweep: one scenario rerun with one key set to each of several values, as a table.
#ifndef HBAL_CLI_SWEEP_COMMAND_H_
#define HBAL_CLI_SWEEP_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

// the exit code goes to *exit_code: 0 when every run ran (their expectations are in the table)
void AddSweepCommand(CLI::App& app, int* exit_code);

}  // namespace hbal

#endif  // HBAL_CLI_SWEEP_COMMAND_H_
