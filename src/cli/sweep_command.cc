#include "cli/sweep_command.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/options.h"
#include "cli/printing.h"
#include "model/util/error.h"
#include "study/sweep.h"

namespace hbal {
namespace {

struct SweepRequest {
  std::string scenario;
  std::string assignment;  // KEY=TEMPLATE
  std::vector<std::string> values;
  std::vector<std::string> overrides;  // --set, applied before the swept one
  std::string out_root = "renders";
};

void RunSweep(const SweepRequest& request) {
  if (request.values.empty()) throw Error("sweep: no values to set");
  for (const std::string& value : request.values) {
    if (value.rfind("--", 0) == 0) throw Error("sweep: unknown option '" + value + "'");
  }
  // every assignment is checked before the first run
  for (const std::string& value : request.values) FillTemplate(request.assignment, value);
  std::printf("%-16s %-7s %-5s %8s %8s %9s %9s %8s %9s %8s %7s\n", "value", "result", "fell",
              "fall_s", "xi_out_s", "q_max", "final_q", "tilt", "com_err", "fidelity", "failed");
  for (const std::string& value : request.values) {
    const RunOutcome o = RunWithValue(request.scenario, request.overrides, request.assignment,
                                      value, request.out_root, "_sweep");
    const RunResult& r = o.result;
    // "-": no fall; the capture point never left the support polygon; no reduced motion
    const std::string fall = TimeOrDash(r.fell ? r.fall_time : -1);
    const std::string outside = TimeOrDash(r.capture_outside_time);
    char fidelity[16] = "-";
    if (r.fidelity_overall >= 0) {
      std::snprintf(fidelity, sizeof(fidelity), "%.3f", r.fidelity_overall);
    }
    std::printf("%-16s %-7s %-5s %8s %8s %9.4g %9.4g %8.4f %9.4g %8s %7d\n", value.c_str(),
                o.passed ? "passed" : "FAILED", r.fell ? "yes" : "no", fall.c_str(),
                outside.c_str(), r.q_max, r.final_q, r.foot_tilt_max, r.final_com_error,
                fidelity, r.failed_solves);
    std::fflush(stdout);
  }
}

}  // namespace

void AddSweepCommand(CLI::App& app, int* exit_code) {
  auto request = std::make_shared<SweepRequest>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "rerun a scenario with one key set to each value and print a table");
  sweep->add_option("scenario", request->scenario, "scenario YAML file")->required();
  sweep->add_option("assignment", request->assignment,
                    "KEY=TEMPLATE, {} standing for each value, e.g. "
                    "'pushes.0.force=[{}, 0, 0]'")
      ->required();
  // the values are the arguments left over, one each: a CLI11 vector option would split a YAML
  // list such as [1, 2] into its items
  sweep->allow_extras();
  sweep->footer("VALUES: the values, in order, one argument each");
  sweep->add_option("--set", request->overrides, "KEY=VALUE set in every run first, as for run")
      ->allow_extra_args(false)
      ->expected(1, 1 << 20);
  CLI::Option* root =
      sweep->add_option("--out-root", request->out_root,
                        "run i goes to OUT_ROOT/NAME_sweep/VALUE (default renders)");
  sweep->callback([sweep, request, exit_code, root] {
    RequireNonEmpty("sweep", *root, request->out_root);
    request->values = sweep->remaining();
    RunSweep(*request);
    *exit_code = 0;
  });
}

}  // namespace hbal
