#include "cli/check_command.h"

#include <memory>
#include <string>
#include <vector>

#include "cli/options.h"
#include "cli/printing.h"
#include "study/check_runs.h"

namespace hbal {

void AddCheckCommand(CLI::App& app, int* exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto render = std::make_shared<bool>(false);
  auto out_root = std::make_shared<std::string>("renders");
  CLI::App* check = app.add_subcommand("check", "run several scenarios and print a table");
  check->add_option("scenarios", *files, "scenario YAML files")->required();
  CLI::Option* root =
      check->add_option("--out-root", *out_root, "outputs go to OUT_ROOT/NAME (default renders)");
  check->add_flag("--render", *render, "also render snapshots and video");
  auto overrides = std::make_shared<std::vector<std::string>>();
  check->add_option("--set", *overrides, "KEY=VALUE, as for run, set in every scenario")
      ->allow_extra_args(false);
  check->callback([files, render, out_root, overrides, exit_code, root] {
    RequireNonEmpty("check", *root, *out_root);
    CheckRequest request;
    request.scenarios = *files;
    request.overrides = *overrides;
    request.render = *render;
    request.out_root = *out_root;
    *exit_code = PrintCheckTable(RunCheck(request)) ? 0 : 1;
  });
}

}  // namespace hbal
