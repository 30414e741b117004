#include "scenario/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "control/balance_controller.h"
#include "control/reduced_simulation.h"
#include "control/stopwatch.h"
#include "model/actuators.h"
#include "model/robot.h"
#include "model/support_polygon.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "scenario/expectation.h"
#include "scenario/measurements.h"
#include "scenario/poses.h"
#include "scenario/recorder.h"
#include "scenario/run_recorders.h"
#include "scenario/run_setup.h"
#include "scenario/solver_check.h"

namespace hbal {
namespace {

// scratch of PassiveStep
struct PassiveScratch {
  Eigen::VectorXd difference, delta_tau;
};

// the record of a step without control: zero torques, into step's own storage (a fallen
// robot's steps allocate nothing once it is sized)
void PassiveStep(const mjModel* m, const mjData* d, const ReducedModel& model,
                 PassiveScratch* scratch, ControlStep* step) {
  model.ReducedCoordinates(m, d->qpos, &scratch->difference, &step->y);
  step->x_hat.setConstant(2 * model.k, std::nan(""));
  step->u_star.setConstant(model.k, std::nan(""));
  step->mpc_fallback = false;
  step->tau.setZero(m->nu);
  scratch->delta_tau = step->tau - model.tau0;
  step->u_applied.noalias() = model.input_map * scratch->delta_tau;  // ReducedInput
  step->corner_forces.resize(0);
  step->expected_fz.resize(0);
  step->expected_cop.resize(0, 2);
  step->status = QpStatus::kFailed;
  step->qp_us = 0;
  step->total_us = 0;
}

// Σ over the hinges of (θ ⊖ θ₀)², the same-contacts switching measure
double JointErrorSquared(const mjModel* m, const Eigen::VectorXd& qpos0, const mjData* d) {
  return PoseDifference(m, qpos0, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq))
      .tail(m->nv - 6)
      .squaredNorm();
}

// the reduced model of a controller under its own lqr and observer, from the measured state
std::unique_ptr<ReducedSimulation> StartReducedSimulation(const BalanceController& controller,
                                                          const ControllerSpec& spec,
                                                          const mjModel* m, const mjData* d) {
  const ReducedModel& model = controller.model();
  auto reduced = std::make_unique<ReducedSimulation>(
      model.A, model.B, controller.lqr(), m->opt.timestep, spec.parameters.observer_poles[0],
      spec.parameters.observer_poles[1]);
  Eigen::VectorXd x0(2 * model.k);
  x0 << model.ReducedCoordinates(m, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq)),
      model.U.transpose() * Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
  reduced->Reset(x0);
  return reduced;
}

// one run's loop: the robot's data, the running controller and its reduced model, the pushes,
// the fall and the switches. what the run measures is its recorders'
class Loop {
 public:
  Loop(const Scenario& scenario, RunSetup& setup, const RunCallbacks& callbacks, RunResult* result)
      : scenario_(scenario),
        setup_(setup),
        callbacks_(callbacks),
        result_(*result),
        m_(setup.robot.model()),
        data_(setup.robot.MakeData()),
        d_(data_.get()),
        dt_(m_->opt.timestep),
        steps_(std::lround(scenario.duration / dt_)),
        solver_check_(&MakeSolver, scenario.solver_check, dt_) {
    result_.timestep = dt_;
    result_.models = setup.models;
    result_.solver = scenario.controllers[0].solver;
    result_.contacts_found = setup.contacts_found;
    const Eigen::VectorXd& initial = setup.initial_qpos;
    // (on the robot's own scratch data: the set-up is done with it)
    result_.capture_omega =
        ComputeSupportMargins(m_, setup.robot.data(), initial, setup.contact_sets[0]).lipm_omega;
    mju_copy(d_->qpos, initial.data(), m_->nq);
    mju_zero(d_->qvel, m_->nv);
    mj_forward(m_, d_);
    minimum_height_ = scenario.fall_height_fraction * d_->xpos[3 * setup.root_body + 2];
    controller_ = &setup.controllers[0];
    controller_->Reset(d_);
    for (BalanceController& c : setup.controllers) c.set_qp_log(callbacks.qp_log);
    reduced_ = StartReducedSimulation(*controller_, scenario.controllers[0], m_, d_);
  }

  long steps() const { return steps_; }
  RunStart Start() const { return {scenario_, setup_, m_, d_, steps_, dt_}; }

