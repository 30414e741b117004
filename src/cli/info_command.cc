#include "cli/info_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/info_printing.h"
#include "cli/options.h"
#include "cli/pose_options.h"
#include "model/actuators.h"
#include "model/contact_bodies.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "model/util/names.h"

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
  if (options.floor != "auto" && options.floor != "none") {
    throw Error("info: --floor must be auto or none, not '" + options.floor + "'");
  }
  LoadedRobot loaded = LoadRobotWithFloor(
      options.mjcf, options.floor == "auto" ? FloorMode::kAuto : FloorMode::kNone);
  Robot& robot = loaded.robot;
  if (options.actuators == "torque") {
    loaded.motors_made = ConvertServosToMotors(robot.mutable_model());
  }
  PrintModel(options, loaded);
  std::fflush(stdout);
  // no --contacts: the model's feet, found from its tree; a model without two (an arm, a robot
  // lying down) is still described, unless what was asked needs them
  std::vector<std::string> contacts;
  std::string how;
  try {
    contacts = NamedOrFoundContacts(robot, SplitNames(options.contacts), &how);
  } catch (const Error& e) {
    const bool needed = !options.push_body.empty() || options.pose.HasIkTarget() ||
                        options.pose.IsStand() || !options.save_pose.empty() ||
                        !options.pose.qpos_file.empty();
    if (needed) throw;
    std::printf("contacts none found (%s)\n", e.what());
    PrintRoles(robot, {}, options.pose);
    CheckEqualityConstraints(robot.model(), robot.path());
    return;
  }
  if (!how.empty()) std::printf("contacts_found %s: %s\n", JoinNames(contacts).c_str(), how.c_str());
  const std::vector<int> bodies = robot.BodyIds(contacts);
  PrintRoles(robot, bodies, options.pose);
  CheckEqualityConstraints(robot.model(), robot.path());
  // feet found and no pose asked: the pose's part only where they stand on the floor in qpos0
  const bool default_pose = options.pose.pose == "default" && options.pose.qpos_file.empty() &&
                            !options.pose.HasIkTarget();
  if (!how.empty() && default_pose) {
    try {
      CheckPoseContacts(robot, robot.PoseQpos("default"), bodies, options.pose);
    } catch (const Error& e) {
      if (!options.push_body.empty()) throw;
      std::printf("pose default: not standing (%s)\n", e.what());
      return;
    }
  }
  PrintPose(options, robot, bodies, contacts);
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand(
      "info", "print a model's sizes, bodies, constrained rank and support margins");
  info->add_option("mjcf", options->mjcf, "MJCF model file")->required();
  info->add_option("--contacts", options->contacts,
                   "comma-separated contact bodies (6 constraints each; default: the model's "
                   "feet, the lowest body with collision geoms of each leg)");
  info->add_option("--actuators", options->actuators,
                   "model (default) or torque: the position and velocity servos made motors")
      ->check(CLI::IsMember({"model", "torque"}));
  AddPoseOptions(info, &options->pose);
  info->add_option("--push", options->push_body,
                   "body pushed: print the ankle-strategy bound on a push there");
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
