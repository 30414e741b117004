// the contact surface of a contact body: the points at which the floor can push on it, the
// vertices of a convex polygon on the floor, any number of them, fixed in the body.
//
// found from the body's collision geoms (contype or conaffinity non-zero) at a pose: the points
// of each geom that can be lowest along the floor normal (+z) (box: its 8 vertices; mesh: its
// vertices, whose hull is what mujoco collides; capsule: the bottom points of its two end
// spheres; cylinder: the lowest rim point of each end, and the rims of an upright one; sphere
// and ellipsoid: the lowest point), those within kContactSurfaceTolerance (+ a part relative to
// the body's size) of the lowest of all, projected on the floor and reduced to their convex
// polygon. the points stay where they are on the geoms (a contact jacobian needs material
// points); only their order and which of them count come from the projection. or, for a robot
// that says where its contacts are, the body's named sites, reduced the same way.
//
// the surface is found once at a pose where the body stands on the floor and then carried with
// the body (Update): a foot that tilts keeps its points, as the flat-contact constraints of
// eq. (6) keep the whole sole on the floor (a box's points stay the corners of its face that
// points most down: see ContactAnchor::box_corner).
#ifndef HBAL_MODEL_CONTACT_SURFACE_H_
#define HBAL_MODEL_CONTACT_SURFACE_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// a point is in the polygon when it is at most this much above the lowest point of the body's
// geoms, plus kContactSurfaceRelativeTolerance times the body's horizontal extent. 1 mm is the
// order of mujoco's soft-contact penetration under a loaded sole (a keyframe's ~1 mm), so a
// point that close to the lowest touches the floor when the sole carries weight; the relative
// part keeps a sole whose pose is level only to a 1 % slope (hand-made keyframes, ik poses) whole
// (a 0.24 m sole: 3.4 mm), and is far below a box sole's thickness (5 cm) or a capsule's radius
constexpr double kContactSurfaceTolerance = 1e-3;           // m
constexpr double kContactSurfaceRelativeTolerance = 0.01;   // of the body's extent

// what a contact body's surface is made of
struct ContactSurfaceOptions {
  // sites of the body (site ids) to take as its contact points instead of its geoms; empty: the
  // geoms. they need not lie in a plane; at least one
  std::vector<int> sites;
};

// where a contact point is fixed: a geom's or a site's frame and the point's coordinates there
struct ContactAnchor {
  int geom = -1;  // the geom whose frame holds `local`, or -1
  int site = -1;  // or the site (then `local` is zero)
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  // the frame axis summed first: a box's face normal, so that its corners are computed as
  // face centre + a + b, as the box soles always were (bit for bit)
  int first_axis = 2;
  // a box's corner (0-7) on its face that points most down at the pose (4-7: on the opposite
  // face), counter-clockwise from (+a, +b), a and b the axes after the normal's: re-chosen at
  // every Update, as the box soles always were, so a box flipped past 45° stands on its new
  // bottom face (in falls only); -1: `local` is fixed
  int box_corner = -1;
};

struct ContactSurface {
  int body = -1;
  std::vector<ContactAnchor> anchors;
  // the contact points in world coordinates at the last Find/Update, counter-clockwise about
  // the floor normal, starting at the first one counter-clockwise from the body's x axis (a box
  // sole: front left, back left, back right, front right)
  std::vector<Eigen::Vector3d> points;

  int size() const { return static_cast<int>(points.size()); }
  // the mean of the points
  Eigen::Vector3d Center() const;
  // the points at d's kinematics (mj_kinematics done)
  void Update(const mjModel* m, const mjData* d);
};

// the surface of body at the kinematics in d (mj_kinematics done). throws Error naming the body
// when it has no collision geom (and no sites were named), or a named site is not on it
ContactSurface FindContactSurface(const mjModel* m, const mjData* d, int body,
                                  const ContactSurfaceOptions& options = {});

// the points of a body's collision geoms that can be lowest along +z (the candidates above, all
// of them), world frame, at the kinematics in d; empty for a body without collision geoms
std::vector<Eigen::Vector3d> SoleCandidatePoints(const mjModel* m, const mjData* d, int body);

// the surfaces of bodies at the kinematics in d, from their geoms
std::vector<ContactSurface> FindContactSurfaces(const mjModel* m, const mjData* d,
                                                const std::vector<int>& bodies);

// every surface Update'd at d's kinematics
void UpdateContactSurfaces(const mjModel* m, const mjData* d,
                           std::vector<ContactSurface>* surfaces);

// the number of contact points of all surfaces, and each surface's count
int CountContactPoints(const std::vector<ContactSurface>& surfaces);
std::vector<int> ContactPointCounts(const std::vector<ContactSurface>& surfaces);

// translational jacobians of every contact point stacked, 3 rows per point in surface order,
// 3·points x nv; d needs mj_kinematics and mj_comPos (mj_jac)
Eigen::MatrixXd ContactPointJacobian(const mjModel* m, const mjData* d,
                                     const std::vector<ContactSurface>& surfaces);
// the same from the jacobians of the surfaces' bodies at their origins (ContactJacobian's rows,
// 6 a body in surface order, translational first): J_p = J_v − [p − x_b]× J_ω, no tree walk
// (equal to mj_jac's to rounding); bodies are the bodies of body_jacobian's blocks, and a
// surface on another body than its block's is taken through mj_jac
Eigen::MatrixXd ContactPointJacobian(const mjModel* m, const mjData* d,
                                     const std::vector<ContactSurface>& surfaces,
                                     const std::vector<int>& bodies,
                                     const Eigen::MatrixXd& body_jacobian);
// the same into jac, reusing its storage (no allocation once sized, unless a surface is taken
// through mj_jac)
void ContactPointJacobian(const mjModel* m, const mjData* d,
                          const std::vector<ContactSurface>& surfaces,
                          const std::vector<int>& bodies, const Eigen::MatrixXd& body_jacobian,
                          Eigen::MatrixXd* jac);

// the convex hull of points (andrew's monotone chain): their indices counter-clockwise from the
// lowest x (then y); a point at most `tolerance` from the line through its neighbours (and a
// repeated point) is dropped (tolerance 0: only exactly collinear ones)
std::vector<int> ConvexHullIndices(const std::vector<Eigen::Vector2d>& points,
                                   double tolerance = 0);

}  // namespace hbal

#endif  // HBAL_MODEL_CONTACT_SURFACE_H_
