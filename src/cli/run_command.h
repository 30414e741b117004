// hbal run and hbal check: run scenario files and judge them.
#ifndef HBAL_CLI_RUN_COMMAND_H_
#define HBAL_CLI_RUN_COMMAND_H_

#include <string>

#include <CLI/CLI.hpp>

namespace hbal {

// the exit code goes to *exit_code: 0 iff every expectation passed
void AddRunCommand(CLI::App& app, int* exit_code);
void AddCheckCommand(CLI::App& app, int* exit_code);

// throws Error "run: --out is empty: name an output folder" when the option was given as ''
void RequireNonEmpty(const std::string& command, const CLI::Option& option,
                     const std::string& value);

}  // namespace hbal

#endif  // HBAL_CLI_RUN_COMMAND_H_
