#include "model/pose/pose_ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/QR>

#include "model/constrained_dynamics.h"
#include "model/kinematics.h"
#include "model/pose/contact_ik.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "model/util/names.h"

namespace hbal {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kMaxIterations = 100;
constexpr double kTargetTolerance = 1e-8;      // m, rad
constexpr double kFixedTolerance = 1e-12;      // m, rad, of the retraction onto the fixed bodies
constexpr double kDamping = 1e-6;              // λ of the least-change term, when steps succeed
constexpr double kMaxDamping = 1e8;            // steps this damped still fail: stalled
constexpr double kFreeJointWeight = 0.1;       // W of the free joint's dofs; other dofs have 1
constexpr double kRangeTolerance = 1e-9;       // past a joint limit by this much is still inside

// a block of target rows, named for messages
struct TargetGroup {
  std::string name;
  const char* unit;
  int row;
  int rows;
};

// the targets of a spec, resolved at the from pose
struct Targets {
  int com_rows = 0;  // 0, 2 (x, y held) or 3 (shifted)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<BodyPose> orientations;  // rotation rows only
  std::vector<BodyPose> poses;         // position and rotation rows (moved bodies)
  std::vector<int> joints;             // hinge or slide joints with a target value
  std::vector<double> joint_values;
  std::vector<TargetGroup> groups;
  int rows = 0;
};

// target and fixed-body residuals with their jacobians, at one pose
struct Residual {
  Eigen::VectorXd target;
  Eigen::MatrixXd target_jac;
  Eigen::VectorXd fixed;
  Eigen::MatrixXd fixed_jac;

  double Merit() const { return target.squaredNorm(); }
};

double MaxAbs(const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0; }

std::string Format(double value, int precision = 6) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

// the nonzero entries of a spec, as written in it
std::string Describe(const PoseSpec& spec) {
  std::vector<std::string> items;
  const Eigen::Vector3d& s = spec.com_shift;
  if ((s.array() != 0).any() || !s.allFinite()) {
    items.push_back("com_shift [" + Format(s[0]) + ", " + Format(s[1]) + ", " + Format(s[2]) +
                    "]");
  }
  if (spec.torso_pitch != 0) items.push_back("torso_pitch " + Format(spec.torso_pitch));
  if (spec.knee_bend != 0) items.push_back("knee_bend " + Format(spec.knee_bend));
  for (const BodyShift& move : spec.body_shift) {
    const Eigen::Vector3d& b = move.shift;
    std::string item = move.body + " shift [" + Format(b[0]) + ", " + Format(b[1]) + ", " +
                       Format(b[2]) + "]";
    const double angle = 2 * std::acos(std::min(1.0, std::abs(move.rotation[0])));
    if (angle > 0) item += " turned " + Format(angle * 180 / M_PI, 3) + "°";
    items.push_back(item);
  }
  return items.empty() ? "the from pose" : JoinNames(items);
}

// a world-frame rotation target: rotation · the body's orientation in d
BodyPose RotatedOrientation(const mjData* d, int body, const Eigen::Vector4d& rotation) {
  BodyPose pose;
  pose.body = body;
  pose.pos = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  mju_mulQuat(pose.quat.data(), rotation.data(), d->xquat + 4 * body);
  return pose;
}

void AddGroup(Targets* targets, const std::string& name, const char* unit, int rows) {
  targets->groups.push_back({name, unit, targets->rows, rows});
  targets->rows += rows;
}

Targets MakeTargets(Robot& robot, const PoseSpec& spec, const Eigen::VectorXd& from) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  SetKinematics(m, d, from);
  const bool shift = (spec.com_shift.array() != 0).any();
  const bool pitch = spec.torso_pitch != 0;
  const bool bend = spec.knee_bend != 0;
  const bool move = !spec.body_shift.empty();
  const Eigen::Vector4d identity(1, 0, 0, 0);
  std::vector<int> legs = robot.BodyIds(spec.fixed);
  for (const BodyShift& body_shift : spec.body_shift) legs.push_back(robot.BodyId(body_shift.body));
  const RobotRoles roles = FindRobotRoles(m, d, legs, spec.roles, robot.path(), bend);
  const std::string base = robot.BodyName(roles.base), torso = robot.BodyName(roles.torso);

