// the torque optimisation's contact limits on the reduced model (issue 20, item 1): the total
// contact wrench the robot needs, linear in the reduced state and input at the nominal pose, and
// the conditions on it as linear inequalities Gx x + Gu u ≤ h.
//
// derivation: the base rows of eq. (4) (the free joint's six, where Sᵀ is zero) are the whole
// robot's newton-euler equations, b = M_b θ̈ + h_b = J_C,bᵀ f_C. their translational rows are the
// total contact force F (world frame); their rotational rows are Rᵀ N_r, the moment about the
// root's origin r in the root frame, so the moment about a floor point o is N = R b_rot +
// (r − o) × F. with δθ = Ûq (eq. 15), θ̇ = Ûq̇ and θ̈ = Ûq̈, w = (F, N) is linearised at θ₀ by
// central differences in q and q̇ (exactly linear in q̈), and q̈ = −Σ̂Ĝq − Σ̂Ĉq̇ + Σ̂u is the
// bottom half of eq. (3), so w ≈ w₀ + Wx x + Wu u. the push is not in it (nor in the qp).
//
// the limits on w, each homogeneous in w (rows Gw w ≤ hw):
//   normal     F_z ≥ min_normal_force
//   friction   |F_x|, |F_y| ≤ μ F_z (the sum of the corners' pyramids is the same pyramid)
//   cop        the centre of pressure (−N_y, N_x)/F_z about o inside every edge of the support
//              polygon (the convex hull of the nominal soles' contact points) by cop_margin
//   yaw        |N_z| ≤ μ ρ F_z, ρ the largest |dx| + |dy| of a contact point from o: what the
//              points' pyramids can hold at most (a necessary condition, not a sufficient one)
// the qp's limits are per point; on the total wrench these are exactly what they imply for the
// force and the cop (feet side by side share the load freely), and an outer bound for yaw.
#ifndef HBAL_CONTROL_CONTACT_LIMITS_H_
#define HBAL_CONTROL_CONTACT_LIMITS_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/contact_surface.h"
#include "reduction/reduced_model.h"

namespace hbal {

struct ContactLimitOptions {
  double friction = 1;          // μ, as in the torque optimisation
  double min_normal_force = 0;  // N
  double cop_margin = 0;        // m inside every edge of the support polygon
  double epsilon = 1e-6;        // central-difference step in q and q̇
  // also every limited hinge's range on δθ = Ûq (eq. 15), this far inside it (rad); the
  // reduced model knows no joint ranges, and a plan that leaves them is not what the robot does
  bool joint_ranges = false;
  double joint_margin = 0;
  // the model's bounds on the actuators' forces (model/actuators.h; empty: none) on the least-
  // norm torque that gives u, τ = τ₀ + (ÛᵀSᵀ)⁺u: the torque optimisation spends τ on more than
  // u (θ̈* of eq. 31, the contact forces), so this is the part u alone needs
  Eigen::VectorXd tau_lower, tau_upper;
};

enum class ContactLimitKind { kNormal, kFriction, kCop, kYaw, kJoint, kTorque };
const char* ContactLimitKindName(ContactLimitKind kind);

struct ContactLimits {
  int k = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // o: the polygon's vertex mean, on the floor
  std::vector<Eigen::Vector2d> polygon;  // support polygon vertices (world x, y), ccw
  double yaw_radius = 0;                 // ρ, m
  // w = (F, N about o), world frame: w ≈ w0 + Wx x + Wu u
  Eigen::VectorXd w0;
  Eigen::MatrixXd Wx, Wu;
  // the limits on the wrench, Gw w ≤ hw
  Eigen::MatrixXd Gw;
  Eigen::VectorXd hw;
  // the same on (x, u): Gx x + Gu u ≤ h, Gx = Gw Wx, Gu = Gw Wu, h = hw − Gw w0; then the joint
  // ranges' rows (joint_ranges), on q alone; one kind per row
  Eigen::MatrixXd Gx, Gu;
  Eigen::VectorXd h;
  std::vector<ContactLimitKind> kinds;
  std::vector<int> joints;  // per row: the joint of a kJoint row, the actuator of a kTorque
                            // row, −1 otherwise

  int rows() const { return static_cast<int>(h.size()); }
  int wrench_rows() const { return static_cast<int>(hw.size()); }
  Eigen::VectorXd Wrench(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    return w0 + Wx * x + Wu * u;
  }
  // hw − Gw w: ≥ 0 where w meets a limit (cop rows: F_z times the distance inside the edge)
  Eigen::VectorXd WrenchSlack(const Eigen::VectorXd& w) const { return hw - Gw * w; }
};

// the limits of the reduced model at its nominal pose; d is scratch (its state is overwritten).
// throws Error unless the robot's first joint is a free joint (the base rows)
ContactLimits LinearizeContactLimits(const mjModel* m, mjData* d, const ReducedModel& model,
                                     const ContactLimitOptions& options);

// the base rows of eq. (4), M_b θ̈ + h_b = J_C,bᵀ f_C, as the total contact wrench (F, N about
// origin), world frame, at (qpos, qvel, qacc); d is scratch. the first joint must be free
Eigen::VectorXd BaseWrench(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                           const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                           const Eigen::Vector3d& origin);

// the total wrench (F, N about origin), world frame, of point forces (3 per contact point,
// world frame, in surface order) at the surfaces' points
Eigen::VectorXd CornerWrench(const std::vector<ContactSurface>& surfaces,
                             const Eigen::VectorXd& corner_forces, const Eigen::Vector3d& origin);

// the centre of pressure (world x, y) of a wrench about a floor point origin; NaN if F_z ≤ 0
Eigen::Vector2d CentreOfPressure(const Eigen::VectorXd& wrench, const Eigen::Vector3d& origin);

}  // namespace hbal

#endif  // HBAL_CONTROL_CONTACT_LIMITS_H_
