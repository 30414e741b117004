#include "render/modes_figure.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "model/robot.h"
#include "model/util/error.h"
#include "render/figure_geometry.h"

namespace hbal {
namespace {

constexpr int kPanels = 8;  // the paper's eight most relevant modes

}  // namespace

void RenderModesFigure(const ReducedModel& model, const std::string& png) {
  Robot robot = Robot::Load(model.mjcf);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  if (model.qpos0.size() != m->nq) throw Error(model.mjcf + ": the model has another nq");
  mju_copy(d->qpos, model.qpos0.data(), m->nq);
  mj_kinematics(m, d);

  nlohmann::json figure;
  figure["skeleton"] = SkeletonSegments(m, d);
  const int panels = std::min(model.k, kPanels);
  for (int i = 0; i < panels; ++i) {
    nlohmann::json panel;
    char title[96];
    std::snprintf(title, sizeof(title), "mode %d, sigma %.3g", i + 1, model.Sigma[i]);
    panel["title"] = title;
    AddModeLines(m, d, model.U.col(i), &panel);
    figure["panels"].push_back(panel);
  }
  DrawFigure("plot_modes.py", figure, png);
}

}  // namespace hbal
