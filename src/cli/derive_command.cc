#include "cli/derive_command.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/names.h"
#include "cli/pose_options.h"
#include "model/error.h"
#include "model/robot.h"
#include "reduction/model_io.h"
#include "reduction/reduced_model.h"

namespace hbal {
namespace {

struct DeriveArgs {
  std::string mjcf;
  PoseOptions pose;
  std::string contacts;
  int order = 0;
  std::string method = "sampled";
  bool largest = false;
  int samples = SamplingOptions().samples;
  double magnitude = SamplingOptions().magnitude;
  uint64_t seed = SamplingOptions().seed;
  std::string output;
};

void RunDerive(const DeriveArgs& args) {
  Robot robot = Robot::Load(args.mjcf);
  DeriveOptions options;
  options.contacts = SplitNames(args.contacts);
  Eigen::VectorXd qpos0 = ResolvePoseOptions(robot, args.pose, options.contacts);
  options.order = args.order;
  options.method = args.method == "analytic" ? TermsMethod::kAnalytic : TermsMethod::kSampled;
  options.selection = args.largest ? ModeSelection::kLargestSigma : ModeSelection::kSmallestSigma;
  options.sampling.samples = args.samples;
  options.sampling.magnitude = args.magnitude;
  options.sampling.seed = args.seed;
  ReducedModel model = DeriveReducedModel(robot, qpos0, options);
  SaveReducedModel(model, args.output);
  std::printf("wrote %s: k %d of rank %d, method %s, "
              "|G_sampled - G_analytic| / |G_analytic| %.3g\n",
              args.output.c_str(), model.k, model.rank, model.method.c_str(),
              model.G_relative_difference);
  if (!model.tau0_floor_can_hold) {
    std::printf("warning: tau0 implies corner forces that pull on a sole or slip\n");
  }
}

}  // namespace

void AddDeriveCommand(CLI::App& app) {
  auto args = std::make_shared<DeriveArgs>();
  CLI::App* derive = app.add_subcommand("derive", "derive a k-DOF linear model (paper III)");
  derive->add_option("mjcf", args->mjcf, "MJCF model file")->required();
  AddPoseOptions(derive, &args->pose);
  derive->add_option("--contacts", args->contacts, "comma-separated contact bodies")->required();
  derive->add_option("--order,-k", args->order, "k, the number of modes kept")->required();
  derive->add_option("--method", args->method, "how G and C are computed")
      ->check(CLI::IsMember({"sampled", "analytic"}));
  derive->add_flag("--largest", args->largest, "keep the k largest singular values instead");
  derive->add_option("--samples", args->samples, "N sample poses for G and C (even, >= 2k)");
  derive->add_option("--magnitude", args->magnitude, "sample standard deviation (rad or m)");
  derive->add_option("--seed", args->seed, "sampling seed");
  derive->add_option("-o,--output", args->output, "MODEL.json to write")->required();
  derive->callback([args] { RunDerive(*args); });
}

}  // namespace hbal
