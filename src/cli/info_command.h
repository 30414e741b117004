// hbal info: what a model is, and its constrained rank for a contact set.
#ifndef HBAL_CLI_INFO_COMMAND_H_
#define HBAL_CLI_INFO_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

void AddInfoCommand(CLI::App& app);

}  // namespace hbal

#endif  // HBAL_CLI_INFO_COMMAND_H_
