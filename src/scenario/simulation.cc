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
#include "model/tangent.h"

namespace hbal {
namespace {

double MicrosecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

// errors found while running name the scenario line they come from
[[noreturn]] void FailAt(const Scenario& scenario, int line, const std::string& message) {
  throw Error(scenario.path + ":" + std::to_string(line) + ": " + message);
}

std::unique_ptr<QpSolver> MakeSolver(const std::string& name) {
  if (name == "ipopt") return std::make_unique<IpoptQpSolver>();
  if (name == "active_set") return std::make_unique<ActiveSetQpSolver>();
  throw Error("unknown solver '" + name + "'");
}

// the vertical contact force on each body of `bodies` from the floor (N) and its centre of
// pressure (world x, y; NaN without force)
struct FootForces {
  std::vector<double> fz;
  std::vector<Eigen::Vector2d> cop;
};
FootForces MeasureFootForces(const mjModel* m, const mjData* d, const std::vector<int>& bodies) {
  FootForces out;
  out.fz.assign(bodies.size(), 0.0);
  std::vector<Eigen::Vector2d> moment(bodies.size(), Eigen::Vector2d::Zero());
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const int body1 = m->geom_bodyid[contact.geom1], body2 = m->geom_bodyid[contact.geom2];
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // the force of geom1 on geom2, rotated from the contact frame to the world
    double world_z = 0;
    for (int axis = 0; axis < 3; ++axis) world_z += local[axis] * contact.frame[3 * axis + 2];
    for (size_t b = 0; b < bodies.size(); ++b) {
      double fz = 0;
      if (body2 == bodies[b] && body1 == 0) fz = world_z;
      if (body1 == bodies[b] && body2 == 0) fz = -world_z;
      out.fz[b] += fz;
      moment[b] += fz * Eigen::Vector2d(contact.pos[0], contact.pos[1]);
    }
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    out.cop.push_back(out.fz[b] > 1e-9 ? Eigen::Vector2d(moment[b] / out.fz[b])
                                       : Eigen::Vector2d::Constant(std::nan("")));
  }
  return out;
}

// why the robot fell, or empty: a body other than the feet touches the floor, or the root body
// is below `minimum_height`
std::string FallReason(const mjModel* m, const mjData* d, const std::set<int>& feet,
                       int root_body, double minimum_height) {
  for (int i = 0; i < d->ncon; ++i) {
    const int body1 = m->geom_bodyid[d->contact[i].geom1];
    const int body2 = m->geom_bodyid[d->contact[i].geom2];
    if (body1 != 0 && body2 != 0) continue;
    const int body = body1 == 0 ? body2 : body1;
    if (!feet.count(body)) {
      return std::string("body '") + mj_id2name(m, mjOBJ_BODY, body) + "' touched the floor";
    }
  }
  if (d->xpos[3 * root_body + 2] < minimum_height) {
    return std::string("body '") + mj_id2name(m, mjOBJ_BODY, root_body) + "' dropped below " +
           std::to_string(minimum_height) + " m";
  }
  return "";
}

// sets xfrc_applied for the pushes acting at `time` (at the body's com, or at a point of the body
// with the moment of the force about the com)
std::vector<PushArrow> ApplyPushes(const mjModel* m, mjData* d, const std::vector<PushSpec>& pushes,
                                   const std::vector<int>& push_bodies, double time) {
  std::vector<PushArrow> arrows;
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (size_t i = 0; i < pushes.size(); ++i) {
    const PushSpec& push = pushes[i];
    if (time < push.start - 1e-12 || time >= push.end - 1e-12) continue;
    const int b = push_bodies[i];
    Eigen::Map<const Eigen::Vector3d> com(d->xipos + 3 * b);
    Eigen::Vector3d point = com;
    if (push.at_point) {
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->xmat + 9 * b);
      point = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + rotation * push.point;
    }
    const Eigen::Vector3d torque = (point - com).cross(push.force);
    for (int axis = 0; axis < 3; ++axis) {
      d->xfrc_applied[6 * b + axis] += push.force[axis];
      d->xfrc_applied[6 * b + 3 + axis] += torque[axis];
    }
    arrows.push_back({point, push.force});
  }
  return arrows;
}

