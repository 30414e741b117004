#include "cli/run_command.h"

#include <memory>

#include "cli/options.h"
#include "cli/printing.h"
#include "study/run_folder.h"

namespace hbal {

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto request = std::make_shared<RunRequest>();
  auto no_render = std::make_shared<bool>(false);
  auto no_plots = std::make_shared<bool>(false);
  CLI::App* run = app.add_subcommand("run", "run a scenario and judge its expectations");
  run->add_option("scenario", request->scenario, "scenario YAML file")->required();
  CLI::Option* out = run->add_option("--out", request->out, "output folder (default renders/NAME)");
  run->add_flag("--no-render", *no_render, "skip snapshots, filmstrip and video");
  run->add_flag("--no-plots", *no_plots, "skip the plots");
  run->add_option("--set", request->overrides,
                  "KEY=VALUE: set a key of the scenario (a dot path: duration, "
                  "pushes.0.force, controllers.0.w_c), VALUE in yaml; repeatable")
      ->allow_extra_args(false);
  run->callback([request, no_render, no_plots, exit_code, out] {
    RequireNonEmpty("run", *out, request->out);
    request->render = !*no_render;
    request->plots = !*no_plots;
    RunOutcome outcome = RunScenarioFile(*request);
    PrintOutcome(outcome);
    *exit_code = outcome.passed ? 0 : 1;
  });
}

}  // namespace hbal
