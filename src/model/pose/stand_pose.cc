#include "model/pose/stand_pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include "model/contact_surface.h"
#include "model/floor.h"
#include "model/floor_contact.h"
#include "model/holding_torque.h"
#include "model/pose/pose_ik.h"
#include "model/support_polygon.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// the soles' points in the starting pose may differ in height by this much: level to 1 mm
constexpr double kLevelTolerance = 1e-3;  // m
// a sole's bottom, to level it: its candidate points within this of their lowest (a box sole's
// face tilted 1.1° over 0.25 m, not its top face 3 cm up), plus 1 % of their extent
constexpr double kSoleBand = 5e-3;  // m
// levelled when every sole's bottom is this close to horizontal and the soles this close in
// height; rounds of pose ik at most (each levels a plane sole exactly: a second round is for
// the points a tilted band left out)
constexpr double kLevelTilt = 1e-5;      // rad
constexpr double kLevelHeight = 1e-5;    // m
constexpr int kLevelRounds = 4;
// a sole tilted more than this is not a drawing a little out of level but a pose of its own
constexpr double kMaxLevelTilt = 0.1;    // rad (5.7°)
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

// a sole's bottom at d's kinematics: the least-squares plane of its candidate points near
// their lowest, as a centroid and an upward normal (collinear points, a capsule: level along
// their line only); on_edge when those points are collinear but the body's are not (a sole
// standing on an edge or a corner, far out of level)
struct SolePlane {
  Eigen::Vector3d centre;
  Eigen::Vector3d normal;
  bool on_edge = false;
};

// the rank of points' floor positions about their mean (0, 1: a point, a line; 2)
int FloorRank(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= points.size();
  Eigen::MatrixXd xy(points.size(), 2);
  for (size_t i = 0; i < points.size(); ++i) xy.row(i) = (points[i] - mean).head<2>().transpose();
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> rank(xy);
  rank.setThreshold(1e-6);
  return static_cast<int>(rank.rank());
}

SolePlane FitSolePlane(const mjModel* m, const mjData* d, int body) {
  const std::vector<Eigen::Vector3d> points = SoleCandidatePoints(m, d, body);
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::Vector2d low = Eigen::Vector2d::Constant(lowest), high = -low;
  for (const Eigen::Vector3d& p : points) {
    lowest = std::min(lowest, p.z());
    low = low.cwiseMin(p.head<2>());
    high = high.cwiseMax(p.head<2>());
  }
  const double band = kSoleBand + 0.01 * (high - low).norm();
  std::vector<Eigen::Vector3d> bottom;
  for (const Eigen::Vector3d& p : points) {
    if (p.z() <= lowest + band) bottom.push_back(p);
  }
  SolePlane plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& p : bottom) plane.centre += p;
  plane.centre /= bottom.size();
  plane.on_edge = FloorRank(bottom) < 2 && FloorRank(points) == 2;
  // z − z̄ = a (x − x̄) + b (y − ȳ), the least-norm (a, b)
  Eigen::MatrixXd xy(bottom.size(), 2);
  Eigen::VectorXd z(bottom.size());
  for (size_t i = 0; i < bottom.size(); ++i) {
    xy.row(i) = (bottom[i] - plane.centre).head<2>().transpose();
    z[i] = bottom[i].z() - plane.centre.z();
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> fit(xy);
  fit.setThreshold(1e-6);
  const Eigen::Vector2d slope = fit.solve(z);
  plane.normal = Eigen::Vector3d(-slope.x(), -slope.y(), 1).normalized();
  return plane;
}

// the soles' planes at qpos, the largest tilt and the heights of the highest and lowest
struct SoleLevels {
  std::vector<SolePlane> planes;
  double tilt = 0;  // rad
  double top = -std::numeric_limits<double>::infinity();
  double bottom = std::numeric_limits<double>::infinity();
  bool on_edge = false;

  bool Level() const { return !on_edge && tilt <= kLevelTilt && top - bottom <= kLevelHeight; }
};

SoleLevels MeasureSoles(const mjModel* m, mjData* d, const std::vector<int>& contacts,
                        const Eigen::VectorXd& qpos) {
  Kinematics(m, d, qpos);
  SoleLevels levels;
  for (int body : contacts) {
    levels.planes.push_back(FitSolePlane(m, d, body));
    const SolePlane& plane = levels.planes.back();
    levels.tilt = std::max(levels.tilt, std::acos(std::min(1.0, plane.normal.z())));
    levels.top = std::max(levels.top, plane.centre.z());
    levels.bottom = std::min(levels.bottom, plane.centre.z());
    levels.on_edge = levels.on_edge || plane.on_edge;
  }
  return levels;
}

