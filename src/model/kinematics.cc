#include "model/kinematics.h"

namespace hbal {

void SetKinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos) {
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

}  // namespace hbal
