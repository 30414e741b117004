#include "control/contact_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "model/support_polygon.h"
#include "model/util/error.h"

namespace hbal {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace

Eigen::VectorXd BaseWrench(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                    const Eigen::VectorXd& qvel, const Eigen::VectorXd& qacc,
                    const Eigen::Vector3d& origin) {
  mju_copy(d->qpos, qpos.data(), m->nq);
  mju_copy(d->qvel, qvel.data(), m->nv);
  mju_zero(d->ctrl, m->nu);
  mj_forward(m, d);
  Eigen::VectorXd mass_times_qacc(m->nv);
  mj_mulM(m, d, mass_times_qacc.data(), qacc.data());
  // b = (F, Rᵀ N_r): N = R b_rot + (r − o) × F (mujoco's 3-vector helpers: gcc 12 warns about
  // eigen's fixed-size temporaries here)
  mjtNum b[6], rotation[9], arm[3], moment[3], shift[3];
  for (int i = 0; i < 6; ++i) b[i] = mass_times_qacc[i] + d->qfrc_bias[i] - d->qfrc_passive[i];
  mju_quat2Mat(rotation, qpos.data() + 3);
  mju_mulMatVec(moment, rotation, b + 3, 3, 3);
  for (int i = 0; i < 3; ++i) arm[i] = qpos[i] - origin[i];
  mju_cross(shift, arm, b);
  Eigen::VectorXd w(6);
  w << b[0], b[1], b[2], moment[0] + shift[0], moment[1] + shift[1], moment[2] + shift[2];
  return w;
}

namespace {

// w at θ = θ₀ ⊕ Ûq, θ̇ = Ûq̇, θ̈ = Ûq̈
Vector6d ModeWrench(const mjModel* m, mjData* d, const ReducedModel& model,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                    const Eigen::VectorXd& qddot, const Eigen::Vector3d& origin) {
  return BaseWrench(m, d, model.FullPose(m, q), model.U * qdot, model.U * qddot, origin).head<6>();
}

void AddRow(ContactLimitKind kind, const Vector6d& row, double bound, std::vector<Vector6d>* rows,
            std::vector<double>* bounds, std::vector<ContactLimitKind>* kinds) {
  rows->push_back(row);
  bounds->push_back(bound);
  kinds->push_back(kind);
}

}  // namespace

const char* ContactLimitKindName(ContactLimitKind kind) {
  switch (kind) {
    case ContactLimitKind::kNormal: return "normal";
    case ContactLimitKind::kFriction: return "friction";
    case ContactLimitKind::kCop: return "cop";
    case ContactLimitKind::kYaw: return "yaw";
    case ContactLimitKind::kJoint: return "joint";
    case ContactLimitKind::kTorque: return "torque";
  }
  return "?";
}

ContactLimits LinearizeContactLimits(const mjModel* m, mjData* d, const ReducedModel& model,
                                     const ContactLimitOptions& options) {
  if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE || m->jnt_dofadr[0] != 0 ||
      m->jnt_qposadr[0] != 0) {
    throw Error("contact limits: the robot's first joint must be its free joint");
  }
  const int k = model.k;
  ContactLimits limits;
  limits.k = k;

