#include "cli/pose_options.h"

namespace hbal {

void AddPoseOptions(CLI::App* command, PoseOptions* options) {
  auto* pose = command->add_option(
      "--pose", options->pose,
      "keyframe name, 'default' for qpos0, or 'stand': soles flat on the floor, knees bent by "
      "--knee-bend (default 0.3 rad), com over the support polygon");
  command->add_option("--qpos-file", options->qpos_file, "JSON array of nq numbers: the pose")
      ->excludes(pose);
  command->add_option("--com-shift", options->com_shift,
                      "generate the pose: --pose with the com moved by x,y,z (m), trunk upright")
      ->delimiter(',')
      ->expected(3);
  command->add_option("--torso-pitch", options->torso_pitch,
                      "generate the pose: the chest bent forward by this angle (rad), com held");
  command->add_option("--knee-bend", options->knee_bend,
                      "generate the pose: both knees bent by this angle more (rad), com held; "
                      "with --pose stand, the stand's knee bend")
      ->each([options](const std::string&) { options->knee_bend_given = true; });
  command->add_option("--torso", options->torso,
                      "the body --torso-pitch bends and a com shift holds upright (default: the "
                      "heaviest body of the base and its children that lead to no contact)");
  command->add_option("--knees", options->knees,
                      "the hinges --knee-bend bends, comma-separated (default: per contact body, "
                      "the nearest lateral hinge above it)")
      ->delimiter(',');
}

}  // namespace hbal
