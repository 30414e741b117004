// a recorder: one measurement of a run, owned in one place. RunScenario (simulation.h) shows
// every recorder the run's start, each step and the end; each writes what it measured into the
// RunResult. the expectations' measurements are recorders (scenario/expectation.h).
#ifndef HBAL_SCENARIO_RECORDER_H_
#define HBAL_SCENARIO_RECORDER_H_

#include <algorithm>
#include <cmath>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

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

// one step: the state at `time` as mj_step2 left it (its kinematics and contact forces)
struct StepView {
  long step;
  double time, dt;
  const mjModel* m;
  const mjData* d;
  bool controlled;                   // the controller ran (the robot had not fallen before)
  int controller;                    // the running one
  const ReducedModel& model;         // its reduced model
  const ControlStep& control;        // its step (the passive one after a fall): y, tau, ...
  const Eigen::VectorXd& q_reduced;  // its reduced model's q under its own lqr (eq. 3)
  const CapturePoint& capture;       // against the model's contact bodies
  const FootForces& forces;          // on setup.foot_list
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

// rad: the tilt of a body's z axis from the vertical (a sole's from the floor), at d's kinematics
inline double SoleTilt(const mjData* d, int body) {
  return std::acos(std::clamp(d->xmat[9 * body + 8], -1.0, 1.0));
}

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Start(const RunStart& /*start*/, RunResult* /*result*/) {}
  virtual void Step(const StepView& /*step*/, RunResult* /*result*/) {}
  virtual void Switch(const SwitchView& /*to*/, RunResult* /*result*/) {}
  virtual void End(const RunEnd& /*end*/, RunResult* /*result*/) {}
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_RECORDER_H_
