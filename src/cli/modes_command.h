// hbal modes: what each mode of a reduced model does physically.
#ifndef HBAL_CLI_MODES_COMMAND_H_
#define HBAL_CLI_MODES_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

void AddModesCommand(CLI::App& app);

}  // namespace hbal

#endif  // HBAL_CLI_MODES_COMMAND_H_
