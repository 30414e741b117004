#include "model/contact_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "model/util/error.h"

namespace hbal {
namespace {

using RowMatrix3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// two candidates closer than this on the floor are one point (the lower is kept): far below a
// sole's size, far above round-off; also the hull's collinearity tolerance
constexpr double kMergeDistance = 1e-6;  // m
// rim points sampled on each end of a cylinder (its bottom is a disc when it stands upright)
constexpr int kCylinderRimPoints = 8;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? name : "body " + std::to_string(body);
}

std::string GeomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name ? name : "geom " + std::to_string(geom);
}

// a point of a frame (pos, rotation) at local coordinates, the first axis summed first
Eigen::Vector3d FramePoint(const Eigen::Vector3d& pos, const RowMatrix3d& rot,
                           const Eigen::Vector3d& local, int first) {
  const int a = (first + 1) % 3, b = (first + 2) % 3;
  const Eigen::Vector3d centre = pos + local[first] * rot.col(first);
  return centre + local[a] * rot.col(a) + local[b] * rot.col(b);
}

// corner `corner` of a box: corner % 4 of (+a, +b), (−a, +b), (−a, −b), (+a, −b) on the face
// whose outward normal points most down at d's pose (corners 4-7: on the face opposite it), a
// and b the two axes after the normal's; in the box's frame, `first` the normal's axis
Eigen::Vector3d BoxCorner(const mjModel* m, const mjData* d, int geom, int corner, int* first) {
  Eigen::Map<const RowMatrix3d> rot(d->geom_xmat + 9 * geom);
  Eigen::Map<const Eigen::Vector3d> size(m->geom_size + 3 * geom);
  int axis = 0;
  double sign = 1;
  double lowest = 2;
  for (int i = 0; i < 3; ++i) {
    for (double s : {-1.0, 1.0}) {
      const double z = s * rot(2, i);
      if (z < lowest) {
        lowest = z;
        axis = i;
        sign = s;
      }
    }
  }
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  Eigen::Vector3d local;
  local[axis] = (corner < 4 ? sign : -sign) * size[axis];
  local[a] = signs[corner % 4][0] * size[a];
  local[b] = signs[corner % 4][1] * size[b];
  *first = axis;
  return local;
}

Eigen::Vector3d AnchorPoint(const mjModel* m, const mjData* d, const ContactAnchor& anchor) {
  if (anchor.site >= 0) return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * anchor.site);
  Eigen::Map<const RowMatrix3d> rot(d->geom_xmat + 9 * anchor.geom);
  Eigen::Map<const Eigen::Vector3d> pos(d->geom_xpos + 3 * anchor.geom);
  if (anchor.box_corner >= 0) {
    int first = 2;
    const Eigen::Vector3d local = BoxCorner(m, d, anchor.geom, anchor.box_corner, &first);
    return FramePoint(pos, rot, local, first);
  }
  return FramePoint(pos, rot, anchor.local, anchor.first_axis);
}

