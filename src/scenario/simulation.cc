#include "scenario/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "control/balance_controller.h"
#include "control/reduced_simulation.h"
#include "model/error.h"
#include "model/robot.h"
#include "model/support_polygon.h"
#include "model/tangent.h"
#include "scenario/measurements.h"
#include "scenario/poses.h"
#include "scenario/run_setup.h"
#include "scenario/solver_check.h"

namespace hbal {
namespace {

double MicrosecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

// the record of a step without control: zero torques
ControlStep PassiveStep(const mjModel* m, const mjData* d, const ReducedModel& model) {
  ControlStep step;
  step.y = model.ReducedCoordinates(m, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
  step.x_hat = Eigen::VectorXd::Constant(2 * model.k, std::nan(""));
  step.u_star = Eigen::VectorXd::Constant(model.k, std::nan(""));
  step.tau = Eigen::VectorXd::Zero(m->nu);
  step.u_applied = model.ReducedInput(step.tau - model.tau0);
  return step;
}

// Σ over the hinges of (θ ⊖ θ₀)², the same-contacts switching measure
double JointErrorSquared(const mjModel* m, const Eigen::VectorXd& qpos0, const mjData* d) {
  return PoseDifference(m, qpos0, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq))
      .tail(m->nv - 6)
      .squaredNorm();
}

// the initial state: the scenario's pose at rest
Eigen::VectorXd InitialPose(const Scenario& scenario, const Robot& robot) {
  try {
    return ResolvePose(robot, scenario.initial_pose, scenario.controllers[0].contacts, {},
                       scenario.roles);
  } catch (const Error& e) {
    FailAt(scenario, std::max(1, scenario.initial_pose.line),
           std::string("initial_pose: ") + e.what());
  }
}

// the full robot's q against the reduced model's, over one controller's phase
class FidelityMeter {
 public:
  FidelityMeter(int controller, int k) : sum_(Eigen::VectorXd::Zero(k)) {
    phase_.controller = controller;
  }
  void Add(double time, const Eigen::VectorXd& q_full, const Eigen::VectorXd& q_reduced) {
    const Eigen::VectorXd difference = q_full - q_reduced;
    sum_ += difference.cwiseAbs2();
    difference_sum_ += difference.squaredNorm();
    reduced_norm_max_ = std::max(reduced_norm_max_, q_reduced.norm());
    if (phase_.steps == 0) phase_.start = time;
    phase_.end = time;
    ++phase_.steps;
  }
  // undefined when no step was compared, or the reduced model never moved (a push it does not
  // see, from rest)
  PhaseFidelity Result() const {
    PhaseFidelity phase = phase_;
    if (phase.steps == 0) {
      phase.undefined_reason = "no controlled step";
    } else if (reduced_norm_max_ <= 1e-9) {
      phase.undefined_reason = "the reduced model did not move (no disturbance enters eq. 3)";
    } else {
      phase.normalised_rms = (sum_ / phase.steps).cwiseSqrt() / reduced_norm_max_;
      phase.overall = std::sqrt(difference_sum_ / phase.steps) / reduced_norm_max_;
    }
    return phase;
  }

