// what the commands share on the command line: comma-separated names, a folder that must not be
// empty, and --tools-dir.
#ifndef HBAL_CLI_OPTIONS_H_
#define HBAL_CLI_OPTIONS_H_

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hbal {

std::vector<std::string> SplitNames(const std::string& list);

// throws Error "run: --out is empty: name an output folder" when the option was given as ''
void RequireNonEmpty(const std::string& command, const CLI::Option& option,
                     const std::string& value);

// every subcommand's --set refuses a value that is an option: `--set --out X` names the --set
// at fault, not X
void CheckSetOptions(CLI::App& app);

// --tools-dir on the subcommands that draw figures (run, check, modes)
void AddToolsDirOption(CLI::App& app);

}  // namespace hbal

#endif  // HBAL_CLI_OPTIONS_H_