// a keyframe, or a pose generated with `contacts` fixed
Eigen::VectorXd ResolvePose(const Robot& robot, const PoseRef& pose,
                            const std::vector<std::string>& contacts) {
  if (!pose.generated) return robot.PoseQpos(pose.keyframe);
  PoseSpec spec = pose.spec;
  spec.fixed = contacts;
  return SolvePoseIk(robot, spec).qpos;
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

}  // namespace

int Trajectory::Column(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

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
  if (scenario.controllers.size() != 1) {
    FailAt(scenario, scenario.controllers[1].line,
           "switching between controllers is not implemented yet; give one controller");
  }

  RunResult result;
  std::vector<BalanceController> controllers;
  controllers.reserve(scenario.controllers.size());
  std::set<int> feet;
  for (const ControllerSpec& spec : scenario.controllers) {
    try {
      DeriveOptions options;
      options.contacts = spec.contacts;
      options.order = spec.order;
      options.method = spec.method == "analytic" ? TermsMethod::kAnalytic : TermsMethod::kSampled;
      options.sampling = spec.sampling;
      result.models.push_back(DeriveReducedModel(
          robot, ResolvePose(robot, spec.nominal_pose, spec.contacts), options));
      controllers.emplace_back(robot, result.models.back(), spec.parameters,
                               MakeSolver(spec.solver));
    } catch (const Error& e) {
      FailAt(scenario, spec.line, "controller '" + spec.name + "': " + e.what());
    }
    for (int body : robot.BodyIds(spec.contacts)) feet.insert(body);
  }
  std::vector<int> push_bodies;
  for (const PushSpec& push : scenario.pushes) {
    try {
      push_bodies.push_back(robot.BodyId(push.body));
    } catch (const Error& e) {
      FailAt(scenario, push.line, e.what());
    }
  }
  const std::vector<int> foot_list(feet.begin(), feet.end());

  // the initial state: the pose at rest
  MjDataPtr data = robot.MakeData();
  mjData* d = data.get();
  Eigen::VectorXd initial;
  try {
    initial = ResolvePose(robot, scenario.initial_pose, scenario.controllers[0].contacts);
  } catch (const Error& e) {
    FailAt(scenario, std::max(1, scenario.initial_pose.line),
           std::string("initial_pose: ") + e.what());
  }
  mju_copy(d->qpos, initial.data(), m->nq);
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  const double minimum_height = scenario.fall_height_fraction * d->xpos[3 * root_body + 2];

  BalanceController* controller = &controllers[0];
  const ReducedModel& model = controller->model();
  const int k = model.k;
  controller->Reset(d);
  controller->set_qp_log(callbacks.qp_log);
  const ControllerSpec& first = scenario.controllers[0];
  ReducedSimulation reduced(model.A, model.B, controller->lqr(), m->opt.timestep,
                            first.parameters.observer_poles[0], first.parameters.observer_poles[1]);
  {
    Eigen::VectorXd x0(2 * model.k);
    x0 << model.ReducedCoordinates(m, initial),
        model.U.transpose() * Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv);
    reduced.Reset(x0);
  }
  Eigen::VectorXd fidelity_sum = Eigen::VectorXd::Zero(model.k);
  double reduced_norm_max = 0, difference_sum = 0;
  long fidelity_steps = 0;
  result.solver = scenario.controllers[0].solver;

  Trajectory& trajectory = result.trajectory;
  trajectory.columns = {"time", "controller"};
  for (const char* prefix : {"q", "qred", "qhat", "qdhat", "u", "ua"}) {
    for (int i = 1; i <= k; ++i) trajectory.columns.push_back(prefix + std::to_string(i));
  }
  for (const char* column : {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy",
                             "base_qz", "com_x", "com_y", "com_z"}) {
    trajectory.columns.push_back(column);
  }
  for (int body : foot_list) {
    for (const char* prefix : {"fz_", "copx_", "copy_"}) {
      trajectory.columns.push_back(prefix + robot.BodyName(body));
    }
  }
  for (const char* column : {"push_x", "push_y", "push_z", "qp_status"}) {
    trajectory.columns.push_back(column);
  }
  for (int i = 0; i < m->nu; ++i) {
    trajectory.columns.push_back(std::string("tau_") + mj_id2name(m, mjOBJ_ACTUATOR, i));
  }

  const double dt = m->opt.timestep;
  const long steps = std::lround(scenario.duration / dt);
  const int progress_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
  trajectory.rows.reserve(steps);
  result.timing.control_us.reserve(steps);
  result.timing.qp_us.reserve(steps);
  result.timing.step_us.reserve(steps);
  double wall_us = 0;

  for (long step = 0; step < steps; ++step) {
    const double time = d->time;
    auto start = std::chrono::steady_clock::now();
    mj_step1(m, d);  // kinematics and velocities at `time`
    const double step1_us = MicrosecondsSince(start);
    // after a fall the controller is switched off and the robot is simulated passively
    const bool controlled = !result.fell;
    ControlStep control = controlled ? controller->Step(d) : PassiveStep(m, d, model);
    mju_copy(d->ctrl, control.tau.data(), m->nu);
    std::vector<PushArrow> arrows = ApplyPushes(m, d, scenario.pushes, push_bodies, time);
    auto step2_start = std::chrono::steady_clock::now();
    mj_step2(m, d);
    result.timing.step_us.push_back(step1_us + MicrosecondsSince(step2_start));
    if (controlled) {
      result.timing.control_us.push_back(control.total_us);
      result.timing.qp_us.push_back(control.qp_us);
    }
    if (controlled) ++result.solves;
    wall_us += MicrosecondsSince(start);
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
    row.push_back(0);
    row.insert(row.end(), control.y.begin(), control.y.end());
    // the reduced model's q at `time`, then one period on
    const Eigen::VectorXd q_reduced = reduced.state().head(k);
    row.insert(row.end(), q_reduced.begin(), q_reduced.end());
    reduced.Step();
    if (controlled) {
      const Eigen::VectorXd difference = control.y - q_reduced;
      fidelity_sum += difference.cwiseAbs2();
      difference_sum += difference.squaredNorm();
      reduced_norm_max = std::max(reduced_norm_max, q_reduced.norm());
      ++fidelity_steps;
    }
    for (int i = 0; i < k; ++i) row.push_back(control.x_hat[i]);
    for (int i = 0; i < k; ++i) row.push_back(control.x_hat[k + i]);
    row.insert(row.end(), control.u_star.begin(), control.u_star.end());
    row.insert(row.end(), control.u_applied.begin(), control.u_applied.end());
    row.insert(row.end(), d->xpos + 3 * root_body, d->xpos + 3 * root_body + 3);
    row.insert(row.end(), d->xquat + 4 * root_body, d->xquat + 4 * root_body + 4);
    row.insert(row.end(), d->subtree_com, d->subtree_com + 3);
    const FootForces forces = MeasureFootForces(m, d, foot_list);
    for (size_t b = 0; b < foot_list.size(); ++b) {
      row.insert(row.end(), {forces.fz[b], forces.cop[b].x(), forces.cop[b].y()});
    }
    Eigen::Vector3d push_total = Eigen::Vector3d::Zero();
    for (const PushArrow& arrow : arrows) push_total += arrow.force;
    row.insert(row.end(), push_total.data(), push_total.data() + 3);
    row.push_back(controlled ? static_cast<double>(control.status) : -1.0);  // -1: off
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
    if (callbacks.on_progress && (step + 1) % progress_every == 0) {
      callbacks.on_progress(d->time, scenario.duration);
    }
  }
  result.failed_solves = controller->failed_solves();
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
  }
  result.timing.wall_seconds = wall_us * 1e-6;
  return result;
}

}  // namespace hbal