 private:
  PhaseFidelity phase_;
  Eigen::VectorXd sum_;
  double difference_sum_ = 0, reduced_norm_max_ = 0;
};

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

// the com against the running controller's nominal com (d after mj_comPos: mj_step2's
// kinematics hold subtree_com)
void RecordComError(const mjData* d, const Eigen::Vector3d& nominal, double time,
                    const Scenario& scenario, RunResult* result) {
  const double error = (Eigen::Map<const Eigen::Vector3d>(d->subtree_com) - nominal).norm();
  if (result->com_error_min < 0 || error < result->com_error_min) result->com_error_min = error;
  const auto& reached = scenario.expect.com_reached;
  if (reached && error <= reached->within && result->com_reached_time < 0) {
    result->com_reached_time = time;
  }
}

// the first phase is the run's headline fidelity (summary.json fidelity)
void ReportFidelity(const std::vector<PhaseFidelity>& phases, RunResult* result) {
  result->fidelity_phases = phases;
  if (phases.empty() || phases[0].overall < 0) return;
  result->fidelity = phases[0].normalised_rms;
  result->fidelity_overall = phases[0].overall;
}

// the last window of the run, for expect.recovered: |q|, |q̇| and the soles' tilt
void RecordEndWindow(const mjModel* m, const mjData* d, const ReducedModel& model,
                     const Eigen::VectorXd& q, bool controlled, bool first, EndWindow* window) {
  double tilt = 0;
  for (int body : model.contact_bodies) {
    tilt = std::max(tilt, std::acos(std::clamp(d->xmat[9 * body + 8], -1.0, 1.0)));
  }
  const double qdot =
      (model.U.transpose() * Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv)).norm();
  window->q_max = first ? q.norm() : std::max(window->q_max, q.norm());
  window->qdot_max = first ? qdot : std::max(window->qdot_max, qdot);
  window->tilt_max = first ? tilt : std::max(window->tilt_max, tilt);
  window->controlled = (first || window->controlled) && controlled;
}

// the largest |τ| applied, its actuator and time
void RecordTorque(const mjModel* m, const Eigen::VectorXd& tau, double time, RunResult* result) {
  int actuator = 0;
  const double tau_max = tau.cwiseAbs().maxCoeff(&actuator);
  if (tau_max > result->torque_max) {
    result->torque_max = tau_max;
    result->torque_max_actuator = ObjectName(m, mjOBJ_ACTUATOR, actuator, "actuator");
    result->torque_max_time = time;
  }
}

void RecordCapturePoint(const CapturePoint& capture, double time, bool first,
                        RunResult* result) {
  if (first || capture.margin < result->capture_margin_min) {
    result->capture_margin_min = capture.margin;
    result->capture_margin_min_time = time;
  }
  if (capture.margin < 0 && result->capture_outside_time < 0) {
    result->capture_outside_time = time;
  }
}

// the largest sole tilt of the running controller's contacts, and how long one was over the
// threshold
void RecordTilt(const mjData* d, const std::vector<int>& contacts, double threshold,
                double time, double dt, RunResult* result) {
  bool tilted = false;
  for (int body : contacts) {
    const double tilt = std::acos(std::clamp(d->xmat[9 * body + 8], -1.0, 1.0));
    result->foot_tilt_max = std::max(result->foot_tilt_max, tilt);
    tilted = tilted || tilt > threshold;
  }
  if (tilted) result->tilted_time += dt;
  if (tilted && result->first_tilt_time < 0) result->first_tilt_time = time;
}

// where the run ended against the last controller's nominal pose, and how far bodies moved
void RecordEnd(const RunSetup& setup, mjData* d, const std::vector<double>& start_x,
               const FootForces& forces, RunResult* result) {
  const mjModel* m = setup.robot.model();
  const ReducedModel& last = result->models.back();
  MjDataPtr nominal = setup.robot.MakeData();
  mju_copy(nominal->qpos, last.qpos0.data(), m->nq);
  mj_kinematics(m, nominal.get());
  mj_comPos(m, nominal.get());
  mj_kinematics(m, d);
  mj_comPos(m, d);
  result->final_com_error = (Eigen::Map<const Eigen::Vector3d>(d->subtree_com) -
                             Eigen::Map<const Eigen::Vector3d>(nominal->subtree_com))
                                .norm();
  const Eigen::VectorXd error =
      PoseDifference(m, last.qpos0, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
  result->final_joint_error = error.tail(m->nv - 6).cwiseAbs().maxCoeff();
  for (size_t i = 0; i < setup.tracked.size(); ++i) {
    const int body = setup.tracked[i];
    result->forward_motion.emplace_back(setup.robot.BodyName(body),
                                        d->xpos[3 * body] - start_x[i]);
  }
  for (size_t b = 0; b < setup.foot_list.size() && b < forces.fz.size(); ++b) {
    result->final_fz.emplace_back(setup.robot.BodyName(setup.foot_list[b]), forces.fz[b]);
  }
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunCallbacks& callbacks) {
  RunSetup setup = BuildRunSetup(scenario);
  const Robot& robot = setup.robot;
  const mjModel* m = robot.model();
  const double dt = m->opt.timestep;
  const std::vector<int>& foot_list = setup.foot_list;
  ControllerSequence& sequence = *setup.sequence;
  std::vector<BalanceController>& controllers = setup.controllers;

  RunResult result;
  result.timestep = dt;
  result.models = setup.models;
  MjDataPtr data = robot.MakeData();
  mjData* d = data.get();
  const Eigen::VectorXd initial = InitialPose(scenario, robot);
  result.push_bounds =
      PushBounds(robot, initial, setup.contact_sets[0], scenario.pushes, setup.push_bodies);
  {
    MjDataPtr scratch = robot.MakeData();
    result.capture_omega =
        ComputeSupportMargins(m, scratch.get(), initial, setup.contact_sets[0]).lipm_omega;
  }
  mju_copy(d->qpos, initial.data(), m->nq);
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  const double minimum_height =
      scenario.fall_height_fraction * d->xpos[3 * setup.root_body + 2];
  std::vector<double> start_x;
  for (int body : setup.tracked) start_x.push_back(d->xpos[3 * body]);

  int active = 0;
  BalanceController* controller = &controllers[0];
  controller->Reset(d);
  for (BalanceController& c : controllers) c.set_qp_log(callbacks.qp_log);
  SolverCheck solver_check(&MakeSolver, scenario.solver_check, dt);
  std::vector<LoggedQp> check_log;  // the checked step's problem, without callbacks.qp_log
  // each controller's reduced model under its lqr and observer, from the state it starts at
  std::unique_ptr<ReducedSimulation> reduced =
      StartReducedSimulation(*controller, scenario.controllers[0], m, d);
  std::vector<PhaseFidelity> phases;
  auto fidelity = std::make_unique<FidelityMeter>(0, controller->model().k);
  result.solver = scenario.controllers[0].solver;

  Trajectory& trajectory = result.trajectory;
  trajectory.columns = TrajectoryColumns(robot, setup.k_max, foot_list);
  if (callbacks.on_columns) callbacks.on_columns(trajectory.columns);
  const long steps = std::lround(scenario.duration / dt);
  const int progress_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
  // the steps of expect.recovered's window: the last ones, at least one
  const long window_steps = std::clamp(
      std::lround(scenario.expect.recovery.window / dt), 1L, std::max(1L, steps));
  result.end_window.window = window_steps * dt;
  if (callbacks.keep_trajectory) trajectory.rows.reserve(steps);
  double wall_us = 0;
  FootForces forces;

  const std::vector<int> hinges = HingeJoints(m);
  std::vector<double> theta(hinges.size());
  for (long step = 0; step < steps; ++step) {
    const double time = d->time;
    for (size_t j = 0; j < hinges.size(); ++j) theta[j] = d->qpos[m->jnt_qposadr[hinges[j]]];
    const ReducedModel& model = controller->model();
    const ControllerSpec& spec = scenario.controllers[active];
    auto start = std::chrono::steady_clock::now();
    mj_step1(m, d);  // kinematics and velocities at `time`
    const double step1_us = MicrosecondsSince(start);
    // after a fall the controller is switched off and the robot is simulated passively
    const bool controlled = !result.fell;
    if (controlled) {
      controller->set_contact_weights(spec.parameters.w_c * sequence.weight_scale());
    }
    const bool checked = controlled && solver_check.Due(step);
    if (checked && !callbacks.qp_log) controller->set_qp_log(&check_log);
    ControlStep control = controlled ? controller->Step(d) : PassiveStep(m, d, model);
    if (checked && !callbacks.qp_log) controller->set_qp_log(nullptr);
    mju_copy(d->ctrl, control.tau.data(), m->nu);
    std::vector<PushArrow> arrows =
        ApplyPushes(m, d, scenario.pushes, setup.push_bodies, time);
    auto step2_start = std::chrono::steady_clock::now();
    mj_step2(m, d);
    result.timing.step_us.Add(step1_us + MicrosecondsSince(step2_start));
    if (controlled) {
      // a logged step also formulates the full qp: not timed
      if (!checked) {
        result.timing.control_us.Add(control.total_us);
        result.timing.qp_us.Add(control.qp_us);
      }
      ++result.solves;
    }
    wall_us += MicrosecondsSince(start);
    if (controlled) {
      RecordJointLimits(m, d, time, dt, &result.joint_limits);
      RecordTorque(m, control.tau, time, &result);
    }
    if (checked) {
      const std::vector<LoggedQp>& log = callbacks.qp_log ? *callbacks.qp_log : check_log;
      if (!log.empty()) solver_check.Check(spec.solver, log.back());
      check_log.clear();
    }
    // mujoco resets mjData when the accelerations, positions or velocities blow up: the run
    // ends there
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
        d->warning[mjWARN_BADQVEL].number > 0) {
      if (!result.fell) {
        result.fell = true;
        result.fall_time = time;
        result.fall_reason = "the simulation diverged";
      }
      result.simulated = time;
      break;
    }

    // the record of `time`: mj_step2 left the kinematics and contact forces of that state.
    // the running controller's reduced model runs one period on
    RowInputs row;
    row.q_reduced = reduced->state().head(model.k);
    reduced->Step();
    if (controlled) fidelity->Add(time, control.y, row.q_reduced);
    const CapturePoint capture =
        MeasureCapturePoint(m, d, controller->surfaces(), result.capture_omega);
    if (controlled) RecordCapturePoint(capture, time, step == 0, &result);
    if (step >= steps - window_steps) {
      RecordEndWindow(m, d, model, control.y, controlled, step == steps - window_steps,
                      &result.end_window);
      result.end_window.capture_margin = capture.margin;
    }
    forces = MeasureFootForces(m, d, foot_list);
    row.time = time;
    row.controller = active;
    row.controlled = controlled;
    row.control = &control;
    row.contacts = &model.contact_bodies;
    row.capture_point = capture.xi;
    row.forces = &forces;
    for (const PushArrow& arrow : arrows) row.push += arrow.force;
    row.theta = &theta;
    std::vector<double> values = TrajectoryRow(d, setup.root_body, setup.k_max, foot_list, row);
    if (callbacks.on_row) callbacks.on_row(values);
    if (callbacks.keep_trajectory) trajectory.rows.push_back(std::move(values));

    const double q_norm = control.y.norm();
    if (scenario.expect.q_within && q_norm > scenario.expect.q_within->limit &&
        result.q_exceed_time < 0) {
      result.q_exceed_time = time;
    }
    if (controlled) RecordComError(d, setup.nominal_coms[active], time, scenario, &result);
    result.q_max = std::max(result.q_max, q_norm);
    result.final_q = q_norm;
    RecordTilt(d, model.contact_bodies, scenario.expect.tilt_threshold, time, dt, &result);
    if (callbacks.on_step) callbacks.on_step(time, m, d, arrows);

    const bool diverged = !Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq).allFinite();
    if (!result.fell) {
      std::string reason = diverged
                               ? "the simulation diverged"
                               : FallReason(m, d, setup.feet, setup.root_body, minimum_height);
      if (!reason.empty()) {
        result.fell = true;
        result.fall_time = time;
        result.fall_reason = reason;
      }
    }
    result.simulated = d->time;
    if (diverged) break;
    // the switching rules judge the state at `time`; the next controller starts at the next
    // step from the measured state (its observer at Ûᵀ(θ ⊖ θ₀), Ûᵀθ̇)
    if (!result.fell) {
      auto fz = [&](int body) {
        auto it = std::find(foot_list.begin(), foot_list.end(), body);
        return forces.fz[it - foot_list.begin()];
      };
      if (sequence.Update(time, fz, JointErrorSquared(m, model.qpos0, d))) {
        active = sequence.current();
        controller = &controllers[active];
        controller->Reset(d);
        phases.push_back(fidelity->Result());
        reduced = StartReducedSimulation(*controller, scenario.controllers[active], m, d);
        fidelity = std::make_unique<FidelityMeter>(active, controller->model().k);
      }
    }
    if (callbacks.on_progress && (step + 1) % progress_every == 0) {
      callbacks.on_progress(d->time, scenario.duration);
    }
  }
  result.switches = sequence.switches();
  for (const BalanceController& c : controllers) result.failed_solves += c.failed_solves();
  for (const BalanceController& c : controllers) {
    if (c.mpc()) result.mpc_solves += c.mpc()->solves();
    if (c.mpc()) result.mpc_constrained += c.mpc()->constrained();
    result.mpc_fallbacks += c.mpc_fallbacks();
  }
  phases.push_back(fidelity->Result());
  ReportFidelity(phases, &result);
  if (result.simulated > 0) RecordEnd(setup, d, start_x, forces, &result);
  result.timing.wall_seconds = wall_us * 1e-6;
  result.solver_check = solver_check.result();
  return result;
}

}  // namespace hbal
