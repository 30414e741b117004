#include "model/actuators.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/util/error.h"
#include "model/robot.h"

namespace hbal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool PlainTransmission(const mjModel* m, int i) {
  return m->actuator_dyntype[i] == mjDYN_NONE && m->actuator_gaintype[i] == mjGAIN_FIXED;
}

}  // namespace

ActuatorKind KindOf(const mjModel* m, int i) {
  if (!PlainTransmission(m, i)) return ActuatorKind::kOther;
  const mjtNum* gain = m->actuator_gainprm + mjNGAIN * i;
  const mjtNum* bias = m->actuator_biasprm + mjNBIAS * i;
  if (m->actuator_biastype[i] == mjBIAS_NONE) {
    return gain[0] != 0 ? ActuatorKind::kMotor : ActuatorKind::kOther;
  }
  if (m->actuator_biastype[i] != mjBIAS_AFFINE || bias[0] != 0) return ActuatorKind::kOther;
  // mujoco's <position kp kv>: gain kp, bias (0, −kp, −kv); <velocity kv>: gain kv, (0, 0, −kv)
  if (gain[0] > 0 && bias[1] == -gain[0] && bias[2] <= 0) return ActuatorKind::kPositionServo;
  if (gain[0] > 0 && bias[1] == 0 && bias[2] == -gain[0]) return ActuatorKind::kVelocityServo;
  return ActuatorKind::kOther;
}

const char* ActuatorKindName(ActuatorKind kind) {
  switch (kind) {
    case ActuatorKind::kMotor: return "motor";
    case ActuatorKind::kPositionServo: return "position servo";
    case ActuatorKind::kVelocityServo: return "velocity servo";
    case ActuatorKind::kOther: return "actuator of another kind";
  }
  return "actuator";
}

bool ActuatorBounds::Any() const { return Count() > 0; }

int ActuatorBounds::Count() const {
  int count = 0;
  for (int i = 0; i < lower.size(); ++i) count += std::isfinite(lower[i]) || std::isfinite(upper[i]);
  return count;
}

ActuatorBounds ReadActuatorBounds(const mjModel* m) {
  ActuatorBounds bounds;
  bounds.lower.setConstant(m->nu, -kInf);
  bounds.upper.setConstant(m->nu, kInf);
  const bool clamped = !(m->opt.disableflags & mjDSBL_CLAMPCTRL);
  for (int i = 0; i < m->nu; ++i) {
    double& lo = bounds.lower[i];
    double& hi = bounds.upper[i];
    const double gain = m->actuator_gainprm[mjNGAIN * i];
    if (clamped && m->actuator_ctrllimited[i] && KindOf(m, i) == ActuatorKind::kMotor) {
      const double a = gain * m->actuator_ctrlrange[2 * i];
      const double b = gain * m->actuator_ctrlrange[2 * i + 1];
      lo = std::max(lo, std::min(a, b));
      hi = std::min(hi, std::max(a, b));
    }
    if (m->actuator_forcelimited[i]) {
      lo = std::max(lo, m->actuator_forcerange[2 * i]);
      hi = std::min(hi, m->actuator_forcerange[2 * i + 1]);
    }
#if mjVERSION_HEADER >= 300
    // mujoco 3: a joint's actuatorfrcrange clamps the gear times the force on it
    const int joint = m->actuator_trnid[2 * i];
    const double gear = m->actuator_gear[6 * i];
    if (m->actuator_trntype[i] == mjTRN_JOINT && joint >= 0 && m->jnt_actfrclimited[joint] &&
        gear != 0) {
      const double a = m->jnt_actfrcrange[2 * joint] / gear;
      const double b = m->jnt_actfrcrange[2 * joint + 1] / gear;
      lo = std::max(lo, std::min(a, b));
      hi = std::min(hi, std::max(a, b));
    }
#endif
  }
  return bounds;
}

void SetMotorForces(const mjModel* m, const Eigen::VectorXd& tau, mjData* d) {
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = tau[i] / m->actuator_gainprm[mjNGAIN * i];
}

void RequireMotors(const mjModel* m, const std::string& path) {
  for (int i = 0; i < m->nu; ++i) {
    const ActuatorKind kind = KindOf(m, i);
    if (kind == ActuatorKind::kMotor) continue;
    const std::string name = ObjectName(m, mjOBJ_ACTUATOR, i, "actuator");
    if (kind == ActuatorKind::kPositionServo || kind == ActuatorKind::kVelocityServo) {
      throw Error(path + ": actuator '" + name + "' is a " + ActuatorKindName(kind) +
                  ", and the torque controller sets motor torques: give 'actuators: torque' in "
                  "the scenario (or --actuators torque) to make the servos motors with the "
                  "same force range");
    }
    throw Error(path + ": actuator '" + name + "' is not a motor (activation dynamics, a "
                "gain or a bias of its own): the torque controller drives only motors");
  }
}

std::vector<std::string> ConvertServosToMotors(mjModel* m) {
  std::vector<std::string> converted;
  for (int i = 0; i < m->nu; ++i) {
    const ActuatorKind kind = KindOf(m, i);
    if (kind != ActuatorKind::kPositionServo && kind != ActuatorKind::kVelocityServo) continue;
    std::fill_n(m->actuator_gainprm + mjNGAIN * i, mjNGAIN, 0.0);
    m->actuator_gainprm[mjNGAIN * i] = 1;
    std::fill_n(m->actuator_biasprm + mjNBIAS * i, mjNBIAS, 0.0);
    m->actuator_biastype[i] = mjBIAS_NONE;
    // ctrl is a force now: the servo's range of positions or velocities no longer applies
    m->actuator_ctrllimited[i] = m->actuator_forcelimited[i];
    if (m->actuator_forcelimited[i]) {
      m->actuator_ctrlrange[2 * i] = m->actuator_forcerange[2 * i];
      m->actuator_ctrlrange[2 * i + 1] = m->actuator_forcerange[2 * i + 1];
    }
    converted.push_back(ObjectName(m, mjOBJ_ACTUATOR, i, "actuator"));
  }
  return converted;
}

}  // namespace hbal
