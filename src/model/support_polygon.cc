#include "model/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "model/pose/pose_ik.h"
#include "model/util/error.h"

namespace hbal {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

SupportPolygon::SupportPolygon(const std::vector<ContactSurface>& surfaces) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(CountContactPoints(surfaces));
  for (const ContactSurface& surface : surfaces) {
    for (const Eigen::Vector3d& point : surface.points) {
      points.push_back(point.head<2>());
      floor_height_ += point.z();
    }
  }
  if (points.empty()) throw Error("support polygon: no contact soles");
  floor_height_ /= points.size();
  const std::vector<int> hull = ConvexHullIndices(points);
  vertices_.reserve(hull.size());
  for (int i : hull) vertices_.push_back(points[i]);
  if (vertices_.size() < 3) throw Error("support polygon: the soles have no area");
}

bool SupportPolygon::Contains(const Eigen::Vector2d& p) const {
  const int n = vertices_.size();
  for (int i = 0; i < n; ++i) {
    if (Cross(vertices_[(i + 1) % n] - vertices_[i], p - vertices_[i]) < 0) return false;
  }
  return true;
}

double SupportPolygon::SignedMargin(const Eigen::Vector2d& p) const {
  const int n = vertices_.size();
  double margin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d edge = vertices_[(i + 1) % n] - vertices_[i];
    margin = std::min(margin, Cross(edge, p - vertices_[i]) / edge.norm());
  }
  return margin;
}

SupportPolygon::Exit SupportPolygon::RayExit(const Eigen::Vector2d& p,
                                             const Eigen::Vector2d& direction) const {
  // p + t·direction meets edge a + s(b − a), s in [0, 1], at the smallest t ≥ 0
  Exit exit;
  exit.distance = std::numeric_limits<double>::infinity();
  const int n = vertices_.size();
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d a = vertices_[i], edge = vertices_[(i + 1) % n] - a;
    double denom = Cross(direction, edge);
    if (denom <= 0) continue;  // parallel, or entering through this edge
    double t = Cross(a - p, edge) / denom;
    double s = Cross(a - p, direction) / denom;
    if (t >= 0 && s >= -1e-12 && s <= 1 + 1e-12 && t < exit.distance) {
      exit.distance = t;
      exit.edge = i;
    }
  }
  return exit;
}

std::vector<ContactSurface> SurfacesAt(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                       const std::vector<int>& contact_bodies) {
  if (qpos.size() != m->nq || !qpos.allFinite()) {
    throw Error("support polygon: qpos needs " + std::to_string(m->nq) + " finite numbers");
  }
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  mj_kinematics(m, d);
  mj_comPos(m, d);
  return FindContactSurfaces(m, d, contact_bodies);
}

SupportMargins ComputeSupportMargins(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                     const std::vector<int>& contact_bodies) {
  SupportPolygon polygon(SurfacesAt(m, d, qpos, contact_bodies));
  SupportMargins margins;
  margins.com = CenterOfMass(d);
  margins.com_height = margins.com.z() - polygon.floor_height();
  Eigen::Vector2d ground = margins.com.head<2>();
  margins.inside = polygon.Contains(ground);
  if (margins.inside) {
    margins.forward = polygon.RayExit(ground, {1, 0}).distance;
    margins.backward = polygon.RayExit(ground, {-1, 0}).distance;
    margins.left = polygon.RayExit(ground, {0, 1}).distance;
    margins.right = polygon.RayExit(ground, {0, -1}).distance;
  }
  double gravity = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm();
  if (margins.com_height > 0) margins.lipm_omega = std::sqrt(gravity / margins.com_height);
  return margins;
}

}  // namespace hbal