// the points of a geom that can be its lowest along +z, in its own frame
void AddGeomCandidates(const mjModel* m, const mjData* d, int geom,
                       std::vector<ContactAnchor>* anchors) {
  Eigen::Map<const RowMatrix3d> rot(d->geom_xmat + 9 * geom);
  const Eigen::Vector3d size = Eigen::Map<const Eigen::Vector3d>(m->geom_size + 3 * geom);
  const Eigen::Vector3d up = rot.row(2).transpose();  // the world's +z in the geom's frame
  auto add = [&](const Eigen::Vector3d& local) { anchors->push_back({geom, -1, local}); };
  switch (m->geom_type[geom]) {
    case mjGEOM_BOX:
      // its 8 vertices, as corners of the face that points most down and of the opposite one
      for (int corner = 0; corner < 8; ++corner) {
        ContactAnchor anchor{geom, -1};
        anchor.box_corner = corner;
        anchor.local = BoxCorner(m, d, geom, corner, &anchor.first_axis);
        anchors->push_back(anchor);
      }
      break;
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[geom];
      const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        add(Eigen::Vector3d(vert[3 * v], vert[3 * v + 1], vert[3 * v + 2]));
      }
      break;
    }
    case mjGEOM_CAPSULE:
      // the bottom of each end sphere: the ends of the bottom segment when it lies flat
      for (double end : {1.0, -1.0}) add(Eigen::Vector3d(0, 0, end * size[1]) - size[0] * up);
      break;
    case mjGEOM_CYLINDER: {
      // the lowest rim point of each end (the bottom segment's ends when it lies flat) and, for
      // one that stands (its bottom a disc), points around both rims
      Eigen::Vector3d across(up.x(), up.y(), 0);
      for (double end : {1.0, -1.0}) {
        if (across.norm() > 1e-9) {
          add(Eigen::Vector3d(0, 0, end * size[1]) - size[0] * across.normalized());
        }
        for (int k = 0; k < kCylinderRimPoints; ++k) {
          const double angle = 2 * M_PI * k / kCylinderRimPoints;
          add(Eigen::Vector3d(size[0] * std::cos(angle), size[0] * std::sin(angle),
                              end * size[1]));
        }
      }
      break;
    }
    case mjGEOM_SPHERE:
      add(-size[0] * up);
      break;
    case mjGEOM_ELLIPSOID: {
      // x = diag(s) v, |v| = 1, lowest where v = −diag(s) up / |diag(s) up|
      const Eigen::Vector3d scaled = size.cwiseProduct(up);
      add(-size.cwiseProduct(scaled) / scaled.norm());
      break;
    }
    default:
      throw Error("contact body '" + BodyName(m, m->geom_bodyid[geom]) + "': its geom '" +
                  GeomName(m, geom) +
                  "' is a plane or height field, which cannot be a sole: name sites for it");
  }
}

// the candidates of every collision geom (contype or conaffinity non-zero) of the body
void AddBodyCandidates(const mjModel* m, const mjData* d, int body,
                       std::vector<ContactAnchor>* candidates) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) {
      continue;
    }
    AddGeomCandidates(m, d, g, candidates);
  }
}

// the candidates within the tolerance of the lowest, one per floor position, their hull ordered
// from the body's x axis; the surface's anchors and points
void ReduceToPolygon(const mjModel* m, const mjData* d, int body,
                     const std::vector<ContactAnchor>& candidates, bool tolerance,
                     ContactSurface* surface) {
  std::vector<Eigen::Vector3d> world;
  for (const ContactAnchor& anchor : candidates) world.push_back(AnchorPoint(m, d, anchor));
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : world) {
    low = low.cwiseMin(p.head<2>());
    high = high.cwiseMax(p.head<2>());
    lowest = std::min(lowest, p.z());
  }
  const double limit =
      tolerance ? lowest + kContactSurfaceTolerance +
                      kContactSurfaceRelativeTolerance * (high - low).norm()
                : std::numeric_limits<double>::infinity();
  // lowest first (stable: equal heights keep their order), then one per floor position
  std::vector<int> order(world.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return world[i].z() < world[j].z(); });
  std::vector<int> kept;
  std::vector<Eigen::Vector2d> floor;
  for (int i : order) {
    if (world[i].z() > limit) break;
    const Eigen::Vector2d p = world[i].head<2>();
    bool repeated = false;
    for (const Eigen::Vector2d& q : floor) repeated = repeated || (p - q).norm() <= kMergeDistance;
    if (repeated) continue;
    kept.push_back(i);
    floor.push_back(p);
  }
  std::vector<int> hull = ConvexHullIndices(floor, kMergeDistance);
  // one or two points: their hull is themselves
  if (hull.empty()) hull.push_back(0);
  // from the body's x axis on the floor (its y axis for a body whose x points up or down)
  Eigen::Map<const RowMatrix3d> frame(d->xmat + 9 * body);
  Eigen::Vector2d reference = frame.col(0).head<2>();
  if (reference.norm() < 0.1) reference = Eigen::Vector2d(frame(1, 1), -frame(0, 1));
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int h : hull) centre += floor[h];
  centre /= hull.size();
  int first = 0;
  double smallest = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < hull.size(); ++h) {
    const Eigen::Vector2d r = floor[hull[h]] - centre;
    // in [0, 2π), a point on the axis (to round-off) at 0
    double angle = std::atan2(Cross(reference, r), reference.dot(r));
    if (angle < 0) angle += 2 * M_PI;
    if (angle > 2 * M_PI - 1e-9) angle = 0;
    if (angle < smallest) {
      smallest = angle;
      first = static_cast<int>(h);
    }
  }
  std::rotate(hull.begin(), hull.begin() + first, hull.end());
  surface->anchors.clear();
  surface->points.clear();
  for (int h : hull) {
    surface->anchors.push_back(candidates[kept[h]]);
    surface->points.push_back(world[kept[h]]);
  }
}

}  // namespace

