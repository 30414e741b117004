#include "model/kinematics.h"

#include "model/mujoco_compat.h"

namespace hbal {

void SetKinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos) {
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

Eigen::Vector3d ComVelocity(const mjModel* m, mjData* d) {
  mjcompat::StackFrame stack(d);
  mjtNum* momentum = stack.Allocate(3 * m->nbody);
  mjtNum velocity[6];
  for (int b = 0; b < m->nbody; ++b) {
    mj_objectVelocity(m, d, mjOBJ_BODY, b, velocity, 0);
    mju_scl3(momentum + 3 * b, velocity + 3, m->body_mass[b]);
  }
  // each body's momentum into its parent's, leaves first, as mj_subtreeVel sums them
  for (int b = m->nbody - 1; b > 0; --b) {
    mju_addTo3(momentum + 3 * m->body_parentid[b], momentum + 3 * b);
  }
  Eigen::Vector3d result;
  mju_scl3(result.data(), momentum, 1 / mjMAX(mjMINVAL, m->body_subtreemass[0]));
  return result;
}

}  // namespace hbal
