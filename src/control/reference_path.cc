#include "control/reference_path.h"

#include <algorithm>

#include "model/tangent.h"

namespace hbal {

ReferencePath::ReferencePath(const mjModel* m, const Eigen::VectorXd& from,
                             const Eigen::VectorXd& to, double duration)
    : from_(from), to_(to), tangent_(Eigen::VectorXd::Zero(m->nv)), duration_(duration) {
  if (duration_ > 0) tangent_ = PoseDifference(m, from_, to_);
}

void ReferencePath::At(const mjModel* m, double t, Eigen::VectorXd* qpos, Eigen::VectorXd* qvel,
                       Eigen::VectorXd* qacc) const {
  qpos->resize(m->nq);
  qvel->setZero(m->nv);
  qacc->setZero(m->nv);
  if (!(duration_ > 0) || t >= duration_) {
    *qpos = to_;
    return;
  }
  const double x = std::max(t, 0.0) / duration_;
  const double s = x * x * x * (10 + x * (-15 + 6 * x));
  const double ds = 30 * x * x * (1 - x) * (1 - x) / duration_;
  const double dds = 60 * x * (1 - x) * (1 - 2 * x) / (duration_ * duration_);
  *qpos = from_;
  mj_integratePos(m, qpos->data(), tangent_.data(), s);  // from ⊕ s·v
  *qvel = ds * tangent_;
  *qacc = dds * tangent_;
}

}  // namespace hbal