  // the controller's period from the state at d's time, then mj_step2; every other backend
  // solves the period's qp again when the solver check is due
  ControlView Control(long step) {
    time_ = d_->time;
    qpos_ = Eigen::Map<const Eigen::VectorXd>(d_->qpos, m_->nq);
    model_ = &controller_->model();
    const ControllerSpec& spec = scenario_.controllers[active_];
    const auto start = std::chrono::steady_clock::now();
    mj_step1(m_, d_);  // kinematics and velocities at `time`
    const double step1_us = MicrosecondsSince(start);
    // after a fall the controller is switched off and the robot is simulated passively
    controlled_ = !result_.fell;
    if (controlled_) {
      controller_->set_contact_weights(spec.parameters.w_c * setup_.sequence->weight_scale());
      FollowReference();
    }
    const bool checked = controlled_ && solver_check_.Due(step);
    if (checked && !callbacks_.qp_log) controller_->set_qp_log(&check_log_);
    // mj_step1 did the position and velocity stages at this state: the controller reads them
    // (into control_'s own storage: the tick allocates nothing)
    if (controlled_) {
      controller_->Step(d_, /*forwarded=*/true, &control_);
    } else {
      PassiveStep(m_, d_, *model_, &passive_, &control_);
    }
    if (checked && !callbacks_.qp_log) controller_->set_qp_log(nullptr);
    SetMotorForces(m_, control_.tau, d_);
    arrows_ = ApplyPushes(m_, d_, scenario_.pushes, setup_.push_bodies, time_);
    // the push as the reduced model's disturbance (eq. 28's map of a generalised force)
    if (!arrows_.empty()) {
      AppliedGeneralizedForce(m_, d_, &push_qfrc_);
      push_w_.noalias() = model_->U.transpose() * push_qfrc_;
    }
    const auto step2_start = std::chrono::steady_clock::now();
    mj_step2(m_, d_);
    const double step_us = step1_us + MicrosecondsSince(step2_start);
    const double period_us = MicrosecondsSince(start);
    if (checked) {
      const std::vector<LoggedQp>& log = callbacks_.qp_log ? *callbacks_.qp_log : check_log_;
      if (!log.empty()) solver_check_.Check(spec.solver, log.back());
      check_log_.clear();
    }
    return {step, time_, dt_, m_, d_, controlled_, checked, control_, step_us, period_us};
  }

  // mujoco reset its data (the accelerations, positions or velocities blew up): a fall, and
  // the end of the run
  bool BlewUp() {
    if (d_->warning[mjWARN_BADQACC].number == 0 && d_->warning[mjWARN_BADQPOS].number == 0 &&
        d_->warning[mjWARN_BADQVEL].number == 0) {
      return false;
    }
    if (!result_.fell) Fall("the simulation diverged");
    result_.simulated = time_;
    return true;
  }

  // the state at `time` (mj_step2 left its kinematics and contact forces): the capture point,
  // the feet's forces; the running controller's reduced model runs one period on
  StepView Measure(long step) {
    q_reduced_ = reduced_->state().head(model_->k);
    if (arrows_.empty()) {
      reduced_->Step();
    } else {
      reduced_->Step(push_w_);
    }
    capture_ = MeasureCapturePoint(m_, d_, controller_->surfaces(), result_.capture_omega,
                                   &capture_surfaces_);
    forces_ = MeasureFootForces(m_, d_, setup_.foot_list);
    return {step,    time_,   dt_,      m_,         d_,       qpos_,   controlled_,
            active_, *model_, control_, q_reduced_, capture_, forces_, arrows_,
            setup_.sole_up[active_]};
  }

  // whether the robot fell at the state measured (false: the simulation diverged, the run
  // ends)
  bool JudgeFall() {
    const bool diverged = !Eigen::Map<const Eigen::VectorXd>(d_->qpos, m_->nq).allFinite();
    if (!result_.fell) {
      const std::string reason =
          diverged ? "the simulation diverged"
                   : FallReason(m_, d_, setup_.feet, setup_.root_body, minimum_height_);
      if (!reason.empty()) Fall(reason);
    }
    result_.simulated = d_->time;
    return !diverged;
  }

  // the switching rules judge the state at `time`; the next controller starts at the next
  // step from the measured state (its observer at Ûᵀ(θ ⊖ θ₀), Ûᵀθ̇)
  std::optional<SwitchView> Switch() {
    if (result_.fell) return std::nullopt;
    const std::vector<int>& feet = setup_.foot_list;
    auto fz = [&](int body) {
      return forces_.fz[std::find(feet.begin(), feet.end(), body) - feet.begin()];
    };
    ControllerSequence& sequence = *setup_.sequence;
    if (!sequence.Update(time_, fz, JointErrorSquared(m_, model_->qpos0, d_))) {
      return std::nullopt;
    }
    active_ = sequence.current();
    controller_ = &setup_.controllers[active_];
    reference_start_ = -1;  // its reference path, if any, from its first period
    controller_->Reset(d_);
    reduced_ = StartReducedSimulation(*controller_, scenario_.controllers[active_], m_, d_);
    return SwitchView{time_, active_, controller_->model()};
  }

