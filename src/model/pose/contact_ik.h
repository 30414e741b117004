// inverse kinematics that makes a pose consistent with its contacts: the contact bodies keep
// their poses while the rest moves as little as possible.
#ifndef HBAL_MODEL_POSE_CONTACT_IK_H_
#define HBAL_MODEL_POSE_CONTACT_IK_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// a body's world pose
struct BodyPose {
  int body = -1;
  Eigen::Vector3d pos;
  Eigen::Vector4d quat;  // w, x, y, z
};

// the poses of bodies at qpos (uses d as scratch)
std::vector<BodyPose> BodyPoses(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                const std::vector<int>& bodies);

// 6 rows per body: position error (m), then world-frame rotation error (rad), at the
// kinematics in d
Eigen::VectorXd PoseError(const mjData* d, const std::vector<BodyPose>& targets);

// gauss-newton with least-norm steps in the tangent space: returns qpos ⊕ Δ with every target
// met to tolerance (m, rad); throws Error when it does not converge
Eigen::VectorXd ProjectOntoContacts(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                    const std::vector<BodyPose>& targets,
                                    double tolerance = 1e-12);

}  // namespace hbal

#endif  // HBAL_MODEL_POSE_CONTACT_IK_H_
