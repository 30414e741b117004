// τ₀: the joint torques that hold a pose at rest on its contact bodies (eq. 8).
#ifndef HBAL_MODEL_HOLDING_TORQUE_H_
#define HBAL_MODEL_HOLDING_TORQUE_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/contact_surface.h"

namespace hbal {

// with two feet down, τ₀ is not unique (an internal force between the feet does no work).
// the rule: the contact forces are point forces at the points of each contact body's contact
// surface (contact_surface.h: a box sole's four corners, any number for other shapes), and we
// take the point forces ("corner forces") of least squared magnitude that balance the
// unactuated rows of eq. (4) at rest (Zᵀh = ZᵀJ_pᵀf, Z spanning the left null space of Sᵀ); τ₀
// then follows from the actuated rows, Sᵀτ₀ = h − J_pᵀf. at rest the forces lie in
// range(J_Cᵀ), which Φ annihilates, so Φ₀Sᵀτ₀ + φ₀ = 0 holds exactly. when those forces pull on
// a point or leave its μ = 1 friction pyramid (a com near a sole's edge), the least-norm forces
// inside the pyramids are taken instead (non-negative least squares on the pyramid edges; the
// balance then holds to ~1e-9 relative). the same rule gives τᵢ at sampled poses. a model's
// joint couplings (rows of J_C below the contacts') add their forces λ to the balance, free
// (not in the norm): Zᵀh = ZᵀJ_pᵀf + ZᵀJ_eqᵀλ.
struct ContactTorque {
  Eigen::VectorXd tau;                   // τ, nu
  std::vector<ContactSurface> surfaces;  // where the forces act, at the pose
  Eigen::VectorXd corner_forces;         // world-frame force at each contact point, 3 per point
  Eigen::VectorXd equality_forces;       // λ of the model's joint couplings (empty without)
  double acceleration_residual;          // |Φ Sᵀ τ + φ − θ̈| (eq. 7; eq. 8 at rest), rad/s²
  double min_normal_force;               // smallest point force along the floor normal (+z), N
  double max_friction_ratio;             // largest tangential / normal point force
  // true when every point pushes (f_z ≥ 0) and stays in the μ = 1 pyramid
  bool FloorCanHold() const { return min_normal_force >= 0 && max_friction_ratio <= 1; }
};

// the torques that produce θ̈ = qacc at (qpos, qvel) by the rule above (Zᵀ(Mθ̈ + h) = ZᵀJ_pᵀf);
// qacc must satisfy eq. (6). the contact bodies' surfaces are found at qpos. uses d as scratch:
// d's state is overwritten
ContactTorque ComputeContactTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                                   const std::vector<int>& contact_bodies);
// the same on given surfaces (their bodies are the contact bodies), carried to qpos: for
// surfaces made of sites, or found once at a nominal pose
ContactTorque ComputeContactTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                                   const std::vector<ContactSurface>& surfaces);

// τ₀ of eq. (8): zero velocity and acceleration
ContactTorque ComputeHoldingTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const std::vector<int>& contact_bodies);
ContactTorque ComputeHoldingTorque(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                   const std::vector<ContactSurface>& surfaces);

}  // namespace hbal

#endif  // HBAL_MODEL_HOLDING_TORQUE_H_
