#include "render/scene_decor.h"

#include <Eigen/Core>

#include "model/mujoco_compat.h"

namespace hbal {
namespace {

constexpr float kPushRgba[4] = {0.9f, 0.05f, 0.05f, 1.0f};
constexpr float kForceRgba[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr double kArrowWidth = 0.02;  // shaft radius, m
constexpr double kLineWidth = 3.0;    // pixels

// next free geom of the scene, initialised as an undecorated decor geom; null when full
mjvGeom* NewGeom(int type, const float rgba[4], mjvScene* scn) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom;
  mjv_initGeom(g, type, nullptr, nullptr, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  return g;
}

void Connect(mjvGeom* g, int type, double width, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b) {
  mjcompat::MakeConnector(g, type, width, a.data(), b.data());
}

}  // namespace

bool AddArrow(const Arrow& arrow, mjvScene* scn) {
  mjvGeom* g = NewGeom(mjGEOM_ARROW, kPushRgba, scn);
  if (!g) return false;
  Connect(g, mjGEOM_ARROW, kArrowWidth, arrow.from, arrow.to);
  ++scn->ngeom;
  return true;
}

int AddContactForces(const mjModel* m, const mjData* d, double force_scale, mjvScene* scn) {
  int added = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude != 0 || c.efc_address < 0) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // frame rows are the contact axes in world coordinates, the normal first
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      force += local[k] * Eigen::Vector3d(c.frame[3 * k], c.frame[3 * k + 1], c.frame[3 * k + 2]);
    }
    // the force acts on geom2 along +normal; draw it on the robot's side
    if (m->geom_bodyid[c.geom2] == 0) force = -force;
    const Eigen::Vector3d from(c.pos[0], c.pos[1], c.pos[2]);
    mjvGeom* g = NewGeom(mjGEOM_LINE, kForceRgba, scn);
    if (!g) break;
    Connect(g, mjGEOM_LINE, kLineWidth, from, from + force_scale * force);
    ++scn->ngeom;
    ++added;
  }
  return added;
}

}  // namespace hbal
