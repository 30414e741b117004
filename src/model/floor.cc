#include "model/floor.h"

#include <filesystem>
#include <fstream>
#include <utility>

#include "model/mujoco_compat.h"
#include "model/util/error.h"
#include "model/util/xml_escape.h"

namespace hbal {

bool HasFloor(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_PLANE) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    if (mat[8] > 1 - 1e-9) return true;
  }
  return false;
}

std::string FloorWrapperXml(const std::string& robot_file_name) {
  return "<mujoco model=\"floor added by hbal\">\n"
         "  <include file=\"" + XmlEscape(robot_file_name) + "\"/>\n"
         "  <worldbody>\n"
         "    <geom name=\"" + std::string(kAddedFloorName) +
         "\" type=\"plane\" size=\"0 0 1\" rgba=\"0.5 0.5 0.5 1\"/>\n"
         "  </worldbody>\n"
         "</mujoco>\n";
}

LoadedRobot LoadRobotWithFloor(const std::string& mjcf_path, FloorMode mode,
                               const LoadOptions& options) {
  Robot robot = Robot::Load(mjcf_path, options);
  if (mode == FloorMode::kNone || HasFloor(robot.model())) return {std::move(robot), false, {}};
  const std::filesystem::path path = std::filesystem::absolute(mjcf_path).lexically_normal();
  // in the robot's folder, under a name no file there has
  std::filesystem::path wrapper = path.parent_path() / "hbal_floor_wrapper.xml";
  for (int i = 1; std::filesystem::exists(wrapper); ++i) {
    wrapper = path.parent_path() / ("hbal_floor_wrapper_" + std::to_string(i) + ".xml");
  }
  // mujoco 2.2 holds virtual file names of up to 1000 characters
  if (wrapper.string().size() >= mjcompat::kMaxVfsName) {
    throw Error(mjcf_path + ": the folder's path is too long (" +
                std::to_string(wrapper.string().size()) + " characters) to add a floor; add a "
                "plane geom to the model, or set floor: none");
  }
  Robot wrapped = Robot::FromXml(FloorWrapperXml(path.filename().string()), mjcf_path,
                                 wrapper.string());
  return {std::move(wrapped), true, {}};
}

}  // namespace hbal
