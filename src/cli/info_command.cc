#include "cli/info_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "cli/names.h"
#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/robot.h"

namespace hbal {
namespace {

struct InfoOptions {
  std::string mjcf;
  std::string contacts;
  std::string pose = "default";
};

void RunInfo(const InfoOptions& options) {
  Robot robot = Robot::Load(options.mjcf);
  const mjModel* m = robot.model();
  std::printf("mjcf %s\n", options.mjcf.c_str());
  std::printf("nq %d\nnv %d\nnu %d\n", m->nq, m->nv, m->nu);
  std::printf("mass %.3f\n", robot.TotalMass());
  std::printf("bodies %d:", m->nbody - 1);
  for (const std::string& name : robot.BodyNames()) std::printf(" %s", name.c_str());
  std::printf("\n");
  std::printf("keyframes:");
  for (const std::string& name : robot.KeyframeNames()) std::printf(" %s", name.c_str());
  std::printf("\n");
  if (options.contacts.empty()) return;

  std::vector<int> bodies = robot.BodyIds(SplitNames(options.contacts));
  Eigen::VectorXd qpos = robot.PoseQpos(options.pose);
  ConstrainedDynamics dyn = ComputeConstrainedDynamics(
      m, robot.data(), qpos, Eigen::VectorXd::Zero(m->nv), bodies, DynamicsTerms::kPhiOnly);
  std::printf("pose %s\n", options.pose.c_str());
  std::printf("contacts %s\n", options.contacts.c_str());
  std::printf("constraints %d\n", static_cast<int>(dyn.Jc.rows()));
  std::printf("rank %d\n", SymmetricRank(dyn.Phi));
  ContactTorque hold = ComputeHoldingTorque(m, robot.data(), qpos, bodies);
  std::printf("tau0_norm %.4f\n", hold.tau.norm());
  std::printf("tau0_residual %.3g\n", hold.acceleration_residual);
  std::printf("tau0_min_corner_fz %.3f\n", hold.min_normal_force);
  std::printf("tau0_floor_can_hold %s\n", hold.FloorCanHold() ? "yes" : "no");
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand("info", "print a model's sizes, bodies and constrained rank");
  info->add_option("mjcf", options->mjcf, "MJCF model file")->required();
  info->add_option("--contacts", options->contacts,
                   "comma-separated contact bodies (6 constraints each)");
  info->add_option("--pose", options->pose, "keyframe name, or 'default' for qpos0");
  info->callback([options] { RunInfo(*options); });
}

}  // namespace hbal
