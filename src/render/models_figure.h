// the paper's fig. 10 for a sequence of reduced models: one column per model, its first mode on
// its nominal pose on top, and below a top view of the feet (grey when the model constrains
// them, white when not) and the com. tools/plot_models.py draws it.
#ifndef HBAL_RENDER_MODELS_FIGURE_H_
#define HBAL_RENDER_MODELS_FIGURE_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/robot.h"
#include "reduction/reduced_model.h"

namespace hbal {

// the geometry, one panel per model: "title", "skeleton", "red", "green" (as the modes
// figure), "com" (world, m) and "feet": every body in some model's contacts, each "body",
// "contact" and its sole's world "corners" (its contact points, counter-clockwise). throws
// Error when titles and models differ in number or a model does not fit the robot
nlohmann::json ModelsFigureGeometry(const Robot& robot, const std::vector<ReducedModel>& models,
                                    const std::vector<std::string>& titles);

// writes `png` atomically through the plot script; the script's output goes to `log`
// (appended) or to stderr when empty. throws Error when it cannot
void RenderModelsFigure(const Robot& robot, const std::vector<ReducedModel>& models,
                        const std::vector<std::string>& titles, const std::string& png,
                        const std::string& log = "");

}  // namespace hbal

#endif  // HBAL_RENDER_MODELS_FIGURE_H_
