// a recorder: one measurement of a run, owned in one place. RunScenario (simulation.h) shows
// every recorder the run's start, each control period, each step's state, each switch of
// controller and the end; each writes what it measured into the RunResult. a Measurement is a
// recorder with its summary.json fields: the run's own (run_recorders.h) and the expectations'
// (expectation.h).
#ifndef HBAL_SCENARIO_RECORDER_H_
#define HBAL_SCENARIO_RECORDER_H_

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include <nlohmann/json_fwd.hpp>

#include "control/balance_controller.h"
#include "reduction/reduced_model.h"
#include "scenario/measurements.h"
#include "scenario/run_setup.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal {

// the run before its first step: the initial pose at rest (mj_forward done)
struct RunStart {
  const Scenario& scenario;
  const RunSetup& setup;
  const mjModel* m;
  const mjData* d;
  long steps;  // the run's steps if it does not end early
  double dt;   // s
};

// one control period from the state at `time`: the controller's step and mj_step2. d holds
// that state's kinematics and the contact and constraint forces of the step; the last period of
// a run that blew up too (mujoco reset d)
struct ControlView {
  long step;
  double time, dt;
  const mjModel* m;
  const mjData* d;
  bool controlled;             // the controller ran (the robot had not fallen before)
  bool checked;                // the solver check logged this period's qp (its time is not kept)
  const ControlStep& control;  // the controller's step, or the passive one after a fall
  double step_us;              // wall time of mj_step1 and mj_step2
  double period_us;            // wall time of the whole period, the controller's included
};

// the state at `time` as mj_step2 left it (its kinematics and contact forces)
struct StepView {
  long step;
  double time, dt;
  const mjModel* m;
  const mjData* d;
  const Eigen::VectorXd& qpos;           // the state's positions (d->qpos is a step on)
  bool controlled;                       // as in its ControlView
  int controller;                        // the running one
  const ReducedModel& model;             // its reduced model
  const ControlStep& control;            // its step (the passive one after a fall): y, tau, ...
  const Eigen::VectorXd& q_reduced;      // its reduced model's q under its own lqr (eq. 3)
  const CapturePoint& capture;           // against the controller's soles
  const FootForces& forces;              // on setup.foot_list
  const std::vector<PushArrow>& pushes;  // the pushes acting
  // per contact body of the running controller, its sole's normal in its frame (run_setup.h)
  const std::vector<Eigen::Vector3d>& sole_up;
};

// a switch of controller, the new one to run from the next step
struct SwitchView {
  double time;
  int controller;
  const ReducedModel& model;
};

// after the last step
struct RunEnd {
  const RunSetup& setup;
  const mjModel* m;
  const mjData* d;           // the final state: kinematics and com computed when final_state
  bool final_state;          // at least one step was simulated
  const FootForces& forces;  // the last step's
};

// rad: the tilt of a sole from the floor at d's kinematics: of `up`, its normal in the body's
// frame (the body's z axis for a sole drawn level in it), from the vertical
inline double SoleTilt(const mjData* d, int body, const Eigen::Vector3d& up) {
  const double* z = d->xmat + 9 * body + 6;  // the world's z in the body's frame (row 3)
  if (up.x() == 0 && up.y() == 0 && up.z() == 1) return std::acos(std::clamp(z[2], -1.0, 1.0));
  return std::acos(std::clamp(z[0] * up.x() + z[1] * up.y() + z[2] * up.z(), -1.0, 1.0));
}
// the largest tilt of the running controller's soles in s
inline double MaxSoleTilt(const StepView& s) {
  double tilt = 0;
  for (size_t i = 0; i < s.model.contact_bodies.size(); ++i) {
    tilt = std::max(tilt, SoleTilt(s.d, s.model.contact_bodies[i], s.sole_up[i]));
  }
  return tilt;
}

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Start(const RunStart& /*start*/, RunResult* /*result*/) {}
  virtual void Control(const ControlView& /*period*/, RunResult* /*result*/) {}
  virtual void Step(const StepView& /*step*/, RunResult* /*result*/) {}
  virtual void Switch(const SwitchView& /*to*/, RunResult* /*result*/) {}
  virtual void End(const RunEnd& /*end*/, RunResult* /*result*/) {}
};

// a measurement: its recorder for a run and the fields of summary.json it fills
class Measurement {
 public:
  virtual ~Measurement() = default;
  // a new recorder for one run, or null: nothing to record (what the run records anyway)
  virtual std::unique_ptr<Recorder> MakeRecorder() const { return nullptr; }
  // its fields of summary.json
  virtual void Summarise(const Scenario& /*scenario*/, const RunResult& /*result*/,
                         nlohmann::json* /*summary*/) const {}
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_RECORDER_H_