// the pose with every sole's bottom turned level and raised to the highest one's, by pose ik
// on the soles' poses (the rest, the base's orientation among it, moving as little as
// possible): what a model drawn a little out of level (mesh soles a few mm off) needs. throws
// Error saying why when a sole is far out of level or cannot be levelled
Eigen::VectorXd LevelSoles(Robot& robot, const std::vector<int>& contacts,
                           const Eigen::VectorXd& from, const std::string& from_name) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  Eigen::VectorXd qpos = from;
  for (int round = 0; round < kLevelRounds; ++round) {
    const SoleLevels levels = MeasureSoles(m, d, contacts, qpos);
    if (levels.Level()) break;
    if (levels.on_edge || levels.tilt > kMaxLevelTilt) {
      char text[200];
      if (levels.on_edge) {
        std::snprintf(text, sizeof(text), " stand on an edge or a corner in %s",
                      from_name.c_str());
      } else {
        std::snprintf(text, sizeof(text), " are tilted up to %.2f° in %s",
                      levels.tilt * 180 / M_PI, from_name.c_str());
      }
      char limit[96];
      std::snprintf(limit, sizeof(limit),
                    ": more than the %.1f° a stand pose levels (a model drawn a little out of "
                    "level)", kMaxLevelTilt * 180 / M_PI);
      throw Error(robot.path() + ": the soles of " + Names(robot, contacts) + text + limit +
                  "; give a standing keyframe (--pose NAME, initial_pose: NAME)");
    }
    PoseSpec spec;
    spec.from = from_name;
    spec.from_qpos = qpos;
    spec.fixed.clear();
    spec.hold_trunk = false;
    for (size_t i = 0; i < contacts.size(); ++i) {
      // turned about the sole's centre, then up to the highest sole
      const SolePlane& plane = levels.planes[i];
      const Eigen::Quaterniond turn =
          Eigen::Quaterniond::FromTwoVectors(plane.normal, Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d origin = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * contacts[i]);
      const Eigen::Vector3d moved = plane.centre + turn * (origin - plane.centre) +
                                    Eigen::Vector3d(0, 0, levels.top - plane.centre.z());
      BodyShift shift;
      shift.body = robot.BodyName(contacts[i]);
      shift.shift = moved - origin;
      shift.rotation = Eigen::Vector4d(turn.w(), turn.x(), turn.y(), turn.z());
      spec.body_shift.push_back(shift);
    }
    try {
      qpos = SolvePoseIk(robot, spec).qpos;
    } catch (const Error& e) {
      char text[96];
      std::snprintf(text, sizeof(text), " (tilted up to %.2f°, %s apart in height)",
                    levels.tilt * 180 / M_PI, Millimetres(levels.top - levels.bottom).c_str());
      throw Error(robot.path() + ": the soles of " + Names(robot, contacts) +
                  " are not level in " + from_name + text + " and cannot be levelled: " +
                  e.what() + "; give a standing keyframe (--pose NAME, initial_pose: NAME)");
    }
  }
  return qpos;
}

// from qpos: the knees bent by options.knee_bend with the soles kept where they are and the
// com moved over the middle of their support polygon (pose ik)
Eigen::VectorXd StandIk(Robot& robot, const std::vector<int>& contacts, const Eigen::VectorXd& qpos,
                        const std::string& from_name, const StandOptions& options) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  Kinematics(m, d, qpos);
  const Eigen::Vector2d middle =
      Centroid(SupportPolygon(FindContactSurfaces(m, d, contacts)).vertices());
  PoseSpec spec;
  spec.from = from_name;
  spec.from_qpos = qpos;
  spec.knee_bend = options.knee_bend;
  spec.com_shift << middle - CenterOfMass(d).head<2>(), 0;
  spec.roles = options.roles;
  spec.fixed.clear();
  for (int body : contacts) spec.fixed.push_back(robot.BodyName(body));
  return SolvePoseIk(robot, spec).qpos;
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

  // the soles in the starting pose (qpos0 or a keyframe), levelled when they are not, and the
  // com's way to the polygon's middle
  const std::string from_name = options.from.empty() ? "qpos0" : options.from;
  const Eigen::VectorXd start = options.from.empty()
                                    ? Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq)
                                    : robot.PoseQpos(options.from);
  // soles that are not level are levelled from a pose with the knees bent and the com over
  // them (a leg drawn straight, its knee at the end of its range, can give its sole no other
  // height), then the com is brought over the levelled soles
  Eigen::VectorXd reference = start;
  double knee_bend = options.knee_bend;
  if (!MeasureSoles(m, d, contacts, start).Level()) {
    reference = LevelSoles(robot, contacts, StandIk(robot, contacts, start, from_name, options),
                           from_name);
    knee_bend = 0;
  }
  Kinematics(m, d, reference);
  const std::vector<ContactSurface> level = FindContactSurfaces(m, d, contacts);
  const auto [low, high] = HeightRange(level);
  if (high - low > kLevelTolerance) {
    throw Error(name + ": the soles of " + Names(robot, contacts) + " are not level in " +
                from_name + " (their points span " + Millimetres(high - low) +
                " in height) even after levelling them: give a standing keyframe "
                "(--pose NAME, initial_pose: NAME) or a qpos file");
  }
  StandPose stand;
  stand.middle = Centroid(SupportPolygon(level).vertices());
  StandOptions bent = options;
  bent.knee_bend = knee_bend;
  Eigen::VectorXd qpos = StandIk(robot, contacts, reference, from_name, bent);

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