  // the support polygon of the nominal soles and the moment point o at its vertex mean
  const std::vector<ContactSurface> surfaces =
      SurfacesAt(m, d, model.qpos0, model.contact_bodies);
  const SupportPolygon polygon(surfaces);
  limits.polygon = polygon.vertices();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : limits.polygon) mean += v;
  mean /= limits.polygon.size();
  limits.origin << mean, polygon.floor_height();
  for (const ContactSurface& surface : surfaces) {
    for (const Eigen::Vector3d& c : surface.points) {
      limits.yaw_radius = std::max(limits.yaw_radius, std::abs(c.x() - mean.x()) +
                                                          std::abs(c.y() - mean.y()));
    }
  }

  // w₀ and its derivatives in q, q̇ (central differences) and q̈ (linear)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(k);
  const Vector6d w0 = ModeWrench(m, d, model, zero, zero, zero, limits.origin);
  Eigen::MatrixXd dq(6, k), dqdot(6, k), dqddot(6, k);
  const double e = options.epsilon;
  for (int i = 0; i < k; ++i) {
    const Eigen::VectorXd step = e * Eigen::VectorXd::Unit(k, i);
    dq.col(i) = (ModeWrench(m, d, model, step, zero, zero, limits.origin) -
                 ModeWrench(m, d, model, -step, zero, zero, limits.origin)) / (2 * e);
    dqdot.col(i) = (ModeWrench(m, d, model, zero, step, zero, limits.origin) -
                    ModeWrench(m, d, model, zero, -step, zero, limits.origin)) / (2 * e);
    dqddot.col(i) =
        ModeWrench(m, d, model, zero, zero, Eigen::VectorXd::Unit(k, i), limits.origin) - w0;
  }
  // q̈ = A₂ x + B₂ u, the bottom half of eq. (3)
  const Eigen::MatrixXd A2 = model.A.bottomRows(k), B2 = model.B.bottomRows(k);
  limits.w0 = w0;
  limits.Wx.resize(6, 2 * k);
  limits.Wx << dq, dqdot;
  limits.Wx += dqddot * A2;
  limits.Wu = dqddot * B2;

  // the rows on w, each homogeneous of degree one in w except the normal force's bound
  const double mu = options.friction;
  std::vector<Vector6d> rows;
  std::vector<double> bounds;
  std::vector<ContactLimitKind>& kinds = limits.kinds;
  Vector6d row;
  row << 0, 0, -1, 0, 0, 0;
  AddRow(ContactLimitKind::kNormal, row, -options.min_normal_force, &rows, &bounds, &kinds);
  for (int axis = 0; axis < 2; ++axis) {
    for (double sign : {1.0, -1.0}) {
      row.setZero();
      row[axis] = sign;
      row[2] = -mu;
      AddRow(ContactLimitKind::kFriction, row, 0, &rows, &bounds, &kinds);
    }
  }
  // cop p = (−N_y, N_x)/F_z about o; edge i with outward normal n: n·p ≤ n·(v_i − o) − margin
  const int vertices = static_cast<int>(limits.polygon.size());
  for (int i = 0; i < vertices; ++i) {
    const Eigen::Vector2d edge = limits.polygon[(i + 1) % vertices] - limits.polygon[i];
    const Eigen::Vector2d normal = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    const double offset = normal.dot(limits.polygon[i] - mean) - options.cop_margin;
    row << 0, 0, -offset, normal.y(), -normal.x(), 0;
    AddRow(ContactLimitKind::kCop, row, 0, &rows, &bounds, &kinds);
  }
  for (double sign : {1.0, -1.0}) {
    row << 0, 0, -mu * limits.yaw_radius, 0, 0, sign;
    AddRow(ContactLimitKind::kYaw, row, 0, &rows, &bounds, &kinds);
  }
  const int n_rows = static_cast<int>(rows.size());
  limits.Gw.resize(n_rows, 6);
  limits.hw.resize(n_rows);
  for (int i = 0; i < n_rows; ++i) {
    limits.Gw.row(i) = rows[i].transpose();
    limits.hw[i] = bounds[i];
  }
  limits.joints.assign(n_rows, -1);
  // a limited hinge j: lo + margin ≤ θ₀ⱼ + Ûⱼq ≤ hi − margin
  std::vector<Eigen::VectorXd> joint_rows;
  std::vector<double> joint_bounds;
  for (int j = 0; options.joint_ranges && j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE || !m->jnt_limited[j]) continue;
    const int dof = m->jnt_dofadr[j];
    const double angle = model.qpos0[m->jnt_qposadr[j]];
    const Eigen::VectorXd along = model.U.row(dof).transpose();
    if (along.norm() == 0) continue;
    joint_rows.push_back(along);
    joint_bounds.push_back(m->jnt_range[2 * j + 1] - options.joint_margin - angle);
    joint_rows.push_back(-along);
    joint_bounds.push_back(angle - m->jnt_range[2 * j] - options.joint_margin);
    for (int i = 0; i < 2; ++i) {
      kinds.push_back(ContactLimitKind::kJoint);
      limits.joints.push_back(j);
    }
  }
  const int n_joint = static_cast<int>(joint_rows.size());
  // a bounded actuator i: lo ≤ τ₀ᵢ + Pᵢu ≤ hi with P = (ÛᵀSᵀ)⁺
  std::vector<Eigen::VectorXd> torque_rows;
  std::vector<double> torque_bounds;
  if (options.tau_lower.size() == m->nu && options.tau_upper.size() == m->nu) {
    const Eigen::MatrixXd p = model.input_map.completeOrthogonalDecomposition().pseudoInverse();
    for (int i = 0; i < m->nu; ++i) {
      for (const double sign : {1.0, -1.0}) {
        const double bound = sign > 0 ? options.tau_upper[i] : options.tau_lower[i];
        if (!std::isfinite(bound)) continue;
        torque_rows.push_back(sign * p.row(i).transpose());
        torque_bounds.push_back(sign * (bound - model.tau0[i]));
        kinds.push_back(ContactLimitKind::kTorque);
        limits.joints.push_back(i);
      }
    }
  }
  const int n_torque = static_cast<int>(torque_rows.size());
  const int total = n_rows + n_joint + n_torque;
  limits.Gx = Eigen::MatrixXd::Zero(total, 2 * k);
  limits.Gu = Eigen::MatrixXd::Zero(total, k);
  limits.h.resize(total);
  limits.Gx.topRows(n_rows) = limits.Gw * limits.Wx;
  limits.Gu.topRows(n_rows) = limits.Gw * limits.Wu;
  limits.h.head(n_rows) = limits.hw - limits.Gw * limits.w0;
  for (int i = 0; i < n_joint; ++i) {
    limits.Gx.row(n_rows + i).head(k) = joint_rows[i].transpose();
    limits.h[n_rows + i] = joint_bounds[i];
  }
  for (int i = 0; i < n_torque; ++i) {
    limits.Gu.row(n_rows + n_joint + i) = torque_rows[i].transpose();
    limits.h[n_rows + n_joint + i] = torque_bounds[i];
  }
  return limits;
}

Eigen::VectorXd CornerWrench(const std::vector<ContactSurface>& surfaces,
                             const Eigen::VectorXd& corner_forces, const Eigen::Vector3d& origin) {
  if (corner_forces.size() != 3 * CountContactPoints(surfaces)) {
    throw Error("contact limits: 3 corner forces per contact point");
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
  int i = 0;
  for (const ContactSurface& surface : surfaces) {
    for (const Eigen::Vector3d& point : surface.points) {
      const Eigen::Vector3d f = corner_forces.segment<3>(3 * i++);
      w.head<3>() += f;
      w.tail<3>() += (point - origin).cross(f);
    }
  }
  return w;
}

Eigen::Vector2d CentreOfPressure(const Eigen::VectorXd& wrench, const Eigen::Vector3d& origin) {
  if (!(wrench[2] > 0)) return Eigen::Vector2d::Constant(std::nan(""));
  return origin.head<2>() + Eigen::Vector2d(-wrench[4], wrench[3]) / wrench[2];
}

}  // namespace hbal
