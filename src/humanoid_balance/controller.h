// the paper's balance controller (section IV) on a reduced model, for a loop of your own: every
// step the observer estimates the reduced state from the measured pose, the lqr gives
// u* = −K x̂, eq. (31) the joints' accelerations, and the torque optimisation the joint torques
// within the contacts' friction and centre-of-pressure limits.
#ifndef HUMANOID_BALANCE_CONTROLLER_H_
#define HUMANOID_BALANCE_CONTROLLER_H_

#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "humanoid_balance/reduced_model.h"

namespace humanoid_balance {

// the paper's parameters (IV-C), hbal's defaults (a scenario's controllers: keys)
struct ControllerParameters {
  double q_weight = 100;      // Q's diagonal for q (eq. 33)
  double qdot_weight = 1e-3;  // Q's diagonal for q̇
  double r_weight = 1e-2;     // R's diagonal
  double kp = 16;             // eq. (31), 1/s²
  double kd = 8;              // eq. (31), 1/s
  double w_u = 1;             // W_u, eq. (30)
  double w_a = 1;             // W_a, eq. (32)
  double w_tau = 0;           // W_τ, eq. (29)
  double w_c = 1e-3;          // W_c, eq. (29)
  double friction = 1;        // μ of the friction pyramid
  double torque_limit = std::numeric_limits<double>::infinity();  // |τ| bound, N·m
  std::string controller = "lqr";  // u*: lqr (the paper's) or mpc (a linear mpc, not the paper's)
  std::string solver = "active_set";  // the torque optimisation's qp: active_set or ipopt
};

// what one step did
struct ControllerStep {
  // nu: the actuators' forces the optimisation chose, written as ctrl = τ / gain (N·m at a hinge
  // motor of gear 1; the joint's torque is gear · τ)
  Eigen::VectorXd tau;
  Eigen::VectorXd x_hat;   // the observer's (q̂, q̂̇), 2k
  Eigen::VectorXd u_star;  // the reduced model's input asked for, k
  bool solved = false;     // the torque optimisation solved (else the last good torques)
  double qp_us = 0, total_us = 0;  // µs of wall time: the optimisation, the whole step
};

class Controller {
 public:
  // m: the model the loop simulates, the one the reduced model was derived from (sizes, bodies,
  // geoms and actuators alike: docs/library.md); its actuators motors (MakeMotors). the controller runs at m's timestep.
  // throws Error for another model, an unknown controller or solver, or a parameter out of range
  Controller(const mjModel* m, const ReducedModel& model,
             const ControllerParameters& parameters = {});
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  // starts the observer at d's state; the first Step does it when nothing has
  void Reset(const mjData* d);
  // the next Step starts the observer at its state (mj_resetData's)
  void Restart();
  // one control period at d's qpos and qvel: writes the torques into d->ctrl
  const ControllerStep& Step(const mjModel* m, mjData* d);
  // the torques for a measured state (nq, nv), one control period on
  Eigen::VectorXd Torques(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel);

  const ControllerStep& last_step() const;
  int failed_solves() const;  // steps whose optimisation failed, so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// makes the controller mujoco's control callback (mjcb_control), called inside every mj_step
// and mj_forward once the velocities are known; nullptr removes it. one controller at a time:
// the callback is a global of mujoco's
void InstallControlCallback(Controller* controller);
// why the callback removed itself (a step that threw: its ctrl zeroed); empty while it runs
const std::string& ControlCallbackError();

}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_CONTROLLER_H_
