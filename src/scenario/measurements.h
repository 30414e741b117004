// what the run loop measures in mujoco and applies to it: contact forces on the feet, whether
// the robot has fallen, and the pushes.
#ifndef HBAL_SCENARIO_MEASUREMENTS_H_
#define HBAL_SCENARIO_MEASUREMENTS_H_

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/actuators.h"
#include "model/contact_surface.h"
#include "model/robot.h"
#include "scenario/scenario.h"

namespace hbal {

// a push as the renderer draws it: the world point it acts on and the force, N
struct PushArrow {
  Eigen::Vector3d point;
  Eigen::Vector3d force;
};

// the vertical contact force on each body of `bodies` from the floor (N) and its centre of
// pressure (world x, y; NaN without force)
struct FootForces {
  std::vector<double> fz;
  std::vector<Eigen::Vector2d> cop;
};
FootForces MeasureFootForces(const mjModel* m, const mjData* d, const std::vector<int>& bodies);

// a joint that reached an end of its range while the controller ran: mujoco's joint-limit
// constraint then acts on it, a force the torque optimisation does not model
struct JointLimitEvent {
  std::string joint;
  double first_time = 0;  // s
  double seconds = 0;     // s at the limit, in all
  double max_torque = 0;  // N·m, the largest torque the limit applied
};

// an actuator whose force reached a bound of the model's (model/actuators.h) while the
// controller ran: the torque optimisation held it there
struct TorqueBoundEvent {
  std::string actuator;
  bool upper = true;      // the upper bound, else the lower
  double bound = 0;       // its value (actuator_force units: N·m for a motor of gear 1)
  double first_time = 0;  // s
  double seconds = 0;     // s at the bound, in all
};

// adds the actuators of tau at a bound (within 1e-6 of it, relative to max(1, |bound|): the
// qp's own tolerance on its bounds) to `events`, one per actuator and side in the order reached
void RecordTorqueBounds(const mjModel* m, const ActuatorBounds& bounds, const Eigen::VectorXd& tau,
                        double time, double dt, std::vector<TorqueBoundEvent>* events);

// adds the joint-limit constraints active in d (after mj_step2 of the state at `time`) to
// `events`, one per joint in the order they are first reached
void RecordJointLimits(const mjModel* m, const mjData* d, double time, double dt,
                       std::vector<JointLimitEvent>* events);

// the generalised force (nv) of the forces and torques in d->xfrc_applied, as mujoco applies
// them (at each body's com), into qfrc: a push's J_pᵀ F
void AppliedGeneralizedForce(const mjModel* m, mjData* d, Eigen::VectorXd* qfrc);

// N·m: ten times the torque that holds the whole robot's weight at its com's height, m·|g|·h
// (h: the com's z at d's kinematics, over the floor at z = 0). no joint balancing a robot needs
// that much (robot A's largest in any scenario, fallen or not, is 324 N·m of its bound's
// 6.2 kN·m): a torque past it is the controller following a simulation that diverges
double RunawayTorque(const mjModel* m, const mjData* d);

// why the robot fell, or empty: a body other than the feet touches the floor, or the root body
// is below `minimum_height`
std::string FallReason(const mjModel* m, const mjData* d, const std::set<int>& feet,
                       int root_body, double minimum_height);

// sets xfrc_applied for the pushes acting at `time` (at the body's com, or at a point of the body
// with the moment of the force about the com)
std::vector<PushArrow> ApplyPushes(const mjModel* m, mjData* d, const std::vector<PushSpec>& pushes,
                                   const std::vector<int>& push_bodies, double time);

// the linear inverted pendulum's capture point of the com, ξ = c + ċ/ω on the floor (x, y), and its
// signed margin to the support polygon of the contact bodies' soles (m, positive inside):
// outside it, no centre of pressure under the feet stops the com. at d's kinematics and
// velocities (mj_step1 or mj_forward done), ċ by ComVelocity (model/kinematics.h). the soles
// found at d's pose, or given surfaces (a controller's, found at its nominal pose) carried to it:
// these keep a tilting foot's points, as the controller does
struct CapturePoint {
  Eigen::Vector2d xi;
  double margin = 0;
};
CapturePoint MeasureCapturePoint(const mjModel* m, mjData* d,
                                 const std::vector<int>& contact_bodies, double omega);
// carried: where the surfaces are carried (a copy reused step after step, which allocates
// nothing once it has their sizes)
CapturePoint MeasureCapturePoint(const mjModel* m, mjData* d,
                                 const std::vector<ContactSurface>& surfaces, double omega,
                                 std::vector<ContactSurface>* carried);

// a push against the ankle-strategy bound of model/tip_bound.h, at the initial pose on the first
// controller's contacts: the largest force the robot, rigid and pivoting on its support edge,
// would survive held as long, at the same point and horizontal direction
struct PushBound {
  std::string body;
  double force = 0;                     // N, the push's horizontal magnitude
  // none for a vertical push, or a com already outside the support polygon
  std::optional<double> bound_force;    // N
  std::optional<double> bound_impulse;  // N·s, instantaneous
};
// any finite force; an Error of the bound names `file` (the scenario) and the push's line
std::vector<PushBound> PushBounds(const Robot& robot, const Eigen::VectorXd& initial,
                                  const std::vector<int>& contact_bodies,
                                  const std::vector<PushSpec>& pushes,
                                  const std::vector<int>& push_bodies, const std::string& file);

}  // namespace hbal

#endif  // HBAL_SCENARIO_MEASUREMENTS_H_
