#include "model/tangent.h"

namespace hbal {

Eigen::VectorXd PoseDifference(const mjModel* m, const Eigen::VectorXd& qpos0,
                               const Eigen::VectorXd& qpos) {
  Eigen::VectorXd dq(m->nv);
  mj_differentiatePos(m, dq.data(), 1.0, qpos0.data(), qpos.data());
  return dq;
}

Eigen::VectorXd IntegratePose(const mjModel* m, const Eigen::VectorXd& qpos,
                              const Eigen::VectorXd& dq, double scale) {
  Eigen::VectorXd result = qpos;
  mj_integratePos(m, result.data(), dq.data(), scale);
  return result;
}

}  // namespace hbal