  void Progress(long step) const {
    if (callbacks_.on_progress && (step + 1) % progress_every_ == 0) {
      callbacks_.on_progress(d_->time, scenario_.duration);
    }
  }

  // the final state's kinematics and com, the switches made, the solver check's verdicts
  RunEnd End() {
    result_.switches = setup_.sequence->switches();
    result_.solver_check = solver_check_.result();
    if (result_.simulated > 0) {
      mj_kinematics(m_, d_);
      mj_comPos(m_, d_);
    }
    return {setup_, m_, d_, result_.simulated > 0, forces_};
  }

  const mjData* data() const { return d_; }
  const std::vector<PushArrow>& arrows() const { return arrows_; }

 private:
  // θ_ref of eq. (31) on its path (reference_pose: {to, duration}), from the running
  // controller's first period
  void FollowReference() {
    const ReferencePath& path = setup_.references[active_];
    if (!path.moving()) return;
    if (reference_start_ < 0) reference_start_ = time_;
    path.At(m_, time_ - reference_start_, &reference_qpos_, &reference_qvel_, &reference_qacc_);
    controller_->set_reference(reference_qpos_, reference_qvel_, reference_qacc_);
  }

  void Fall(const std::string& reason) {
    result_.fell = true;
    result_.fall_time = time_;
    result_.fall_reason = reason;
  }

  const Scenario& scenario_;
  RunSetup& setup_;
  const RunCallbacks& callbacks_;
  RunResult& result_;
  const mjModel* m_;
  MjDataPtr data_;
  mjData* d_;
  const double dt_;
  const long steps_;
  const int progress_every_ = std::max(1, static_cast<int>(std::lround(0.1 / dt_)));
  double minimum_height_ = 0;
  SolverCheck solver_check_;
  std::vector<LoggedQp> check_log_;  // the checked step's problem, without callbacks.qp_log
  int active_ = 0;
  BalanceController* controller_ = nullptr;
  double reference_start_ = 0;  // s: when the running controller's reference path started
  Eigen::VectorXd reference_qpos_, reference_qvel_, reference_qacc_;
  // the running controller's reduced model under its lqr and observer, from the state it
  // started at
  std::unique_ptr<ReducedSimulation> reduced_;
  // the period's
  double time_ = 0;
  Eigen::VectorXd qpos_;
  const ReducedModel* model_ = nullptr;
  bool controlled_ = false;
  ControlStep control_;
  PassiveScratch passive_;
  std::vector<PushArrow> arrows_;
  Eigen::VectorXd push_qfrc_, push_w_;  // the pushes' J_pᵀ F and Ûᵀ J_pᵀ F, while they act
  Eigen::VectorXd q_reduced_;
  CapturePoint capture_;
  std::vector<ContactSurface> capture_surfaces_;  // the controller's, carried to the step
  FootForces forces_;
};

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunCallbacks& callbacks) {
  RunSetup setup = BuildRunSetup(scenario, callbacks.on_robot_loaded);
  RunResult result;
  Loop loop(scenario, setup, callbacks, &result);
  // the run's own measurements, the expectations', the trajectory
  std::vector<std::unique_ptr<Recorder>> recorders;
  auto add = [&](std::unique_ptr<Recorder> recorder) {
    if (recorder) recorders.push_back(std::move(recorder));
  };
  for (const auto& measurement : RunMeasurements()) add(measurement->MakeRecorder());
  for (const auto& expectation : scenario.expect.all()) add(expectation->MakeRecorder());
  add(MakeTrajectoryRecorder(callbacks));

  for (auto& recorder : recorders) recorder->Start(loop.Start(), &result);
  for (long step = 0; step < loop.steps(); ++step) {
    const ControlView period = loop.Control(step);
    for (auto& recorder : recorders) recorder->Control(period, &result);
    if (loop.BlewUp()) break;
    const StepView state = loop.Measure(step);
    for (auto& recorder : recorders) recorder->Step(state, &result);
    if (callbacks.on_step) callbacks.on_step(state.time, state.m, state.d, loop.arrows());
    if (!loop.JudgeFall()) break;
    if (const std::optional<SwitchView> to = loop.Switch()) {
      for (auto& recorder : recorders) recorder->Switch(*to, &result);
    }
    loop.Progress(step);
  }
  const RunEnd end = loop.End();
  for (auto& recorder : recorders) recorder->End(end, &result);
  return result;
}

}  // namespace hbal
