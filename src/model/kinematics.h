// a pose's position stage: the one step most model functions begin with.
#ifndef HBAL_MODEL_KINEMATICS_H_
#define HBAL_MODEL_KINEMATICS_H_

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// d->qpos = qpos, then mj_kinematics and mj_comPos (body frames, com, cdof: what jacobians need)
void SetKinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos);

// the whole robot's com velocity at d's velocities (mj_fwdVelocity done): mj_subtreeVel's
// subtree_linvel[0] bit for bit (the same sums in the same order, on d's stack) without the
// angular momenta it also computes (0.3 of its 0.78 µs for robot A); of d only the stack used
Eigen::Vector3d ComVelocity(const mjModel* m, mjData* d);

}  // namespace hbal

#endif  // HBAL_MODEL_KINEMATICS_H_
