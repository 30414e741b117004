#include "cli/modes_figure.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/error.h"
#include "model/robot.h"
#include "scenario/report.h"

namespace hbal {
namespace {

constexpr int kPanels = 8;            // the paper's eight most relevant modes
constexpr double kMetresPerUnit = 0.4;  // a line for an element of 1

std::vector<double> Point(const double* p) { return {p[0], p[1], p[2]}; }

}  // namespace

void RenderModesFigure(const ReducedModel& model, const std::string& png) {
  Robot robot = Robot::Load(model.mjcf);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  if (model.qpos0.size() != m->nq) throw Error(model.mjcf + ": the model has another nq");
  mju_copy(d->qpos, model.qpos0.data(), m->nq);
  mj_kinematics(m, d);

  nlohmann::json figure;
  for (int b = 2; b < m->nbody; ++b) {
    figure["skeleton"].push_back({Point(d->xpos + 3 * m->body_parentid[b]), Point(d->xpos + 3 * b)});
  }
  const int panels = std::min(model.k, kPanels);
  for (int i = 0; i < panels; ++i) {
    nlohmann::json panel;
    char title[96];
    std::snprintf(title, sizeof(title), "mode %d, sigma %.3g", i + 1, model.Sigma[i]);
    panel["title"] = title;
    for (int j = 0; j < m->njnt; ++j) {
      const int dof = m->jnt_dofadr[j];
      const double* anchor = d->xanchor + 3 * j;
      if (m->jnt_type[j] == mjJNT_FREE) {
        // linear components along the world axes (green), angular about the root's axes (red)
        const double* rotation = d->xmat + 9 * m->jnt_bodyid[j];
        for (int axis = 0; axis < 3; ++axis) {
          std::vector<double> linear = Point(anchor), angular = Point(anchor);
          linear[axis] += kMetresPerUnit * model.U(dof + axis, i);
          for (int r = 0; r < 3; ++r) {
            angular[r] += kMetresPerUnit * model.U(dof + 3 + axis, i) * rotation[3 * r + axis];
          }
          panel["green"].push_back({Point(anchor), linear});
          panel["red"].push_back({Point(anchor), angular});
        }
      } else if (m->jnt_type[j] == mjJNT_HINGE) {
        std::vector<double> end = Point(anchor);
        for (int r = 0; r < 3; ++r) end[r] += kMetresPerUnit * model.U(dof, i) * d->xaxis[3 * j + r];
        panel["red"].push_back({Point(anchor), end});
      }
    }
    figure["panels"].push_back(panel);
  }
  const std::string json_path = png + ".json.tmp";
  WriteFileAtomically(json_path, figure.dump());
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = std::string(python) + " '" + HBAL_TOOLS_DIR + "/plot_modes.py' '" +
                              json_path + "' '" + png + "'";
  const int status = std::system(command.c_str());
  std::remove(json_path.c_str());
  if (status != 0) throw Error(png + ": the modes figure could not be drawn (tools/plot_modes.py)");
}

}  // namespace hbal
