#include "model/pose/stand_pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/contact_surface.h"
#include "model/floor.h"
#include "model/floor_contact.h"
#include "model/holding_torque.h"
#include "model/pose/pose_ik.h"
#include "model/support_polygon.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// the soles' points in qpos0 may differ in height by this much: level to 1 mm
constexpr double kLevelTolerance = 1e-3;  // m
// the equilibrium height is searched from 1 mm above the touch to this far below it
constexpr double kMaxDepth = 0.02;  // m
constexpr double kHeightTolerance = 1e-7;  // m, of the bisection

std::string Millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f mm", metres * 1e3);
  return text;
}

std::string Names(const Robot& robot, const std::vector<int>& bodies) {
  std::string names;
  for (int body : bodies) names += (names.empty() ? "'" : ", '") + robot.BodyName(body) + "'";
  return names;
}

void Kinematics(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos) {
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

// the lowest and highest contact point heights of the surfaces
std::pair<double, double> HeightRange(const std::vector<ContactSurface>& surfaces) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const ContactSurface& surface : surfaces) {
    for (const Eigen::Vector3d& point : surface.points) {
      low = std::min(low, point.z());
      high = std::max(high, point.z());
    }
  }
  return {low, high};
}

// the area centroid of a convex polygon
Eigen::Vector2d Centroid(const std::vector<Eigen::Vector2d>& vertices) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double area = 0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& a = vertices[i];
    const Eigen::Vector2d& b = vertices[(i + 1) % vertices.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    area += cross;
    sum += cross * (a + b);
  }
  return sum / (3 * area);
}

// mj_inverse's vertical force on the base at rest with the base at height z: the force still
// needed to hold the robot there (weight minus what the contacts carry)
double VerticalResidual(const mjModel* m, mjData* d, Eigen::VectorXd* qpos, int z_adr, int z_dof,
                        double z) {
  (*qpos)[z_adr] = z;
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = *qpos;
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc, m->nv);
  mj_inverse(m, d);
  return d->qfrc_inverse[z_dof];
}

}  // namespace

StandPose FindStandPose(Robot& robot, const std::vector<int>& contacts,
                        const StandOptions& options) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const std::string& name = robot.path();
  if (contacts.empty()) throw Error(name + ": the stand pose needs contact bodies (--contacts)");
  if (!std::isfinite(options.knee_bend)) throw Error("stand: the knee bend must be finite");
  if (!HasFloor(m)) {
    throw Error(name + ": the stand pose needs a floor: the model has no plane geom in its "
                "world body (a scenario adds one with floor: auto)");
  }
  const int base = BaseBody(m, name);
  const int base_joint = m->body_jntadr[base];
  const int z_adr = m->jnt_qposadr[base_joint] + 2, z_dof = m->jnt_dofadr[base_joint] + 2;

  // the soles in the reference pose: level, and the com's way to the polygon's middle
  const Eigen::VectorXd reference = Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  Kinematics(m, d, reference);
  const std::vector<ContactSurface> level = FindContactSurfaces(m, d, contacts);
  const auto [low, high] = HeightRange(level);
  if (high - low > kLevelTolerance) {
    throw Error(name + ": the soles of " + Names(robot, contacts) + " are not level in the "
                "model's reference pose qpos0 (their points span " + Millimetres(high - low) +
                " in height), so a stand pose cannot start from it: give a standing keyframe "
                "(--pose NAME, initial_pose: NAME) or a qpos file");
  }
  StandPose stand;
  stand.middle = Centroid(SupportPolygon(level).vertices());
  const Eigen::Vector2d reference_com = CenterOfMass(d).head<2>();

  PoseSpec spec;
  spec.from = "qpos0";
  spec.from_qpos = reference;
  spec.knee_bend = options.knee_bend;
  spec.com_shift << stand.middle - reference_com, 0;
  spec.roles = options.roles;
  spec.fixed.clear();
  for (int body : contacts) spec.fixed.push_back(robot.BodyName(body));
  Eigen::VectorXd qpos = SolvePoseIk(robot, spec).qpos;

  // onto the floor: the lowest point at its height, then down to where the contacts carry it
  Kinematics(m, d, qpos);
  std::vector<ContactSurface> surfaces = FindContactSurfaces(m, d, contacts);
  const double touch = qpos[z_adr] + FloorHeight(m) - HeightRange(surfaces).first;
  double above = touch + 1e-3, below = touch - kMaxDepth;
  if (VerticalResidual(m, d, &qpos, z_adr, z_dof, below) > 0) {
    throw Error(name + ": the floor does not carry the robot even " + Millimetres(kMaxDepth) +
                " deep (its contacts' solref/solimp are too soft for the robot's weight)");
  }
  while (above - below > kHeightTolerance) {
    const double z = 0.5 * (above + below);
    (VerticalResidual(m, d, &qpos, z_adr, z_dof, z) > 0 ? above : below) = z;
  }
  stand.vertical_residual = VerticalResidual(m, d, &qpos, z_adr, z_dof, below);
  stand.depth = touch - below;
  stand.qpos = qpos;
  Kinematics(m, d, qpos);
  stand.com = CenterOfMass(d).head<2>();

  // τ₀ (eq. 8) must be forces the floor can give
  const ContactTorque tau0 = ComputeHoldingTorque(m, d, qpos, contacts);
  if (!tau0.FloorCanHold()) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  ": the floor cannot hold the stand pose (smallest normal force %.3g N, "
                  "largest friction ratio %.3g of μ = 1)",
                  tau0.min_normal_force, tau0.max_friction_ratio);
    throw Error(name + text);
  }
  return stand;
}

}  // namespace hbal
