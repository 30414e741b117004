// the paper's fig. 2 for a reduced model: one panel per mode, the skeleton in black, a red line
// along each joint's axis as long as the mode's element, green lines for the base's linear
// components. the geometry comes from mujoco; tools/plot_modes.py draws it.
#ifndef HBAL_RENDER_MODES_FIGURE_H_
#define HBAL_RENDER_MODES_FIGURE_H_

#include <string>

#include "reduction/reduced_model.h"

namespace hbal {

// writes `png` (atomically, through the plot script) for the first min(k, 8) modes
void RenderModesFigure(const ReducedModel& model, const std::string& png);

}  // namespace hbal

#endif  // HBAL_RENDER_MODES_FIGURE_H_
