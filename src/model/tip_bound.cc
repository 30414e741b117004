#include "model/tip_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "model/pose/pose_ik.h"
#include "model/support_polygon.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// the rigid robot in the plane across the pivot edge: s outwards over the edge, z up, both from
// the edge; θ > 0 tips it over the edge
struct PlanarPivot {
  double inertia;      // about the edge, kg·m²
  double weight;       // m g, N
  double s_com, z_com;
  double s_push, z_push;
  double outward;      // the push direction's component across the edge
};

// moment about the edge at angle theta, tipping positive
double Moment(const PlanarPivot& p, double theta, double force) {
  double c = std::cos(theta), s = std::sin(theta);
  double s_com = p.s_com * c + p.z_com * s;
  double z_push = -p.s_push * s + p.z_push * c;
  return force * p.outward * z_push + p.weight * s_com;
}

double ComAhead(const PlanarPivot& p, double theta) {
  return p.s_com * std::cos(theta) + p.z_com * std::sin(theta);
}

// true when a force held for duration tips the body over: rk4 from rest through the push, then
// its energy about the edge against the barrier left
bool Tips(const PlanarPivot& p, double force, double duration, double max_step) {
  if (Moment(p, 0, force) <= 0) return false;  // the floor holds it flat
  const int steps = static_cast<int>(std::clamp(std::ceil(duration / max_step), 100.0, 1e6));
  const double h = duration / steps;
  double theta = 0, rate = 0;
  auto accel = [&](double th) { return Moment(p, th, force) / p.inertia; };
  for (int i = 0; i < steps; ++i) {
    double k1 = rate, l1 = accel(theta);
    double k2 = rate + 0.5 * h * l1, l2 = accel(theta + 0.5 * h * k1);
    double k3 = rate + 0.5 * h * l2, l3 = accel(theta + 0.5 * h * k2);
    double k4 = rate + h * l3, l4 = accel(theta + h * k3);
    theta += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    rate += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
    if (ComAhead(p, theta) >= 0) return true;
  }
  if (rate <= 0) return false;
  double rho = std::hypot(p.s_com, p.z_com);
  double z_com = -p.s_com * std::sin(theta) + p.z_com * std::cos(theta);
  return 0.5 * p.inertia * rate * rate >= p.weight * (rho - z_com);
}

}  // namespace

TipBound ComputeTipBound(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                         const std::vector<int>& contact_bodies, int body,
                         const std::optional<Eigen::Vector3d>& point,
                         const Eigen::Vector2d& direction, double duration, double max_step) {
  if (body <= 0 || body >= m->nbody) throw Error("tip bound: no body with id " +
                                                 std::to_string(body));
  if (!(direction.norm() > 0) || !direction.allFinite()) {
    throw Error("tip bound: the push direction must be a non-zero horizontal vector");
  }
  if (!(duration > 0) || !std::isfinite(duration)) {
    throw Error("tip bound: the push duration must be positive");
  }
  if (!(max_step > 0) || !std::isfinite(max_step)) {
    throw Error("tip bound: the integration step must be positive");
  }
  SupportPolygon polygon(SurfacesAt(m, d, qpos, contact_bodies));
  const Eigen::Vector3d com = CenterOfMass(d);
  Eigen::Vector2d ground = com.head<2>();
  if (!polygon.Contains(ground)) {
    throw Error("tip bound: the centre of mass is outside the support polygon");
  }
  Eigen::Vector2d e = direction.normalized();
  SupportPolygon::Exit exit = polygon.RayExit(ground, e);
  if (exit.edge < 0) throw Error("tip bound: the centre of mass is on the support polygon's edge");
  const auto& vertices = polygon.vertices();
  Eigen::Vector2d a = vertices[exit.edge];
  Eigen::Vector2d t = (vertices[(exit.edge + 1) % vertices.size()] - a).normalized();
  Eigen::Vector2d outward(t.y(), -t.x());
  Eigen::Vector3d pivot(a.x(), a.y(), polygon.floor_height());
  Eigen::Vector3d axis(t.x(), t.y(), 0);

  Eigen::Vector3d push;
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> body_rot(d->xmat + 9 * body);
  if (point) {
    push = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) + body_rot * *point;
  } else {
    push = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * body);
  }

  PlanarPivot plane;
  plane.inertia = 0;
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) {
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->ximat + 9 * b);
    Eigen::Map<const Eigen::Vector3d> principal(m->body_inertia + 3 * b);
    Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b) - pivot;
    Eigen::Vector3d across = r - r.dot(axis) * axis;
    Eigen::Vector3d local = rot.transpose() * axis;
    plane.inertia += local.dot(principal.asDiagonal() * local) +
                     m->body_mass[b] * across.squaredNorm();
    mass += m->body_mass[b];
  }
  plane.weight = mass * Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm();
  plane.s_com = outward.dot(ground - a);
  plane.z_com = com.z() - pivot.z();
  plane.s_push = outward.dot(push.head<2>() - a);
  plane.z_push = push.z() - pivot.z();
  plane.outward = e.dot(outward);

  TipBound bound;
  bound.edge_distance = -plane.s_com;
  bound.lever = plane.z_push;
  bound.inertia = plane.inertia;
  double rho = std::hypot(plane.s_com, plane.z_com);
  bound.barrier = plane.weight * (rho - plane.z_com);
  if (plane.z_push <= 0 || plane.outward <= 0) {
    bound.impulse = bound.force = std::numeric_limits<double>::infinity();
    return bound;
  }
  bound.impulse = std::sqrt(2 * plane.inertia * bound.barrier) / (plane.outward * plane.z_push);
  // bisection on the force: no tip at lo, a tip at hi
  double lo = 0, hi = 2 * (bound.impulse / duration + plane.weight * bound.edge_distance /
                                                         (plane.outward * plane.z_push));
  for (int i = 0; i < 60 && !Tips(plane, hi, duration, max_step); ++i) hi *= 2;
  for (int i = 0; i < 100 && hi - lo > 1e-9 * hi; ++i) {
    double mid = 0.5 * (lo + hi);
    (Tips(plane, mid, duration, max_step) ? hi : lo) = mid;
  }
  bound.force = lo;
  return bound;
}

}  // namespace hbal
