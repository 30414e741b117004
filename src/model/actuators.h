// the robot's actuators as the torque optimisation sees them: motors, whose force τ is what the
// controller sets (ctrl = τ / gain), bounded by the model's limits; and the position and
// velocity servos many models ship with, which a torque controller cannot drive until they are
// made motors (ConvertServosToMotors).
#ifndef HBAL_MODEL_ACTUATORS_H_
#define HBAL_MODEL_ACTUATORS_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// a scenario's actuators: as the model has them, or its servos made motors (actuators: torque)
enum class ActuatorMode { kModel, kTorque };

enum class ActuatorKind {
  kMotor,           // force = gain ctrl (gainprm[0], fixed gain, no bias, no activation)
  kPositionServo,   // force = kp (ctrl − q) − kv q̇ (mujoco's <position>)
  kVelocityServo,   // force = kv (ctrl − q̇) (<velocity>)
  kOther,           // anything else: activation dynamics, muscles, other biases
};
ActuatorKind KindOf(const mjModel* m, int actuator);
const char* ActuatorKindName(ActuatorKind kind);

// the force each actuator can apply, in the units of actuator_force (the torque
// optimisation's τ; the joint's torque is the gear times it): the ctrlrange times the gain when
// ctrl is clamped (ctrllimited, clamping not disabled), the forcerange when forcelimited, and
// under mujoco 3 the joint's actuatorfrcrange over the gear. ±inf where none applies
struct ActuatorBounds {
  Eigen::VectorXd lower, upper;  // nu

  // some actuator has a finite bound
  bool Any() const;
  int Count() const;  // the actuators with one
};
ActuatorBounds ReadActuatorBounds(const mjModel* m);

// ctrl that makes each motor apply the force τ_i: τ_i / gain_i (τ itself for gain 1, the same
// bits)
void SetMotorForces(const mjModel* m, const Eigen::VectorXd& tau, mjData* d);

// throws Error naming the first actuator that is not a motor, its kind and what to do (the
// scenario key actuators: torque, the option --actuators torque), with `path` the model's file
void RequireMotors(const mjModel* m, const std::string& path);

// every position and velocity servo made a motor on its joint, in memory: gain 1, no bias, the
// same force range (its ctrlrange, a range of positions or velocities, then bounds the force
// when the servo had a forcerange, else nothing). the others are left as they are. returns the
// names of the actuators converted
std::vector<std::string> ConvertServosToMotors(mjModel* m);

}  // namespace hbal

#endif  // HBAL_MODEL_ACTUATORS_H_
