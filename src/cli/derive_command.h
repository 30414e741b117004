// hbal derive: a reduced model from an mjcf, a pose and a contact set, to MODEL.json.
#ifndef HBAL_CLI_DERIVE_COMMAND_H_
#define HBAL_CLI_DERIVE_COMMAND_H_

#include <CLI/CLI.hpp>

namespace hbal {

void AddDeriveCommand(CLI::App& app);

}  // namespace hbal

#endif  // HBAL_CLI_DERIVE_COMMAND_H_
