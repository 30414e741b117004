// the model's active equality constraints as rows of the constraint jacobian (eqs. 6-7): a joint
// coupling q₁ − q₁₀ = Σᵢ aᵢ (q₂ − q₂₀)ⁱ (mjcf <equality><joint polycoef=.../>) is one row.
#ifndef HBAL_MODEL_EQUALITY_CONSTRAINTS_H_
#define HBAL_MODEL_EQUALITY_CONSTRAINTS_H_

#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

struct EqualityRows {
  Eigen::MatrixXd J;         // one row per active joint coupling, n columns
  Eigen::VectorXd Jdot_qvel;  // J̇ θ̇ of each row
};

// throws Error naming the constraint when an active equality is not a joint coupling (connect,
// weld, tendon and distance constraints are not supported)
void CheckEqualityConstraints(const mjModel* m, const std::string& robot_name);

// the number of active equality constraints (each a joint coupling once checked)
int ActiveEqualityCount(const mjModel* m);

// the rows at (qpos, qvel): d(q₁ − f(q₂))/dθ = e₁ − f′(q₂) e₂, and J̇θ̇ = −f″(q₂) q̇₂²
EqualityRows ComputeEqualityRows(const mjModel* m, const Eigen::VectorXd& qpos,
                                 const Eigen::VectorXd& qvel);

}  // namespace hbal

#endif  // HBAL_MODEL_EQUALITY_CONSTRAINTS_H_