std::vector<int> ConvexHullIndices(const std::vector<Eigen::Vector2d>& points, double tolerance) {
  std::vector<int> sorted(points.size());
  std::iota(sorted.begin(), sorted.end(), 0);
  std::sort(sorted.begin(), sorted.end(), [&](int i, int j) {
    const Eigen::Vector2d &a = points[i], &b = points[j];
    return a.x() < b.x() || (a.x() == b.x() && (a.y() < b.y() || (a.y() == b.y() && i < j)));
  });
  // p turns right of, or lies within tolerance of, the line from a to b
  auto drop = [&](int a, int b, int p) {
    const Eigen::Vector2d edge = points[b] - points[a];
    const double cross = Cross(edge, points[p] - points[a]);
    return tolerance > 0 ? cross <= tolerance * edge.norm() : cross <= 0;
  };
  std::vector<int> hull(2 * points.size());
  int k = 0;
  for (size_t i = 0; i < sorted.size(); ++i) {
    while (k >= 2 && drop(hull[k - 2], hull[k - 1], sorted[i])) --k;
    hull[k++] = sorted[i];
  }
  for (int i = static_cast<int>(sorted.size()) - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && drop(hull[k - 2], hull[k - 1], sorted[i])) --k;
    hull[k++] = sorted[i];
  }
  hull.resize(std::max(k - 1, 0));
  return hull;
}

Eigen::Vector3d ContactSurface::Center() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / points.size());
}

void ContactSurface::Update(const mjModel* m, const mjData* d) {
  points.resize(anchors.size());
  for (size_t i = 0; i < anchors.size(); ++i) points[i] = AnchorPoint(m, d, anchors[i]);
}

ContactSurface FindContactSurface(const mjModel* m, const mjData* d, int body,
                                  const ContactSurfaceOptions& options) {
  ContactSurface surface;
  surface.body = body;
  std::vector<ContactAnchor> candidates;
  if (!options.sites.empty()) {
    for (int site : options.sites) {
      if (site < 0 || site >= m->nsite || m->site_bodyid[site] != body) {
        const char* name = site >= 0 && site < m->nsite ? mj_id2name(m, mjOBJ_SITE, site) : nullptr;
        throw Error("contact body '" + BodyName(m, body) + "': site '" +
                    (name ? name : std::to_string(site)) + "' is not one of its sites");
      }
      candidates.push_back({-1, site, Eigen::Vector3d::Zero(), 2});
    }
    ReduceToPolygon(m, d, body, candidates, false, &surface);
    return surface;
  }
  AddBodyCandidates(m, d, body, &candidates);
  if (candidates.empty()) {
    throw Error("contact body '" + BodyName(m, body) +
                "' has no collision geom (contype or conaffinity non-zero) to define its sole: "
                "add one, or name contact sites for it");
  }
  ReduceToPolygon(m, d, body, candidates, true, &surface);
  return surface;
}

std::vector<Eigen::Vector3d> SoleCandidatePoints(const mjModel* m, const mjData* d, int body) {
  std::vector<ContactAnchor> candidates;
  AddBodyCandidates(m, d, body, &candidates);
  std::vector<Eigen::Vector3d> points;
  for (const ContactAnchor& anchor : candidates) points.push_back(AnchorPoint(m, d, anchor));
  return points;
}

