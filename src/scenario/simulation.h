// runs a scenario in mujoco: the controller every step, the pushes as external forces, and a
// record of what happened.
#ifndef HBAL_SCENARIO_SIMULATION_H_
#define HBAL_SCENARIO_SIMULATION_H_

#include <any>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "control/torque_optimization.h"
#include "reduction/reduced_model.h"
#include "scenario/controller_sequence.h"
#include "scenario/duration_histogram.h"
#include "scenario/measurements.h"
#include "scenario/scenario.h"
#include "scenario/solver_check.h"
#include "scenario/trajectory.h"

namespace hbal {

struct RunTiming {
  // of the controlled steps, except those logged for the solver check; bounded in memory
  DurationHistogram control_us;  // whole controller step
  DurationHistogram qp_us;       // the torque optimisation alone
  DurationHistogram step_us;     // mj_step1 + mj_step2
  double wall_seconds = 0;       // the whole loop, callbacks excluded
};

// the reduced model (eq. 3) under one controller's lqr and observer, started from the measured
// state when that controller takes over, against the measured q while it runs: per mode the
// rms of q_full − q_reduced over the phase, over max_t |q_reduced(t)|
struct PhaseFidelity {
  int controller = 0;
  double start = 0, end = 0;      // s, the phase's first and last compared step
  long steps = 0;                 // compared steps (controlled ones)
  Eigen::VectorXd normalised_rms;  // k; empty when undefined
  double overall = -1;            // rms of |q_full − q_reduced| over max |q_reduced|; −1: none
  double rms = -1;                // rms of |q_full − q_reduced| itself; −1: no compared step
  // why overall is undefined: no controlled step, or the reduced model never moved (it starts
  // at rest at its pose and nothing disturbed it: a stand)
  std::string undefined_reason;
};

// what expect.recovered judges (report.h): the last `window` seconds of the run
struct EndWindow {
  double window = 0;           // s, as long as the run's last steps cover
  double q_max = 0;            // max |q| over it
  double qdot_max = 0;         // max |q̇| = |Ûᵀθ̇| over it, 1/s in the modes' units
  double tilt_max = 0;         // rad, the largest tilt of a contact sole over it
  double capture_margin = 0;   // m, the capture point's margin at the end (negative outside)
  bool controlled = false;     // the controller was on through it
};

struct RunResult {
  double simulated = 0;  // s, may end early after a fall
  double timestep = 0;   // s, of the simulation and the controllers
  bool fell = false;
  double fall_time = -1;
  std::string fall_reason;
  double q_max = 0;        // max over the run of |q|
  double final_q = 0;      // |q| at the end
  double foot_tilt_max = 0;
  double tilted_time = 0;  // s with a contact sole tilted over the threshold
  double first_tilt_time = -1;  // s: when a contact sole first tilted over it; −1: never
  double final_com_error = 0;    // m, |com − com of the last controller's nominal pose|
  double final_joint_error = 0;  // rad, max over hinges of |θ ⊖ θ_ref| at the end
  // the first controller's phase (fidelity_phases[0]), as summary.json's fidelity
  Eigen::VectorXd fidelity;
  double fidelity_overall = -1;  // rms of |q_full − q_reduced| over max |q_reduced|; −1: none
  double fidelity_rms = -1;      // rms of |q_full − q_reduced|; −1: no controlled step
  std::vector<PhaseFidelity> fidelity_phases;  // one per phase run, in order
  EndWindow end_window;
  double q_exceed_time = -1;     // s: when |q| first exceeded expect.q_within's limit; −1: never
  double com_error_min = -1;     // m: the closest the com came to the running nominal's, controlled
  double com_reached_time = -1;  // s: when it first came within expect.com_reached's; −1: never
  int solves = 0, failed_solves = 0;
  // controller: mpc: its qps, those that gave −K x̂, and those with a limit active (u* ≠ −K x̂)
  int mpc_solves = 0, mpc_fallbacks = 0, mpc_constrained = 0;
  std::string solver;  // the torque optimisation backend
  std::string contacts_found;  // the feet found when a controller named none, and how
  std::vector<ReducedModel> models;  // one per controller
  std::vector<SwitchEvent> switches;  // in order
  std::vector<JointLimitEvent> joint_limits;  // reached while controlled, in order
  // the model's bounds on the actuators' forces (model/actuators.h): how many actuators have
  // one, those the controllers held at one (in order), the servos made motors
  int bounded_actuators = 0;
  std::vector<TorqueBoundEvent> torque_bounds;
  std::vector<std::string> motors_made;
  // the largest |τ| the controllers applied (before a fall), its actuator and when
  double torque_max = 0;
  std::string torque_max_actuator;
  double torque_max_time = 0;
  // N·m: a |τ| past this is a controller running away with a diverging simulation, not a
  // balance (RunawayTorque); when one first passed it while controlled, −1: never
  double torque_runaway_bound = 0;
  double torque_runaway_time = -1;
  std::vector<PushBound> push_bounds;  // per push, its ankle-strategy bound (measurements.h)
  // the com's capture point (measurements.h) against the running controller's support polygon,
  // while controlled
  double capture_omega = 0;             // 1/s: sqrt(g / com height over the soles) at the start
  double capture_margin_min = 0;        // m, the smallest signed margin; negative: outside
  double capture_margin_min_time = 0;   // s
  double capture_outside_time = -1;     // s: when ξ first left the polygon; −1: never
  // per foot (every controller's contact bodies) and per body named in expect.forward_min
  std::vector<std::pair<std::string, double>> forward_motion;  // m, +x from start to end
  std::vector<std::pair<std::string, double>> final_fz;        // N, feet only, at the end
  // what expectations that keep their measurement to themselves measured, by their key
  // (scenario/expectation.h; a measurement the command line prints is a field above)
  std::map<std::string, std::any> measured;
  Trajectory trajectory;
  RunTiming timing;
  SolverCheckResult solver_check;  // every scenario.solver_check s (solver_check.h)
};

struct RunCallbacks {
  // after every step, with the kinematics and contact forces of the state at `time`; not timed
  std::function<void(double time, const mjModel*, const mjData*,
                     const std::vector<PushArrow>& pushes)>
      on_step;
  // progress, every simulated 0.1 s
  std::function<void(double time, double duration)> on_progress;
  // every torque optimisation of the run, for cross-checking qp backends (nullptr: none)
  std::vector<LoggedQp>* qp_log = nullptr;
  // the trajectory as it is made: the columns once, then every row (a run of any length in
  // bounded memory when keep_trajectory is false)
  std::function<void(const std::vector<std::string>& columns)> on_columns;
  std::function<void(const std::vector<double>& row)> on_row;
  bool keep_trajectory = true;  // RunResult::trajectory holds every row
  // once the robot is loaded (floor_added: the model had no floor, one was added), before the
  // controllers are built
  std::function<void(bool floor_added)> on_robot_loaded;
};

// runs the whole duration; once the robot has fallen the controller is switched off (zero
// torques) and the rest is simulated passively. throws Error naming the scenario file and line
// for names and orders the robot lacks
RunResult RunScenario(const Scenario& scenario, const RunCallbacks& callbacks = {});

}  // namespace hbal

#endif  // HBAL_SCENARIO_SIMULATION_H_
