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
#include "scenario/expectation.h"
#include "scenario/measurements.h"
#include "scenario/poses.h"
#include "scenario/recorder.h"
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

  int active = 0;
  BalanceController* controller = &controllers[0];
  controller->Reset(d);
  for (BalanceController& c : controllers) c.set_qp_log(callbacks.qp_log);
  SolverCheck solver_check(&MakeSolver, scenario.solver_check, dt);
  std::vector<LoggedQp> check_log;  // the checked step's problem, without callbacks.qp_log
  // each controller's reduced model under its lqr and observer, from the state it starts at
  std::unique_ptr<ReducedSimulation> reduced =
      StartReducedSimulation(*controller, scenario.controllers[0], m, d);
  result.solver = scenario.controllers[0].solver;

  Trajectory& trajectory = result.trajectory;
  trajectory.columns = TrajectoryColumns(robot, setup.k_max, foot_list);
  if (callbacks.on_columns) callbacks.on_columns(trajectory.columns);
  const long steps = std::lround(scenario.duration / dt);
  const int progress_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
  // every expectation's measurement
  std::vector<std::unique_ptr<Recorder>> recorders;
  for (const auto& expectation : scenario.expect.all()) {
    if (std::unique_ptr<Recorder> recorder = expectation->MakeRecorder()) {
      recorders.push_back(std::move(recorder));
    }
  }
  for (auto& recorder : recorders) recorder->Start({scenario, setup, m, d, steps, dt}, &result);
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
    const CapturePoint capture =
        MeasureCapturePoint(m, d, controller->surfaces(), result.capture_omega);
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

    const StepView view{step,  time,    dt,           m,       d,     controlled,
                        active, model, control, row.q_reduced, capture, forces};
    for (auto& recorder : recorders) recorder->Step(view, &result);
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
        reduced = StartReducedSimulation(*controller, scenario.controllers[active], m, d);
        for (auto& recorder : recorders) {
          recorder->Switch({time, active, controller->model()}, &result);
        }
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
  // the end against the last controller's nominal pose
  if (result.simulated > 0) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
  }
  for (auto& recorder : recorders) {
    recorder->End({setup, m, d, result.simulated > 0, forces}, &result);
  }
  result.timing.wall_seconds = wall_us * 1e-6;
  result.solver_check = solver_check.result();
  return result;
}

}  // namespace hbal
