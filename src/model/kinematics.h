// a pose's position stage: the one step most model functions begin with.
#ifndef HBAL_MODEL_KINEMATICS_H_
#define HBAL_MODEL_KINEMATICS_H_

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// d->qpos = qpos, then mj_kinematics and mj_comPos (body frames, com, cdof: what jacobians need)
void SetKinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos);

}  // namespace hbal

#endif  // HBAL_MODEL_KINEMATICS_H_
