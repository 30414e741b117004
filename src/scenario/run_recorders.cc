#include "scenario/run_recorders.h"

#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "scenario/expectation.h"  // RoundedSeconds
#include "scenario/measurements.h"
#include "scenario/report.h"
#include "scenario/trajectory.h"

namespace hbal {
namespace {

// the controlled steps' qps, those that failed, and with controller: mpc its own qps
class SolveCounter : public Recorder {
 public:
  void Control(const ControlView& period, RunResult* result) override {
    if (period.controlled) ++result->solves;
  }
  void End(const RunEnd& end, RunResult* result) override {
    for (const BalanceController& c : end.setup.controllers) {
      result->failed_solves += c.failed_solves();
    }
    for (const BalanceController& c : end.setup.controllers) {
      if (c.mpc()) result->mpc_solves += c.mpc()->solves();
      if (c.mpc()) result->mpc_constrained += c.mpc()->constrained();
      result->mpc_fallbacks += c.mpc_fallbacks();
    }
  }
};

class Solves : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<SolveCounter>();
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["solves"] = result.solves;
    (*summary)["failed_solves"] = result.failed_solves;
    // only with a controller: mpc (an lqr run's summary is unchanged)
    if (result.mpc_solves > 0) {
      (*summary)["mpc"] = {{"solves", result.mpc_solves},
                           {"fallbacks", result.mpc_fallbacks},
                           {"constrained", result.mpc_constrained}};
    }
  }
};

// of the controlled steps, except those logged for the solver check; the loop's wall time
class Timer : public Recorder {
 public:
  void Control(const ControlView& period, RunResult* result) override {
    RunTiming& t = result->timing;
    t.step_us.Add(period.step_us);
    // a logged step also formulates the full qp: not timed
    if (period.controlled && !period.checked) {
      t.control_us.Add(period.control.total_us);
      t.qp_us.Add(period.control.qp_us);
    }
    wall_us_ += period.period_us;
  }
  void End(const RunEnd&, RunResult* result) override {
    result->timing.wall_seconds = wall_us_ * 1e-6;
  }

 private:
  double wall_us_ = 0;
};

class Timing : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override { return std::make_unique<Timer>(); }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    const RunTiming& t = result.timing;
    (*summary)["timing"] = {
        {"control_us_median", t.control_us.Median()},
        {"control_us_p99", t.control_us.Quantile(0.99)},
        {"qp_us_median", t.qp_us.Median()},
        {"qp_us_p99", t.qp_us.Quantile(0.99)},
        {"qp_solver", result.solver},
        {"step_us_median", t.step_us.Median()},
        {"wall_seconds", t.wall_seconds},
        {"realtime_factor", t.wall_seconds > 0 ? result.simulated / t.wall_seconds : 0}};
  }
};

// the joint-limit constraints mujoco applied while controlled (measurements.h)
class JointLimitRecorder : public Recorder {
 public:
  void Control(const ControlView& period, RunResult* result) override {
    if (period.controlled) {
      RecordJointLimits(period.m, period.d, period.time, period.dt, &result->joint_limits);
    }
  }
};

class JointLimits : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<JointLimitRecorder>();
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    nlohmann::json& limits = (*summary)["joint_limits"] = nlohmann::json::array();
    for (const JointLimitEvent& e : result.joint_limits) {
      limits.push_back({{"joint", e.joint},
                        {"first_time", RoundedSeconds(e.first_time)},
                        {"seconds", RoundedSeconds(e.seconds)},
                        {"max_torque", e.max_torque}});
    }
  }
};

// the actuators the controllers held at a bound of the model's, and the servos made motors
class TorqueBoundRecorder : public Recorder {
 public:
  void Start(const RunStart& start, RunResult* result) override {
    bounds_ = ReadActuatorBounds(start.m);
    result->bounded_actuators = bounds_.Count();
    result->motors_made = start.setup.motors_made;
  }
  void Control(const ControlView& period, RunResult* result) override {
    if (period.controlled && result->bounded_actuators > 0) {
      RecordTorqueBounds(period.m, bounds_, period.control.tau, period.time, period.dt,
                         &result->torque_bounds);
    }
  }

 private:
  ActuatorBounds bounds_;
};

class TorqueBounds : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<TorqueBoundRecorder>();
  }
  void Summarise(const Scenario& scenario, const RunResult& result,
                 nlohmann::json* summary) const override {
    nlohmann::json active = nlohmann::json::array();
    for (const TorqueBoundEvent& e : result.torque_bounds) {
      active.push_back({{"actuator", e.actuator},
                        {"bound", e.upper ? "upper" : "lower"},
                        {"value", e.bound},
                        {"first_time", RoundedSeconds(e.first_time)},
                        {"seconds", RoundedSeconds(e.seconds)}});
    }
    (*summary)["actuators"] = {
        {"mode", scenario.actuators == ActuatorMode::kTorque ? "torque" : "model"},
        {"motors_made", result.motors_made},
        {"bounded", result.bounded_actuators},
        {"bounds_active", active}};
  }
};

