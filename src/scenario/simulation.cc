#include "scenario/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <Eigen/Geometry>

#include "control/active_set_qp_solver.h"
#include "control/balance_controller.h"
#include "control/ipopt_qp_solver.h"
#include "control/reduced_simulation.h"
#include "model/error.h"
#include "model/pose_ik.h"
#include "model/robot.h"
#include "model/support_polygon.h"
#include "model/tangent.h"
#include "scenario/controller_sequence.h"
#include "scenario/measurements.h"
#include "scenario/poses.h"
#include "scenario/solver_check.h"

namespace hbal {
namespace {

double MicrosecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

// errors found while running name the scenario line they come from
[[noreturn]] void FailAt(const Scenario& scenario, int line, const std::string& message) {
  // line 0: a node set by --set, with no place in the file
  throw Error(scenario.path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

std::unique_ptr<QpSolver> MakeSolver(const std::string& name) {
  if (name == "ipopt") return std::make_unique<IpoptQpSolver>();
  if (name == "active_set") return std::make_unique<ActiveSetQpSolver>();
  throw Error("unknown solver '" + name + "'");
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

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunCallbacks& callbacks) {
  InstallMujocoErrorHandler();
  std::optional<Robot> loaded;
  try {
    loaded.emplace(Robot::Load(scenario.robot));
  } catch (const Error& e) {
    throw Error(scenario.path + ": robot: " + e.what());
  }
  Robot& robot = *loaded;
  const mjModel* m = robot.model();
  if (m->njnt == 0 || m->jnt_type[0] != mjJNT_FREE) {
    throw Error(scenario.robot + ": the robot needs a free joint as its first joint");
  }
  const int root_body = m->jnt_bodyid[0];
  const double dt = m->opt.timestep;

  RunResult result;
  result.timestep = dt;
  std::vector<BalanceController> controllers;
  controllers.reserve(scenario.controllers.size());
  std::vector<std::pair<std::string, Eigen::VectorXd>> poses;  // earlier nominal poses
  std::vector<std::vector<int>> contact_sets;
  std::set<int> feet;
  int k_max = 0;
  for (const ControllerSpec& spec : scenario.controllers) {
    try {
      DeriveOptions options;
      options.contacts = spec.contacts;
      options.order = spec.order;
      options.method = spec.method == "analytic" ? TermsMethod::kAnalytic : TermsMethod::kSampled;
      options.sampling = spec.sampling;
      Eigen::VectorXd nominal = ResolvePose(robot, spec.nominal_pose, spec.contacts, poses);
      result.models.push_back(DeriveReducedModel(robot, nominal, options));
      poses.emplace_back(spec.name, nominal);
      controllers.emplace_back(robot, result.models.back(), spec.parameters,
                               MakeSolver(spec.solver));
    } catch (const Error& e) {
      FailAt(scenario, spec.line, "controller '" + spec.name + "': " + e.what());
    }
    contact_sets.push_back(result.models.back().contact_bodies);
    for (int body : contact_sets.back()) feet.insert(body);
    k_max = std::max(k_max, result.models.back().k);
  }
  std::optional<ControllerSequence> built;
  try {
    built.emplace(contact_sets, scenario.switching, dt);
  } catch (const Error& e) {
    FailAt(scenario, scenario.controllers.back().line, e.what());
  }
  ControllerSequence& sequence = *built;
  std::vector<int> push_bodies;
  for (const PushSpec& push : scenario.pushes) {
    try {
      push_bodies.push_back(robot.BodyId(push.body));
    } catch (const Error& e) {
      FailAt(scenario, push.line, e.what());
    }
  }
  const std::vector<int> foot_list(feet.begin(), feet.end());
  std::vector<int> tracked = foot_list;  // bodies whose forward motion is reported
  for (const auto& [body, distance] : scenario.expect.forward_min) {
    try {
      const int id = robot.BodyId(body);
      if (!feet.count(id)) tracked.push_back(id);
    } catch (const Error& e) {
      throw Error(scenario.path + ": expect: forward_min: " + e.what());
    }
  }
  for (const std::string& body : scenario.expect.final_support) {
    int id = -1;
    try {
      id = robot.BodyId(body);
    } catch (const Error& e) {
      throw Error(scenario.path + ": expect: final_support: " + e.what());
    }
    if (!feet.count(id)) {
      throw Error(scenario.path + ": expect: final_support: '" + body +
                  "' is no controller's contact body");
    }
  }

  // the initial state: the pose at rest
  MjDataPtr data = robot.MakeData();
  mjData* d = data.get();
  Eigen::VectorXd initial;
  try {
    initial = ResolvePose(robot, scenario.initial_pose, scenario.controllers[0].contacts, {});
  } catch (const Error& e) {
    FailAt(scenario, std::max(1, scenario.initial_pose.line),
           std::string("initial_pose: ") + e.what());
  }
  result.push_bounds =
      PushBounds(robot, initial, contact_sets[0], scenario.pushes, push_bodies);
  {
    MjDataPtr scratch = robot.MakeData();
    result.capture_omega =
        ComputeSupportMargins(m, scratch.get(), initial, contact_sets[0]).lipm_omega;
  }
  mju_copy(d->qpos, initial.data(), m->nq);
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  const double minimum_height = scenario.fall_height_fraction * d->xpos[3 * root_body + 2];
  std::vector<double> start_x;
  for (int body : tracked) start_x.push_back(d->xpos[3 * body]);

  int active = 0;
  BalanceController* controller = &controllers[0];
  controller->Reset(d);
  for (BalanceController& c : controllers) c.set_qp_log(callbacks.qp_log);
  SolverCheck solver_check(&MakeSolver, scenario.solver_check, dt);
  std::vector<LoggedQp> check_log;  // the checked step's problem, without callbacks.qp_log
  const ReducedModel& first_model = controller->model();
  const ControllerSpec& first = scenario.controllers[0];
  ReducedSimulation reduced(first_model.A, first_model.B, controller->lqr(), dt,
                            first.parameters.observer_poles[0], first.parameters.observer_poles[1]);
  {
    Eigen::VectorXd x0(2 * first_model.k);
    x0 << first_model.ReducedCoordinates(m, initial),
        first_model.U.transpose() * Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
    reduced.Reset(x0);
  }
  Eigen::VectorXd fidelity_sum = Eigen::VectorXd::Zero(first_model.k);
  double reduced_norm_max = 0, difference_sum = 0;
  long fidelity_steps = 0;
  result.solver = first.solver;

  Trajectory& trajectory = result.trajectory;
  trajectory.columns = TrajectoryColumns(robot, k_max, foot_list);
  const long steps = std::lround(scenario.duration / dt);
  const int progress_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
  trajectory.rows.reserve(steps);
  result.timing.control_us.reserve(steps);
  result.timing.qp_us.reserve(steps);
  result.timing.step_us.reserve(steps);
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
    std::vector<PushArrow> arrows = ApplyPushes(m, d, scenario.pushes, push_bodies, time);
    auto step2_start = std::chrono::steady_clock::now();
    mj_step2(m, d);
    result.timing.step_us.push_back(step1_us + MicrosecondsSince(step2_start));
    if (controlled) {
      // a logged step also formulates the full qp: not timed
      if (!checked) {
        result.timing.control_us.push_back(control.total_us);
        result.timing.qp_us.push_back(control.qp_us);
      }
      ++result.solves;
    }
    wall_us += MicrosecondsSince(start);
    if (controlled) {
      RecordJointLimits(m, d, time, dt, &result.joint_limits);
      int actuator = 0;
      const double tau_max = control.tau.cwiseAbs().maxCoeff(&actuator);
      if (tau_max > result.torque_max) {
        result.torque_max = tau_max;
        result.torque_max_actuator = ObjectName(m, mjOBJ_ACTUATOR, actuator, "actuator");
        result.torque_max_time = time;
      }
    }
    if (checked) {
      const std::vector<LoggedQp>& log = callbacks.qp_log ? *callbacks.qp_log : check_log;
      if (!log.empty()) solver_check.Check(spec.solver, log.back());
      check_log.clear();
    }
    // mujoco resets mjData when the accelerations blow up: the run ends there
    if (d->warning[mjWARN_BADQACC].number > 0) {
      if (!result.fell) {
        result.fell = true;
        result.fall_time = time;
        result.fall_reason = "the simulation diverged";
      }
      result.simulated = time;
      break;
    }

    // the record of `time`: mj_step2 left the kinematics and contact forces of that state
    std::vector<double> row;
    row.reserve(trajectory.columns.size());
    row.push_back(time);
    row.push_back(active);
    AppendPadded(&row, control.y, k_max);
    // the reduced model's q at `time`, then one period on; only until the first switch
    const bool compared = controlled && active == 0;
    if (active == 0) {
      const Eigen::VectorXd q_reduced = reduced.state().head(first_model.k);
      AppendPadded(&row, q_reduced, k_max);
      reduced.Step();
      if (compared) {
        const Eigen::VectorXd difference = control.y - q_reduced;
        fidelity_sum += difference.cwiseAbs2();
        difference_sum += difference.squaredNorm();
        reduced_norm_max = std::max(reduced_norm_max, q_reduced.norm());
        ++fidelity_steps;
      }
    } else {
      AppendPadded(&row, Eigen::VectorXd(), k_max);
    }
    AppendPadded(&row, control.x_hat.head(model.k), k_max);
    AppendPadded(&row, control.x_hat.tail(model.k), k_max);
    AppendPadded(&row, control.u_star, k_max);
    AppendPadded(&row, control.u_applied, k_max);
    row.insert(row.end(), d->xpos + 3 * root_body, d->xpos + 3 * root_body + 3);
    row.insert(row.end(), d->xquat + 4 * root_body, d->xquat + 4 * root_body + 4);
    row.insert(row.end(), d->subtree_com, d->subtree_com + 3);
    const CapturePoint capture =
        MeasureCapturePoint(m, d, model.contact_bodies, result.capture_omega);
    row.insert(row.end(), {capture.xi.x(), capture.xi.y()});
    if (controlled) {
      if (step == 0 || capture.margin < result.capture_margin_min) {
        result.capture_margin_min = capture.margin;
        result.capture_margin_min_time = time;
      }
      if (capture.margin < 0 && result.capture_outside_time < 0) {
        result.capture_outside_time = time;
      }
    }
    forces = MeasureFootForces(m, d, foot_list);
    for (size_t b = 0; b < foot_list.size(); ++b) {
      row.insert(row.end(), {forces.fz[b], forces.cop[b].x(), forces.cop[b].y()});
      row.insert(row.end(), d->xpos + 3 * foot_list[b], d->xpos + 3 * foot_list[b] + 3);
      // what the qp expected of this foot, NaN if it is not a contact of the running controller
      const auto& contacts = model.contact_bodies;
      const auto it = std::find(contacts.begin(), contacts.end(), foot_list[b]);
      const int c = static_cast<int>(it - contacts.begin());
      if (controlled && it != contacts.end() && c < control.expected_fz.size()) {
        row.insert(row.end(), {control.expected_fz[c], control.expected_cop(c, 0),
                               control.expected_cop(c, 1)});
      } else {
        row.insert(row.end(), 3, std::nan(""));
      }
    }
    Eigen::Vector3d push_total = Eigen::Vector3d::Zero();
    for (const PushArrow& arrow : arrows) push_total += arrow.force;
    row.insert(row.end(), push_total.data(), push_total.data() + 3);
    row.push_back(controlled ? static_cast<double>(control.status) : -1.0);  // -1: off
    row.insert(row.end(), theta.begin(), theta.end());
    row.insert(row.end(), control.tau.begin(), control.tau.end());
    trajectory.rows.push_back(std::move(row));

    const double q_norm = control.y.norm();
    result.q_max = std::max(result.q_max, q_norm);
    result.final_q = q_norm;
    bool tilted = false;
    for (int body : model.contact_bodies) {
      const double tilt = std::acos(std::clamp(d->xmat[9 * body + 8], -1.0, 1.0));
      result.foot_tilt_max = std::max(result.foot_tilt_max, tilt);
      tilted = tilted || tilt > scenario.expect.tilt_threshold;
    }
    if (tilted) result.tilted_time += dt;
    if (tilted && result.first_tilt_time < 0) result.first_tilt_time = time;
    if (callbacks.on_step) callbacks.on_step(time, m, d, arrows);

    const bool diverged = !Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq).allFinite();
    if (!result.fell) {
      std::string reason = diverged ? "the simulation diverged"
                                    : FallReason(m, d, feet, root_body, minimum_height);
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
      }
    }
    if (callbacks.on_progress && (step + 1) % progress_every == 0) {
      callbacks.on_progress(d->time, scenario.duration);
    }
  }
  result.switches = sequence.switches();
  for (const BalanceController& c : controllers) result.failed_solves += c.failed_solves();
  // undefined when the reduced model never moves (a push it does not see, from rest)
  if (fidelity_steps > 0 && reduced_norm_max > 1e-9) {
    const Eigen::VectorXd rms = (fidelity_sum / fidelity_steps).cwiseSqrt();
    result.fidelity = rms / reduced_norm_max;
    result.fidelity_overall = std::sqrt(difference_sum / fidelity_steps) / reduced_norm_max;
  }
  // where it ended against the last controller's nominal pose
  const ReducedModel& last = result.models.back();
  MjDataPtr nominal = robot.MakeData();
  mju_copy(nominal->qpos, last.qpos0.data(), m->nq);
  mj_kinematics(m, nominal.get());
  mj_comPos(m, nominal.get());
  if (result.simulated > 0) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    result.final_com_error = (Eigen::Map<const Eigen::Vector3d>(d->subtree_com) -
                              Eigen::Map<const Eigen::Vector3d>(nominal->subtree_com))
                                 .norm();
    const Eigen::VectorXd error =
        PoseDifference(m, last.qpos0, Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
    result.final_joint_error = error.tail(m->nv - 6).cwiseAbs().maxCoeff();
    for (size_t i = 0; i < tracked.size(); ++i) {
      result.forward_motion.emplace_back(robot.BodyName(tracked[i]),
                                         d->xpos[3 * tracked[i]] - start_x[i]);
    }
    for (size_t b = 0; b < foot_list.size() && b < forces.fz.size(); ++b) {
      result.final_fz.emplace_back(robot.BodyName(foot_list[b]), forces.fz[b]);
    }
  }
  result.timing.wall_seconds = wall_us * 1e-6;
  result.solver_check = solver_check.result();
  return result;
}

}  // namespace hbal
