// the flat sole of a contact body: the four corners of its box geom's lowest face.
#ifndef HBAL_MODEL_SOLE_H_
#define HBAL_MODEL_SOLE_H_

#include <array>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

constexpr int kSoleCorners = 4;

struct Sole {
  int body = -1;
  int geom = -1;
  // corners in world coordinates, in order around the face
  std::array<Eigen::Vector3d, kSoleCorners> corners;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // outward, away from the body (down when flat)
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitZ();
};

// the sole at the kinematics in d (mj_kinematics done); throws Error if the body has no box
Sole FindSole(const mjModel* m, const mjData* d, int body);

// translational jacobians of every sole corner stacked, 3 rows per corner, 3·4·bodies x nv
Eigen::MatrixXd CornerJacobian(const mjModel* m, const mjData* d, const std::vector<Sole>& soles);

}  // namespace hbal

#endif  // HBAL_MODEL_SOLE_H_
