#include "cli/derive_command.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cli/options.h"
#include "cli/pose_options.h"
#include "model/actuators.h"
#include "model/contact_bodies.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "model/util/names.h"
#include "model/util/utf8.h"
#include "reduction/model_io.h"
#include "reduction/reduced_model.h"
#include "scenario/scenario.h"

namespace hbal {
namespace {

struct DeriveArgs {
  std::string mjcf;
  PoseOptions pose;
  std::string contacts;
  int order = 0;
  std::string method = "sampled";
  bool largest = false;
  int samples = 0;
  bool samples_given = false;  // else DefaultSamples(order)
  bool pose_given = false;     // --pose or --qpos-file, else the model's qpos0 (said so)
  double magnitude = SamplingOptions().magnitude;
  std::string seed = std::to_string(SamplingOptions().seed);  // checked by ParseSeed
  std::string output;
  std::string floor = "auto";
  std::string actuators = "model";
};

// a sampling seed: digits only, within uint64 (CLI11 would wrap -1 and clamp 1e30)
uint64_t ParseSeed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long seed = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE) {
    throw Error("derive: --seed must be an integer >= 0 (at most 2^64 - 1), not '" + text + "'");
  }
  return seed;
}

void RunDerive(const DeriveArgs& args) {
  if (args.output.empty()) throw Error("derive: -o is empty: name a file");
  const uint64_t seed = ParseSeed(args.seed);
  if (args.samples_given && args.samples > kMaxSamples) {
    throw Error("derive: --samples must be at most " + std::to_string(kMaxSamples));
  }
  // MODEL.json holds the path: json is utf-8
  if (!IsValidUtf8(args.mjcf)) throw Error(args.mjcf + ": the path is not valid UTF-8");
  LoadedRobot loaded = LoadRobotWithFloor(
      args.mjcf, args.floor == "none" ? FloorMode::kNone : FloorMode::kAuto);
  Robot& robot = loaded.robot;
  if (loaded.floor_added) std::printf("floor added: %s has none\n", args.mjcf.c_str());
  if (args.actuators == "torque") ConvertServosToMotors(robot.mutable_model());
  CheckEqualityConstraints(robot.model(), robot.path());
  DeriveOptions options;
  std::string how;
  options.contacts = NamedOrFoundContacts(robot, SplitNames(args.contacts), &how);
  if (!how.empty()) {
    std::printf("contacts found: %s (%s)\n", JoinNames(options.contacts).c_str(), how.c_str());
  }
  if (!args.pose_given) std::printf("pose default: the model's qpos0 (no --pose or --qpos-file)\n");
  Eigen::VectorXd qpos0 = ResolvePoseOptions(robot, args.pose, options.contacts);
  CheckPoseContacts(robot, qpos0, robot.BodyIds(options.contacts), args.pose);
  options.order = args.order;
  options.method = args.method == "analytic" ? TermsMethod::kAnalytic : TermsMethod::kSampled;
  options.selection = args.largest ? ModeSelection::kLargestSigma : ModeSelection::kSmallestSigma;
  options.sampling.samples = args.samples_given ? args.samples : DefaultSamples(args.order);
  options.sampling.magnitude = args.magnitude;
  options.sampling.seed = seed;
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
  derive->add_option("--contacts", args->contacts,
                     "comma-separated contact bodies (default: the model's feet)");
  derive->add_option("--actuators", args->actuators,
                     "model (default) or torque: the position and velocity servos made motors")
      ->check(CLI::IsMember({"model", "torque"}));
  derive->add_option("--order,-k", args->order, "k, the number of modes kept")->required();
  derive->add_option("--method", args->method, "how G and C are computed")
      ->check(CLI::IsMember({"sampled", "analytic"}));
  derive->add_flag("--largest", args->largest, "keep the k largest singular values instead");
  CLI::Option* samples =
      derive->add_option("--samples", args->samples,
                         "N sample poses for G and C (even, >= 2k; default max(20, 2k + 2))");
  derive->add_option("--magnitude", args->magnitude, "sample standard deviation (rad or m)");
  derive->add_option("--seed", args->seed, "sampling seed (>= 0)");
  derive->add_option("-o,--output", args->output, "MODEL.json to write")->required();
  derive->add_option("--floor", args->floor,
                     "auto: add a floor when the model has none (default); none: never")
      ->check(CLI::IsMember({"auto", "none"}));
  derive->callback([args, samples, derive] {
    args->samples_given = samples->count() > 0;
    args->pose_given = derive->count("--pose") + derive->count("--qpos-file") > 0;
    RunDerive(*args);
  });
}

}  // namespace hbal