  Targets targets;
  if (spec.hold_trunk && (shift || pitch || bend || move)) {
    // the knees set the com height; otherwise com_shift does
    targets.com_rows = (shift || move) && !bend ? 3 : 2;
    targets.com = CenterOfMass(d) + spec.com_shift;
    AddGroup(&targets, targets.com_rows == 3 ? "com" : "com x, y", "m", targets.com_rows);
  }
  const bool torso_target = spec.hold_trunk && (shift || pitch || move);
  if (spec.hold_trunk && (shift || bend || move) &&
      !(torso_target && roles.torso == roles.base)) {
    targets.orientations.push_back(RotatedOrientation(d, roles.base, identity));
    AddGroup(&targets, base + " orientation", "rad", 3);
  }
  if (torso_target) {
    // about world y: positive tips the torso's z axis toward +x
    double half = 0.5 * spec.torso_pitch;
    Eigen::Vector4d rotation(std::cos(half), 0, std::sin(half), 0);
    targets.orientations.push_back(RotatedOrientation(d, roles.torso, rotation));
    AddGroup(&targets, torso + " orientation", "rad", 3);
  }
  if (bend) {
    for (size_t i = 0; i < roles.knees.size(); ++i) {
      const int joint = roles.knees[i];
      targets.joints.push_back(joint);
      targets.joint_values.push_back(from[m->jnt_qposadr[joint]] +
                                     roles.knee_signs[i] * spec.knee_bend);
      AddGroup(&targets, ObjectName(m, mjOBJ_JOINT, joint, "joint"), "rad", 1);
    }
  }
  for (const BodyShift& body_shift : spec.body_shift) {
    BodyPose pose = RotatedOrientation(d, robot.BodyId(body_shift.body), body_shift.rotation);
    pose.pos += body_shift.shift;
    targets.poses.push_back(pose);
    AddGroup(&targets, body_shift.body + " pose", "m, rad", 6);
  }
  return targets;
}

Residual Evaluate(const mjModel* m, mjData* d, const Targets& targets,
                  const std::vector<BodyPose>& fixed, const std::vector<int>& fixed_bodies,
                  const Eigen::VectorXd& qpos) {
  const int nv = m->nv;
  SetKinematics(m, d, qpos);
  Residual r;
  r.target.resize(targets.rows);
  r.target_jac = Eigen::MatrixXd::Zero(targets.rows, nv);
  int row = targets.com_rows;
  if (row > 0) {
    // a named vector: gcc 12 reads the temporary's head as a 4-wide packet (-Warray-bounds)
    const Eigen::Vector3d com_error = CenterOfMass(d) - targets.com;
    for (int i = 0; i < row; ++i) r.target[i] = com_error[i];
    r.target_jac.topRows(row) = CenterOfMassJacobian(m, d).topRows(row);
  }
  RowMatrix jacr(3, nv);
  for (const BodyPose& target : targets.orientations) {
    r.target.segment<3>(row) = PoseError(d, {target}).tail<3>();
    mj_jacBody(m, d, nullptr, jacr.data(), target.body);
    r.target_jac.middleRows(row, 3) = jacr;
    row += 3;
  }
  for (const BodyPose& target : targets.poses) {
    r.target.segment<6>(row) = PoseError(d, {target});
    r.target_jac.middleRows(row, 6) = ContactJacobian(m, d, {target.body});
    row += 6;
  }
  for (size_t i = 0; i < targets.joints.size(); ++i, ++row) {
    int joint = targets.joints[i];
    r.target[row] = qpos[m->jnt_qposadr[joint]] - targets.joint_values[i];
    r.target_jac(row, m->jnt_dofadr[joint]) = 1;
  }
  r.fixed = PoseError(d, fixed);
  r.fixed_jac = ContactJacobian(m, d, fixed_bodies);
  return r;
}

// W² of the least-change term, per dof
Eigen::VectorXd DofWeights(const mjModel* m) {
  Eigen::VectorXd weight_sq = Eigen::VectorXd::Ones(m->nv);
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) {
      weight_sq.segment<6>(m->jnt_dofadr[j]).setConstant(kFreeJointWeight * kFreeJointWeight);
    }
  }
  return weight_sq;
}

// argmin |J_t Δ + e_t|² + λ |W Δ|² subject to J_f Δ = −e_f, from its kkt system
Eigen::VectorXd Step(const Residual& r, const Eigen::VectorXd& weight_sq, double damping) {
  const int nv = weight_sq.size();
  const int nf = r.fixed.size();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nv + nf, nv + nf);
  kkt.topLeftCorner(nv, nv) = r.target_jac.transpose() * r.target_jac;
  kkt.topLeftCorner(nv, nv).diagonal() += damping * weight_sq;
  kkt.topRightCorner(nv, nf) = r.fixed_jac.transpose();
  kkt.bottomLeftCorner(nf, nv) = r.fixed_jac;
  Eigen::VectorXd rhs(nv + nf);
  rhs << -r.target_jac.transpose() * r.target, -r.fixed;
  return kkt.colPivHouseholderQr().solve(rhs).head(nv);
}

// "com error 0.31 m, ..." for the groups still above tolerance
std::string GroupErrors(const Targets& targets, const Residual& r) {
  std::vector<std::string> errors;
  for (const TargetGroup& group : targets.groups) {
    double error = r.target.segment(group.row, group.rows).norm();
    if (!(error <= kTargetTolerance)) {
      errors.push_back(group.name + " error " + Format(error, 3) + " " + group.unit);
    }
  }
  return JoinNames(errors);
}

