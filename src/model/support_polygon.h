// the support polygon of the contact soles and how far the centre of mass is from its edges.
#ifndef HBAL_MODEL_SUPPORT_POLYGON_H_
#define HBAL_MODEL_SUPPORT_POLYGON_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/contact_surface.h"

namespace hbal {

// the convex hull of the contact surfaces' points, projected on the floor (x, y)
class SupportPolygon {
 public:
  explicit SupportPolygon(const std::vector<ContactSurface>& surfaces);

  // counter-clockwise; edge i runs from vertex i to vertex i + 1
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  // mean height of the contact points, m
  double floor_height() const { return floor_height_; }
  bool Contains(const Eigen::Vector2d& p) const;
  // the smallest distance from p to an edge's line, positive inside, negative outside (then the
  // distance beyond the edge it is furthest past)
  double SignedMargin(const Eigen::Vector2d& p) const;

  struct Exit {
    double distance = 0;  // along the ray, m
    int edge = -1;        // the edge it leaves through
  };
  // where the ray from p (inside) along a unit direction leaves the polygon
  Exit RayExit(const Eigen::Vector2d& p, const Eigen::Vector2d& direction) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  double floor_height_ = 0;
};

struct SupportMargins {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // world, m
  double com_height = 0;  // above the soles, m
  bool inside = false;    // the com's floor projection is inside the support polygon
  // from that projection to the polygon's boundary along +x, -x, +y, -y, m (0 when outside)
  double forward = 0, backward = 0, left = 0, right = 0;
  double lipm_omega = 0;  // sqrt(g / com_height): the linear inverted pendulum's rate, 1/s
};

// the margins at qpos standing on the soles of contact_bodies; uses d as scratch
SupportMargins ComputeSupportMargins(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                     const std::vector<int>& contact_bodies);

// the contact surfaces of contact_bodies found at qpos, with d's kinematics and com positions
// computed
std::vector<ContactSurface> SurfacesAt(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                       const std::vector<int>& contact_bodies);

}  // namespace hbal

#endif  // HBAL_MODEL_SUPPORT_POLYGON_H_