// the largest |τ| the controllers applied, its actuator and when; and when a |τ| first passed
// the runaway bound (simulation.h): a fall after that is the simulation diverging, said so
class TorqueRecorder : public Recorder {
 public:
  void Start(const RunStart& start, RunResult* result) override {
    result->torque_runaway_bound = RunawayTorque(start.m, start.d);
  }
  void Control(const ControlView& period, RunResult* result) override {
    if (!period.controlled) return;
    int actuator = 0;
    const double tau_max = period.control.tau.cwiseAbs().maxCoeff(&actuator);
    if (tau_max > result->torque_max) {
      result->torque_max = tau_max;
      result->torque_max_actuator = ObjectName(period.m, mjOBJ_ACTUATOR, actuator, "actuator");
      result->torque_max_time = period.time;
    }
    if (result->torque_runaway_time < 0 && !(tau_max <= result->torque_runaway_bound)) {
      result->torque_runaway_time = period.time;
    }
  }
  void End(const RunEnd&, RunResult* result) override {
    const double runaway = result->torque_runaway_time;
    if (!result->fell || runaway < 0 || runaway > result->fall_time) return;
    char reason[160];
    std::snprintf(reason, sizeof(reason),
                  "the simulation diverged: torques past %.3g N·m from %.3f s",
                  result->torque_runaway_bound, runaway);
    const std::string was = result->fall_reason;
    result->fall_reason = reason;
    if (was != "the simulation diverged") result->fall_reason += " (then " + was + ")";
  }
};

class TorqueMax : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<TorqueRecorder>();
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["torque_max"] = {
        {"value", result.torque_max},
        {"actuator", result.torque_max_actuator},
        {"time", RoundedSeconds(result.torque_max_time)},
        {"runaway_bound", result.torque_runaway_bound},
        {"runaway_time", TimeOrNull(result.torque_runaway_time)}};
  }
};

// each push against its ankle-strategy bound at the initial pose (measurements.h)
class PushBoundRecorder : public Recorder {
 public:
  void Start(const RunStart& start, RunResult* result) override {
    const RunSetup& setup = start.setup;
    const Eigen::VectorXd initial = Eigen::Map<const Eigen::VectorXd>(start.d->qpos, start.m->nq);
    result->push_bounds = PushBounds(setup.robot, initial, setup.contact_sets[0],
                                     start.scenario.pushes, setup.push_bodies,
                                     start.scenario.path);
  }
};

class PushBoundsMeasurement : public Measurement {
 public:
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<PushBoundRecorder>();
  }
  void Summarise(const Scenario& scenario, const RunResult& result,
                 nlohmann::json* summary) const override {
    nlohmann::json& pushes = (*summary)["pushes"] = nlohmann::json::array();
    for (size_t i = 0; i < result.push_bounds.size(); ++i) {
      const PushSpec& push = scenario.pushes[i];
      const PushBound& bound = result.push_bounds[i];
      nlohmann::json entry = {{"body", push.body},
                              {"horizontal_force", bound.force},
                              {"duration", RoundedSeconds(push.end - push.start)},
                              {"ankle_bound_force", nullptr},
                              {"ankle_bound_impulse", nullptr},
                              {"fraction_of_bound", nullptr}};
      if (bound.bound_force) {
        entry["ankle_bound_force"] = *bound.bound_force;
        entry["ankle_bound_impulse"] = *bound.bound_impulse;
        entry["fraction_of_bound"] = bound.force / *bound.bound_force;
      }
      pushes.push_back(entry);
    }
  }
};

class TrajectoryRecorder : public Recorder {
 public:
  explicit TrajectoryRecorder(const RunCallbacks& callbacks) : callbacks_(callbacks) {}
  void Start(const RunStart& start, RunResult* result) override {
    setup_ = &start.setup;
    hinges_ = HingeJoints(start.m);
    theta_.resize(hinges_.size());
    Trajectory& trajectory = result->trajectory;
    trajectory.columns = TrajectoryColumns(setup_->robot, setup_->k_max, setup_->foot_list);
    if (callbacks_.on_columns) callbacks_.on_columns(trajectory.columns);
    if (callbacks_.keep_trajectory) trajectory.rows.reserve(start.steps);
  }
  void Step(const StepView& s, RunResult* result) override {
    for (size_t j = 0; j < hinges_.size(); ++j) theta_[j] = s.qpos[s.m->jnt_qposadr[hinges_[j]]];
    RowInputs row;
    row.time = s.time;
    row.controller = s.controller;
    row.controlled = s.controlled;
    row.control = &s.control;
    row.q_reduced = s.q_reduced;
    row.contacts = &s.model.contact_bodies;
    row.capture_point = s.capture.xi;
    row.forces = &s.forces;
    for (const PushArrow& arrow : s.pushes) row.push += arrow.force;
    row.theta = &theta_;
    std::vector<double> values =
        TrajectoryRow(s.d, setup_->root_body, setup_->k_max, setup_->foot_list, row);
    if (callbacks_.on_row) callbacks_.on_row(values);
    if (callbacks_.keep_trajectory) result->trajectory.rows.push_back(std::move(values));
  }

 private:
  const RunCallbacks& callbacks_;
  const RunSetup* setup_ = nullptr;
  std::vector<int> hinges_;
  std::vector<double> theta_;
};

}  // namespace

const std::vector<std::unique_ptr<Measurement>>& RunMeasurements() {
  static const std::vector<std::unique_ptr<Measurement>> measurements = [] {
    std::vector<std::unique_ptr<Measurement>> list;
    list.push_back(std::make_unique<Solves>());
    list.push_back(std::make_unique<Timing>());
    list.push_back(std::make_unique<JointLimits>());
    list.push_back(std::make_unique<TorqueMax>());
    list.push_back(std::make_unique<TorqueBounds>());
    list.push_back(std::make_unique<PushBoundsMeasurement>());
    return list;
  }();
  return measurements;
}

std::unique_ptr<Recorder> MakeTrajectoryRecorder(const RunCallbacks& callbacks) {
  return std::make_unique<TrajectoryRecorder>(callbacks);
}

}  // namespace hbal