// "left_knee -0.2 not in [0, 2.3], ..." for the limited joints outside their ranges
std::string RangeViolations(const Robot& robot, const Eigen::VectorXd& qpos) {
  const mjModel* m = robot.model();
  std::vector<std::string> violations;
  for (int j = 0; j < m->njnt; ++j) {
    bool scalar = m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE;
    if (!scalar || !m->jnt_limited[j]) continue;
    double value = qpos[m->jnt_qposadr[j]];
    double low = m->jnt_range[2 * j], high = m->jnt_range[2 * j + 1];
    if (value >= low - kRangeTolerance && value <= high + kRangeTolerance) continue;
    violations.push_back(ObjectName(m, mjOBJ_JOINT, j, "joint") + " " +
                         Format(value) + " not in [" + Format(low) + ", " + Format(high) +
                         "]");
  }
  return JoinNames(violations);
}

// pose ⊕ step brought back onto the fixed bodies (the second-order drift of a tangent step);
// false when the projection fails, as it can far from a valid pose
bool Retract(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
             const std::vector<BodyPose>& fixed, Eigen::VectorXd* projected) {
  if (fixed.empty()) {
    *projected = qpos;
    return true;
  }
  try {
    *projected = ProjectOntoContacts(m, d, qpos, fixed, kFixedTolerance);
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::string FixedNames(const PoseSpec& spec) {
  return spec.fixed.empty() ? "no body" : JoinNames(spec.fixed);
}

}  // namespace

Eigen::Vector3d CenterOfMass(const mjData* d) {
  return Eigen::Map<const Eigen::Vector3d>(d->subtree_com);
}

Eigen::MatrixXd CenterOfMassJacobian(const mjModel* m, mjData* d) {
  RowMatrix jacp(3, m->nv);
  // the world body's subtree is the whole robot
  mj_jacSubtreeCom(m, d, jacp.data(), 0);
  return jacp;
}

PoseIkResult SolvePoseIk(Robot& robot, const PoseSpec& spec) {
  if (!spec.com_shift.allFinite() || !std::isfinite(spec.torso_pitch) ||
      !std::isfinite(spec.knee_bend)) {
    throw Error("pose ik: " + Describe(spec) + " is not finite");
  }
  if (spec.knee_bend != 0 && spec.com_shift.z() != 0) {
    throw Error("pose ik: " + Describe(spec) + ": knee_bend sets the com height, so com_shift " +
                "needs z = 0 with it");
  }
  for (const BodyShift& move : spec.body_shift) {
    if (!move.shift.allFinite() || !move.rotation.allFinite() ||
        std::abs(move.rotation.norm() - 1) > 1e-9) {
      throw Error("pose ik: " + Describe(spec) + " is not finite (or a rotation not a unit "
                  "quaternion)");
    }
    if (std::find(spec.fixed.begin(), spec.fixed.end(), move.body) != spec.fixed.end()) {
      throw Error("pose ik: " + move.body + " cannot be both fixed and shifted");
    }
  }
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const Eigen::VectorXd from = spec.from_qpos.size() ? spec.from_qpos : robot.PoseQpos(spec.from);
  if (from.size() != m->nq || !from.allFinite()) {
    throw Error("pose ik: the from pose '" + spec.from + "' is not a finite qpos of the robot");
  }
  const std::vector<int> fixed_bodies = robot.BodyIds(spec.fixed);
  const std::vector<BodyPose> fixed = BodyPoses(m, d, from, fixed_bodies);
  const Targets targets = MakeTargets(robot, spec, from);
  const Eigen::VectorXd weight_sq = DofWeights(m);

  // levenberg-marquardt on |e_t|² over the poses with the fixed bodies in place: each step is
  // projected back onto them; λ grows when a step fails and falls back to kDamping after
  PoseIkResult result;
  Eigen::VectorXd qpos = from;
  Residual r = Evaluate(m, d, targets, fixed, fixed_bodies, qpos);
  double damping = kDamping;
  bool converged = false;
  while (true) {
    if (MaxAbs(r.target) <= kTargetTolerance) {
      converged = true;
      break;
    }
    if (result.iterations == kMaxIterations || damping > kMaxDamping) break;
    ++result.iterations;
    Eigen::VectorXd step = Step(r, weight_sq, damping);
    Eigen::VectorXd trial;
    if (step.allFinite() && Retract(m, d, IntegratePose(m, qpos, step), fixed, &trial)) {
      Residual next = Evaluate(m, d, targets, fixed, fixed_bodies, trial);
      if (next.Merit() < r.Merit()) {
        qpos = trial;
        r = next;
        damping = std::max(damping / 10, kDamping);
        continue;
      }
    }
    damping *= 10;
  }
  if (!converged) {
    throw Error("pose ik: " + Describe(spec) + " cannot be reached with " + FixedNames(spec) +
                " fixed (" + GroupErrors(targets, r) + ")");
  }

  std::string violations = RangeViolations(robot, qpos);
  if (!violations.empty()) {
    throw Error("pose ik: " + Describe(spec) + " with " + FixedNames(spec) +
                " fixed is out of reach: " + violations);
  }
  result.qpos = qpos;
  result.fixed_error = MaxAbs(r.fixed);
  result.target_error = MaxAbs(r.target);
  return result;
}

}  // namespace hbal
