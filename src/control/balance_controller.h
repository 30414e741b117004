// the controller of paper IV: every step, the observer estimates the reduced state from
// measured joint positions, lqr gives u* = −K x̂, eq. (31) gives θ̈*, and the torque
// optimisation turns both into joint torques. with parameters.controller "mpc" u* is instead the
// first input of the linear mpc inside the contact limits (linear_mpc.h, not the paper's).
#ifndef HBAL_CONTROL_BALANCE_CONTROLLER_H_
#define HBAL_CONTROL_BALANCE_CONTROLLER_H_

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "control/control_defaults.h"
#include "control/linear_mpc.h"
#include "control/lqr.h"
#include "control/observer.h"
#include "control/torque_optimization.h"
#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/robot.h"
#include "qp/qp.h"
#include "reduction/reduced_model.h"

namespace hbal {

struct ControlStep {
  Eigen::VectorXd tau;        // applied torques, nu
  Eigen::VectorXd y;          // measured q = Ûᵀ(θ ⊖ θ₀), k
  Eigen::VectorXd x_hat;      // the observer's (q̂, q̂̇) used for u*, 2k
  Eigen::VectorXd u_star;     // −K x̂, k (controller: mpc: the mpc's first input)
  bool mpc_fallback = false;  // controller: mpc: its qp was not solved, u* = −K x̂
  Eigen::VectorXd u_applied;  // ÛᵀSᵀ(τ − τ₀) of the applied τ, k
  // the qp's expected force at each contact point, 3 per point in surfaces() order (empty on
  // failure)
  Eigen::VectorXd corner_forces;
  // per contact body of the model: the vertical force and centre of pressure (x, y) the qp
  // expects from its point forces (NaN on failure)
  Eigen::VectorXd expected_fz;
  Eigen::MatrixX2d expected_cop;
  QpStatus status = QpStatus::kFailed;
  double qp_us = 0;           // wall time of the qp solve
  double total_us = 0;        // wall time of the whole step
};

class BalanceController {
 public:
  // model: a reduced model of robot; the controller's contact bodies are the model's
  BalanceController(const Robot& robot, const ReducedModel& model,
                    const ControlParameters& parameters, std::unique_ptr<QpSolver> solver);

  // starts the observer at the measured pose and joint velocities, q̂ = Ûᵀ(θ ⊖ θ₀), q̂̇ = Ûᵀθ̇
  void Reset(const mjData* measured);
  // one control period from measured qpos, qvel; a failed qp keeps the last good torques.
  // forwarded: measured's position and velocity stages are done at its state (mj_step1 before
  // the control is set, or mj_forward), and the dynamics and the soles are read from it instead
  // of recomputed on the controller's own data, without a second kinematics pass: the same
  // torques to round-off (mj_fwdPosition renormalises the base quaternion in qpos after its
  // kinematics, so these are an ulp from qpos's own at times)
  ControlStep Step(const mjData* measured, bool forwarded = false);
  // the same into step, reusing its storage and the controller's own (what the run loop calls):
  // with the lqr and the active-set backend, no heap allocation once the first tick has set the
  // sizes (but for the rows of a robot's joint couplings; the benchmarks' allocations counter,
  // tests/control/balance_controller_test.cc)
  void Step(const mjData* measured, bool forwarded, ControlStep* step);

  // the stepping ramp changes the contact weights; default W_c for each contact
  void set_contact_weights(const Eigen::VectorXd& w_c) { terms_.w_c = w_c; }
  const Eigen::VectorXd& contact_weights() const { return terms_.w_c; }
  // θ_ref of eq. (31), θ₀ of the model unless set, with θ̇_ref = θ̈_ref = 0
  void set_reference_pose(const Eigen::VectorXd& qpos) {
    reference_ = qpos;
    reference_qvel_.resize(0);
    reference_qacc_.resize(0);
  }
  // θ_ref, θ̇_ref and θ̈_ref of eq. (31) (a path: control/reference_path.h)
  void set_reference(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel,
                     const Eigen::VectorXd& qacc) {
    reference_ = qpos;
    reference_qvel_ = qvel;
    reference_qacc_ = qacc;
  }

  // logs every qp and its solution (nullptr: none)
  void set_qp_log(std::vector<LoggedQp>* log) { optimizer_.set_log(log); }

  const ReducedModel& model() const { return model_; }
  // the contact bodies' soles, found at the model's nominal pose and carried with the bodies:
  // at the last Step's pose
  const std::vector<ContactSurface>& surfaces() const { return surfaces_; }
  const LinearQuadraticRegulatorResult& lqr() const { return lqr_; }
  const Observer& observer() const { return observer_; }
  int failed_solves() const { return failed_solves_; }
  // the mpc (nullptr with controller: lqr), its solves and fallbacks to −K x̂
  const LinearMpc* mpc() const { return mpc_.get(); }
  int mpc_fallbacks() const { return mpc_ ? mpc_->fallbacks() : 0; }

 private:
  const mjModel* m_;
  MjDataPtr scratch_;  // made at the first Step(d, false): the run loop's (d, true) never needs it
  ReducedModel model_;
  ControlParameters parameters_;
  std::vector<int> contact_bodies_;
  std::vector<ContactSurface> surfaces_;
  LinearQuadraticRegulatorResult lqr_;
  Observer observer_;
  TorqueOptimizer optimizer_;
  Eigen::VectorXd reference_;
  Eigen::VectorXd reference_qvel_, reference_qacc_;  // empty: zero
  Eigen::VectorXd last_tau_;
  int failed_solves_ = 0;
  // the tick's buffers: θ ⊖ θ₀ (then θ_ref ⊖ θ), the dynamics, the qp's terms (whose W_c per
  // contact body and point counts are the controller's own) and solution, τ − τ₀
  Eigen::VectorXd pose_offset_;
  ConstrainedDynamics dynamics_;
  TorqueProblemTerms terms_{};
  TorqueSolution solution_;
  Eigen::VectorXd tau_offset_;
  std::unique_ptr<LinearMpc> mpc_;
};

// Q, R of eq. (33) from the parameters: diagonal, q block then q̇ block
Eigen::MatrixXd LqrStateWeight(const ControlParameters& parameters, int k);
Eigen::MatrixXd LqrInputWeight(const ControlParameters& parameters, int k);

}  // namespace hbal

#endif  // HBAL_CONTROL_BALANCE_CONTROLLER_H_
