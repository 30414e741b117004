#include "cli/derive_command.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/names.h"
#include "model/error.h"
#include "model/pose_ik.h"
#include "model/robot.h"
#include "reduction/model_io.h"
#include "reduction/reduced_model.h"

namespace hbal {
namespace {

struct DeriveArgs {
  std::string mjcf;
  std::string pose = "default";
  std::string qpos_file;
  std::string contacts;
  int order = 0;
  std::string method = "sampled";
  bool largest = false;
  int samples = SamplingOptions().samples;
  double magnitude = SamplingOptions().magnitude;
  uint64_t seed = SamplingOptions().seed;
  std::string output;
  // a pose generated from --pose with the contacts fixed
  std::vector<double> com_shift;
  double torso_pitch = 0;
  double knee_bend = 0;
};

Eigen::VectorXd ReadQposFile(const std::string& path, int nq) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open file");
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(path + ": not valid json: " + e.what());
  }
  if (!value.is_array() || static_cast<int>(value.size()) != nq) {
    throw Error(path + ": must be a json array of nq = " + std::to_string(nq) + " numbers");
  }
  Eigen::VectorXd qpos(nq);
  for (int i = 0; i < nq; ++i) {
    // nlohmann reads NaN as null: both are refused here
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      throw Error(path + ": entry " + std::to_string(i) + " is not a finite number");
    }
    qpos[i] = value[i].get<double>();
  }
  return qpos;
}

void RunDerive(const DeriveArgs& args) {
  Robot robot = Robot::Load(args.mjcf);
  Eigen::VectorXd qpos0 = args.qpos_file.empty() ? robot.PoseQpos(args.pose)
                                                 : ReadQposFile(args.qpos_file, robot.nq());
  DeriveOptions options;
  options.contacts = SplitNames(args.contacts);
  if (!args.com_shift.empty() || args.torso_pitch != 0 || args.knee_bend != 0) {
    if (!args.qpos_file.empty()) throw Error("--qpos-file cannot take a pose ik target");
    PoseSpec spec;
    spec.from = args.pose;
    if (!args.com_shift.empty()) {
      if (args.com_shift.size() != 3) throw Error("--com-shift needs three numbers, x,y,z");
      spec.com_shift = Eigen::Vector3d(args.com_shift[0], args.com_shift[1], args.com_shift[2]);
    }
    spec.torso_pitch = args.torso_pitch;
    spec.knee_bend = args.knee_bend;
    spec.fixed = options.contacts;
    qpos0 = SolvePoseIk(robot, spec).qpos;
  }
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
  auto* pose = derive->add_option("--pose", args->pose, "keyframe name, or 'default' for qpos0");
  derive->add_option("--qpos-file", args->qpos_file, "JSON array of nq numbers: the pose")
      ->excludes(pose);
  derive->add_option("--contacts", args->contacts, "comma-separated contact bodies")->required();
  derive->add_option("--order,-k", args->order, "k, the number of modes kept")->required();
  derive->add_option("--method", args->method, "how G and C are computed")
      ->check(CLI::IsMember({"sampled", "analytic"}));
  derive->add_flag("--largest", args->largest, "keep the k largest singular values instead");
  derive->add_option("--samples", args->samples, "N sample poses for G and C (even, >= 2k)");
  derive->add_option("--magnitude", args->magnitude, "sample standard deviation (rad or m)");
  derive->add_option("--seed", args->seed, "sampling seed");
  derive->add_option("--com-shift", args->com_shift,
                     "generate the pose: --pose with the com moved by x,y,z (m), trunk upright")
      ->delimiter(',')
      ->expected(3);
  derive->add_option("--torso-pitch", args->torso_pitch,
                     "generate the pose: the chest bent forward by this angle (rad), com held");
  derive->add_option("--knee-bend", args->knee_bend,
                     "generate the pose: both knees bent by this angle more (rad), com held");
  derive->add_option("-o,--output", args->output, "MODEL.json to write")->required();
  derive->callback([args] { RunDerive(*args); });
}

}  // namespace hbal
