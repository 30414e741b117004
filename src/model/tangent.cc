#include "model/tangent.h"

namespace hbal {

Eigen::VectorXd PoseDifference(const mjModel* m, const Eigen::VectorXd& qpos0,
                               const Eigen::VectorXd& qpos) {
  Eigen::VectorXd dq;
  PoseDifference(m, qpos0.data(), qpos.data(), &dq);
  return dq;
}

void PoseDifference(const mjModel* m, const double* qpos0, const double* qpos,
                    Eigen::VectorXd* dq) {
  dq->resize(m->nv);
  mj_differentiatePos(m, dq->data(), 1.0, qpos0, qpos);
}

Eigen::VectorXd IntegratePose(const mjModel* m, const Eigen::VectorXd& qpos,
                              const Eigen::VectorXd& dq, double scale) {
  Eigen::VectorXd result = qpos;
  mj_integratePos(m, result.data(), dq.data(), scale);
  return result;
}

}  // namespace hbal
