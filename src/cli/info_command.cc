#include "cli/info_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/info_printing.h"
#include "cli/options.h"
#include "cli/pose_options.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/robot.h"
#include "model/util/error.h"

namespace hbal {
namespace {

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// prints what it can in order; the first step that fails ends it with its error, which says
// what to add (a sole, a floor, a pose)
void RunInfo(const InfoOptions& options) {
  if (!(options.push_duration > 0) || !std::isfinite(options.push_duration)) {
    throw Error("info: --push-duration must be a positive number of seconds, not " +
                FormatNumber(options.push_duration));
  }
  if (options.contacts.empty()) {
    if (!options.push_body.empty()) throw Error("info: --push needs --contacts");
    if (options.pose.HasIkTarget() || options.pose.IsStand()) {
      throw Error("info: a pose ik target needs --contacts, the bodies it keeps fixed");
    }
    // the pose is read, printed and saved with the contacts only: never ignored silently
    if (!options.pose.qpos_file.empty()) throw Error("info: --qpos-file needs --contacts");
    if (!options.save_pose.empty()) throw Error("info: --save-pose needs --contacts");
  }
  if (options.floor != "auto" && options.floor != "none") {
    throw Error("info: --floor must be auto or none, not '" + options.floor + "'");
  }
  LoadedRobot loaded = LoadRobotWithFloor(
      options.mjcf, options.floor == "auto" ? FloorMode::kAuto : FloorMode::kNone);
  Robot& robot = loaded.robot;
  PrintModel(options, robot, loaded.floor_added);
  std::fflush(stdout);
  const std::vector<std::string> contacts = SplitNames(options.contacts);
  const std::vector<int> bodies = robot.BodyIds(contacts);
  PrintRoles(robot, bodies, options.pose);
  CheckEqualityConstraints(robot.model(), robot.path());
  if (options.contacts.empty()) return;
  PrintPose(options, robot, bodies, contacts);
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand(
      "info", "print a model's sizes, bodies, constrained rank and support margins");
  info->add_option("mjcf", options->mjcf, "MJCF model file")->required();
  info->add_option("--contacts", options->contacts,
                   "comma-separated contact bodies (6 constraints each)");
  AddPoseOptions(info, &options->pose);
  info->add_option("--push", options->push_body,
                   "body pushed: print the ankle-strategy bound on a push there (with --contacts)");
  info->add_option("--push-point", options->push_point, "x,y,z in the body's frame (m); its com")
      ->delimiter(',')
      ->expected(3);
  info->add_option("--push-direction", options->push_direction, "x,y in the world (default 1,0)")
      ->delimiter(',')
      ->expected(2);
  info->add_option("--push-duration", options->push_duration, "how long the push lasts (s)");
  info->add_option("--floor", options->floor,
                   "auto: add a floor when the model has none (default); none: never");
  info->add_option("--save-pose", options->save_pose,
                   "write the pose (--pose, generated or not) as a json qpos file");
  info->callback([options] { RunInfo(*options); });
}

}  // namespace hbal
