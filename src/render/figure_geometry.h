// the geometry the matplotlib figures draw, as json: a pose's skeleton and a mode's lines along
// the joint axes; and the step that hands it to a plot script in tools/.
#ifndef HBAL_RENDER_FIGURE_GEOMETRY_H_
#define HBAL_RENDER_FIGURE_GEOMETRY_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

namespace hbal {

// a world point (3 values) as a json array
std::vector<double> Point(const double* p);

// one segment from each body to its parent, the root's to the world left out; at the
// kinematics in d (mj_kinematics done)
nlohmann::json SkeletonSegments(const mjModel* m, const mjData* d);

// a mode (nv) drawn on the pose in d into panel["red"] and panel["green"]: a red line along each
// hinge's axis, red lines about the free joint's axes and green ones along the world axes for
// its linear part, each as long as the mode's element (0.4 m for 1)
void AddModeLines(const mjModel* m, const mjData* d, const Eigen::VectorXd& mode,
                  nlohmann::json* panel);

// writes `figure` to a temporary json beside png and runs tools/SCRIPT GEOMETRY.json PNG
// (ToolsDir, PythonCommand: an argument vector, no shell), which writes png atomically; the
// script's output goes to `log` (appended) or, when empty, to stderr. throws Error naming png,
// the script and how it exited when it fails
void DrawFigure(const std::string& script, const nlohmann::json& figure, const std::string& png,
                const std::string& log = "");

}  // namespace hbal

#endif  // HBAL_RENDER_FIGURE_GEOMETRY_H_
