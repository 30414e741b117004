#include "render/models_figure.h"

#include <algorithm>
#include <string>
#include <vector>

#include "model/contact_surface.h"
#include "model/pose/pose_ik.h"
#include "model/util/error.h"
#include "render/figure_geometry.h"

namespace hbal {

nlohmann::json ModelsFigureGeometry(const Robot& robot, const std::vector<ReducedModel>& models,
                                    const std::vector<std::string>& titles) {
  if (models.empty()) throw Error("models figure: no models");
  if (titles.size() != models.size()) {
    throw Error("models figure: " + std::to_string(titles.size()) + " titles for " +
                std::to_string(models.size()) + " models");
  }
  const mjModel* m = robot.model();
  // the feet of every panel: the bodies any model has contacts on, in body order
  std::vector<int> feet;
  for (const ReducedModel& model : models) {
    for (int body : robot.BodyIds(model.contacts)) {
      if (std::find(feet.begin(), feet.end(), body) == feet.end()) feet.push_back(body);
    }
  }
  std::sort(feet.begin(), feet.end());

  MjDataPtr data = robot.MakeData();
  mjData* d = data.get();
  nlohmann::json figure;
  figure["panels"] = nlohmann::json::array();
  for (size_t i = 0; i < models.size(); ++i) {
    const ReducedModel& model = models[i];
    if (model.qpos0.size() != m->nq || model.U.rows() != m->nv || model.U.cols() < 1) {
      throw Error("models figure: " + titles[i] + ": the model does not fit " + robot.path());
    }
    mju_copy(d->qpos, model.qpos0.data(), m->nq);
    mj_kinematics(m, d);
    mj_comPos(m, d);

    nlohmann::json panel;
    panel["title"] = titles[i];
    panel["skeleton"] = SkeletonSegments(m, d);
    AddModeLines(m, d, model.U.col(0), &panel);
    const Eigen::Vector3d com = CenterOfMass(d);
    panel["com"] = Point(com.data());
    const std::vector<int> contacts = robot.BodyIds(model.contacts);
    for (int body : feet) {
      const ContactSurface sole = FindContactSurface(m, d, body);
      nlohmann::json foot;
      foot["body"] = robot.BodyName(body);
      foot["contact"] = std::find(contacts.begin(), contacts.end(), body) != contacts.end();
      for (const Eigen::Vector3d& point : sole.points) {
        foot["corners"].push_back(Point(point.data()));
      }
      panel["feet"].push_back(foot);
    }
    figure["panels"].push_back(panel);
  }
  return figure;
}

void RenderModelsFigure(const Robot& robot, const std::vector<ReducedModel>& models,
                        const std::vector<std::string>& titles, const std::string& png,
                        const std::string& log) {
  DrawFigure("plot_models.py", ModelsFigureGeometry(robot, models, titles), png, log);
}

}  // namespace hbal