std::vector<ContactSurface> FindContactSurfaces(const mjModel* m, const mjData* d,
                                                const std::vector<int>& bodies) {
  std::vector<ContactSurface> surfaces;
  for (int body : bodies) surfaces.push_back(FindContactSurface(m, d, body));
  return surfaces;
}

void UpdateContactSurfaces(const mjModel* m, const mjData* d,
                           std::vector<ContactSurface>* surfaces) {
  for (ContactSurface& surface : *surfaces) surface.Update(m, d);
}

int CountContactPoints(const std::vector<ContactSurface>& surfaces) {
  int count = 0;
  for (const ContactSurface& surface : surfaces) count += surface.size();
  return count;
}

std::vector<int> ContactPointCounts(const std::vector<ContactSurface>& surfaces) {
  std::vector<int> counts;
  for (const ContactSurface& surface : surfaces) counts.push_back(surface.size());
  return counts;
}

Eigen::MatrixXd ContactPointJacobian(const mjModel* m, const mjData* d,
                                     const std::vector<ContactSurface>& surfaces) {
  const int nv = m->nv;
  Eigen::MatrixXd jac(3 * CountContactPoints(surfaces), nv);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv);
  int row = 0;
  for (const ContactSurface& surface : surfaces) {
    for (const Eigen::Vector3d& point : surface.points) {
      mj_jac(m, d, jacp.data(), nullptr, point.data(), surface.body);
      jac.middleRows(row, 3) = jacp;
      row += 3;
    }
  }
  return jac;
}

Eigen::MatrixXd ContactPointJacobian(const mjModel* m, const mjData* d,
                                     const std::vector<ContactSurface>& surfaces,
                                     const std::vector<int>& bodies,
                                     const Eigen::MatrixXd& body_jacobian) {
  Eigen::MatrixXd jac;
  ContactPointJacobian(m, d, surfaces, bodies, body_jacobian, &jac);
  return jac;
}

void ContactPointJacobian(const mjModel* m, const mjData* d,
                          const std::vector<ContactSurface>& surfaces,
                          const std::vector<int>& bodies, const Eigen::MatrixXd& body_jacobian,
                          Eigen::MatrixXd* out) {
  const int nv = m->nv;
  Eigen::MatrixXd& jac = *out;
  jac.resize(3 * CountContactPoints(surfaces), nv);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp;
  int row = 0;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const ContactSurface& surface = surfaces[s];
    const bool from_body = s < bodies.size() && bodies[s] == surface.body &&
                           body_jacobian.rows() >= 6 * static_cast<Eigen::Index>(s + 1);
    if (!from_body) {
      jacp.resize(3, nv);
      for (const Eigen::Vector3d& point : surface.points) {
        mj_jac(m, d, jacp.data(), nullptr, point.data(), surface.body);
        jac.middleRows(row, 3) = jacp;
        row += 3;
      }
      continue;
    }
    // v + ω × r column by column (a column's 6 rows are contiguous), r from the body's origin
    // (the points' r first, kept per thread: the loop below then reads nothing it writes)
    const Eigen::Vector3d origin = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * surface.body);
    thread_local std::vector<Eigen::Vector3d> offsets;
    offsets.resize(surface.points.size());
    for (size_t i = 0; i < offsets.size(); ++i) offsets[i] = surface.points[i] - origin;
    for (int c = 0; c < nv; ++c) {
      const double* vw = body_jacobian.col(c).data() + 6 * s;
      double* out = jac.col(c).data() + row;
      for (const Eigen::Vector3d& r : offsets) {
        out[0] = vw[0] + (vw[4] * r.z() - vw[5] * r.y());
        out[1] = vw[1] + (vw[5] * r.x() - vw[3] * r.z());
        out[2] = vw[2] + (vw[3] * r.y() - vw[4] * r.x());
        out += 3;
      }
    }
    row += 3 * surface.size();
  }
}

}  // namespace hbal
