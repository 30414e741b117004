#include "cli/options.h"

#include <sstream>

#include "model/util/error.h"
#include "render/tools_dir.h"

namespace hbal {

std::vector<std::string> SplitNames(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream stream(list);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

void RequireNonEmpty(const std::string& command, const CLI::Option& option,
                     const std::string& value) {
  if (option.count() > 0 && value.empty()) {
    throw Error(command + ": " + option.get_name() +
                " is empty: name an output folder");
  }
}

void CheckSetOptions(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({})) {
    CLI::Option* set = command->get_option_no_throw("--set");
    if (set == nullptr) continue;
    // `--set --out X` took --out as the value and then called X unexpected
    set->check(CLI::Validator(
        [](const std::string& value) -> std::string {
          if (value.empty() || value[0] != '-') return "";  // the scenario's reader checks it
          return "'" + value + "' is an option, not KEY=VALUE (give --set its KEY=VALUE)";
        },
        ""));
  }
}

void AddToolsDirOption(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({})) {
    const std::string& name = command->get_name();
    if (name != "run" && name != "check" && name != "modes") continue;
    // a folder without the scripts is an error now, not a warning after the run
    command->add_option_function<std::string>(
        "--tools-dir",
        [](const std::string& dir) {
          if (dir.empty()) throw Error("--tools-dir is empty: name the folder of the plot scripts");
          SetToolsDir(dir);
          try {
            ToolScript("plot_run.py");
          } catch (const Error&) {
            throw Error("--tools-dir " + dir + ": no plot_run.py there (the folder of tools/*.py)");
          }
        },
        "folder of the plot scripts (default: HBAL_TOOLS_DIR, else tools/ beside the binary, "
        "../share/humanoid-balance/tools, ../tools)");
  }
}

}  // namespace hbal
