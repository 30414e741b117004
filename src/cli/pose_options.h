// the pose options that hbal info and hbal derive share (model/pose/named_pose.h).
#ifndef HBAL_CLI_POSE_OPTIONS_H_
#define HBAL_CLI_POSE_OPTIONS_H_

#include <CLI/CLI.hpp>

#include "model/pose/named_pose.h"

namespace hbal {

// --pose, --qpos-file, --com-shift, --torso-pitch, --knee-bend, --torso, --knees
void AddPoseOptions(CLI::App* command, PoseOptions* options);

}  // namespace hbal

#endif  // HBAL_CLI_POSE_OPTIONS_H_
