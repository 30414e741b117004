// extra geoms added to a mujoco scene after mjv_updateScene: arrows and contact-force lines.
#ifndef HBAL_RENDER_SCENE_DECOR_H_
#define HBAL_RENDER_SCENE_DECOR_H_

#include <mujoco/mujoco.h>

#include "render/overlay.h"

namespace hbal {

// appends a red arrow; false when the scene has no free geom left
bool AddArrow(const Arrow& arrow, mjvScene* scn);

// appends one white line per active contact, from the contact point along the force that
// the contact exerts on the robot's geom (the non-world one), force_scale metres per newton;
// returns the number of lines added (fewer than contacts when the scene is full)
int AddContactForces(const mjModel* m, const mjData* d, double force_scale, mjvScene* scn);

}  // namespace hbal

#endif  // HBAL_RENDER_SCENE_DECOR_H_
