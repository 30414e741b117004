#include "cli/limit_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "cli/options.h"
#include "cli/printing.h"
#include "model/util/error.h"
#include "study/limit.h"

namespace hbal {
namespace {

// a row per run as it ends, then the bracket
void RunLimit(LimitRequest request) {
  std::printf("%-16s %-9s %8s %8s %8s\n", "value", "result", "fall_s", "xi_out_s", "tilt");
  request.on_run = [](const std::string& value, const RunOutcome& outcome, bool survived) {
    const RunResult& r = outcome.result;
    const std::string fall = TimeOrDash(r.fell ? r.fall_time : -1);
    const std::string outside = TimeOrDash(r.capture_outside_time);
    std::printf("%-16s %-9s %8s %8s %8.4f\n", value.c_str(), survived ? "survives" : "fails",
                fall.c_str(), outside.c_str(), r.foot_tilt_max);
    std::fflush(stdout);
  };
  const LimitResult limit = FindLimit(request);
  if (limit.low_fails) {
    throw Error("limit: the robot does not survive LOW = " + FormatLimitValue(request.low));
  }
  if (limit.high_survives) {
    throw Error("limit: the robot survives HIGH = " + FormatLimitValue(request.high));
  }
  std::printf("largest survived %s, fails at %s\n", FormatLimitValue(limit.survived).c_str(),
              FormatLimitValue(limit.fails).c_str());
}

}  // namespace

void AddLimitCommand(CLI::App& app, int* exit_code) {
  auto request = std::make_shared<LimitRequest>();
  CLI::App* limit = app.add_subcommand(
      "limit", "bisect one key for the largest value the robot survives (never fell, capture "
               "point inside the support polygon)");
  limit->add_option("scenario", request->scenario, "scenario YAML file")->required();
  limit->add_option("assignment", request->assignment,
                    "KEY=TEMPLATE, {} standing for the value, e.g. 'pushes.0.force=[{}, 0, 0]'")
      ->required();
  limit->add_option("low", request->low, "a value the robot survives")->required();
  limit->add_option("high", request->high, "a value it does not")->required();
  limit->add_option("--tolerance", request->tolerance, "stop when HIGH - LOW is this (default 1)");
  limit->add_option("--set", request->overrides, "KEY=VALUE set in every run first, as for run")
      ->allow_extra_args(false);
  CLI::Option* root =
      limit->add_option("--out-root", request->out_root,
                        "run i goes to OUT_ROOT/NAME_limit/VALUE (default renders)");
  limit->callback([request, exit_code, root] {
    RequireNonEmpty("limit", *root, request->out_root);
    RunLimit(*request);
    *exit_code = 0;
  });
}

}  // namespace hbal
