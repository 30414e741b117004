// tangent-space arithmetic on qpos: never subtract quaternions.
#ifndef HBAL_MODEL_TANGENT_H_
#define HBAL_MODEL_TANGENT_H_

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// qpos ⊖ qpos0: the nv-vector dq with qpos0 ⊕ dq = qpos
Eigen::VectorXd PoseDifference(const mjModel* m, const Eigen::VectorXd& qpos0,
                               const Eigen::VectorXd& qpos);
// the same into dq (resized to nv; no allocation once it is)
void PoseDifference(const mjModel* m, const double* qpos0, const double* qpos,
                    Eigen::VectorXd* dq);

// qpos ⊕ scale·dq
Eigen::VectorXd IntegratePose(const mjModel* m, const Eigen::VectorXd& qpos,
                              const Eigen::VectorXd& dq, double scale = 1.0);

}  // namespace hbal

#endif  // HBAL_MODEL_TANGENT_H_
