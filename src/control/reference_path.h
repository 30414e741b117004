// θ_ref of eq. (31) over a controller's run: one pose, or a path from one pose to another over
// a duration (the paper's "reference trajectories for the joints", which it does not give). the
// path is a minimum-jerk blend along the tangent from → to (v = to ⊖ from, eq. (31)'s θ̇_ref and
// θ̈_ref from it), so θ_ref starts and ends at rest: θ_ref(t) = from ⊕ s(t/T) v, s(x) = 10x³ −
// 15x⁴ + 6x⁵.
#ifndef HBAL_CONTROL_REFERENCE_PATH_H_
#define HBAL_CONTROL_REFERENCE_PATH_H_

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

class ReferencePath {
 public:
  ReferencePath() = default;
  // a pose held (duration 0: from is not used) or a path of `duration` s
  ReferencePath(const mjModel* m, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                double duration);

  bool moving() const { return duration_ > 0; }
  // θ_ref (nq), θ̇_ref and θ̈_ref (nv) at t s after the controller started; the end pose at rest
  // from t = duration on
  void At(const mjModel* m, double t, Eigen::VectorXd* qpos, Eigen::VectorXd* qvel,
          Eigen::VectorXd* qacc) const;

 private:
  Eigen::VectorXd from_, to_;
  Eigen::VectorXd tangent_;  // to ⊖ from (nv)
  double duration_ = 0;
};

}  // namespace hbal

#endif  // HBAL_CONTROL_REFERENCE_PATH_H_
