// a floor for robots whose model has none: the robot file included by a small wrapper mjcf that
// adds a plane (mujoco 2.2 composes models only by <include>; it has no model editing api).
#ifndef HBAL_MODEL_FLOOR_H_
#define HBAL_MODEL_FLOOR_H_

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/robot.h"

namespace hbal {

// auto: add a floor when the model has none; none: never
enum class FloorMode { kAuto, kNone };

// the name of the plane geom the wrapper adds
constexpr const char* kAddedFloorName = "hbal_floor";

// whether the world body has a plane geom that can collide, normal up
bool HasFloor(const mjModel* m);

// the wrapper's text: the robot file (by its file name: the wrapper stands in its folder)
// included, then a plane at z = 0 in the world body
std::string FloorWrapperXml(const std::string& robot_file_name);

struct LoadedRobot {
  Robot robot;
  bool floor_added = false;
  std::vector<std::string> motors_made;  // the servos made motors (model/actuators.h), by name
};

// the robot of an mjcf file, with a floor added when mode is auto and it has none. the wrapper
// is held in memory under a name in the robot's folder, so that the robot's relative meshdir,
// texturedir and file paths resolve as they do when the robot is loaded alone, and nothing is
// written there (the folder may be read-only). options: the robot's file without textures; an
// included robot (a floor added) keeps them
LoadedRobot LoadRobotWithFloor(const std::string& mjcf_path, FloorMode mode,
                               const LoadOptions& options = {});

}  // namespace hbal

#endif  // HBAL_MODEL_FLOOR_H_
