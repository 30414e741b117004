#include "model/floor_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "model/contact_surface.h"
#include "model/util/error.h"

namespace hbal {

double FloorHeight(const mjModel* m) {
  double height = -std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    // a world plane's normal is its frame's z axis: up when the frame is not rotated about x, y
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_PLANE) continue;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    if (mat[8] < 1 - 1e-9) continue;
    height = std::max(height, static_cast<double>(m->geom_pos[3 * g + 2]));
  }
  return std::isfinite(height) ? height : 0.0;
}

void CheckContactsOnFloor(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                          const std::vector<int>& bodies) {
  mju_copy(d->qpos, qpos.data(), m->nq);
  mj_kinematics(m, d);
  const double floor = FloorHeight(m);
  for (int body : bodies) {
    const ContactSurface surface = FindContactSurface(m, d, body);
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& point : surface.points) lowest = std::min(lowest, point.z());
    const double height = lowest - floor;
    if (height > kSoleFloorTolerance) {
      const char* name = mj_id2name(m, mjOBJ_BODY, body);
      char text[160];
      std::snprintf(text, sizeof(text),
                    "contact body '%s' is %.3f m above the floor (its sole must touch it, "
                    "within %.0f mm)",
                    name ? name : "?", height, 1e3 * kSoleFloorTolerance);
      throw Error(text);
    }
  }
}

}  // namespace hbal
