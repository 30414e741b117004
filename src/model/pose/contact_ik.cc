#include "model/pose/contact_ik.h"

#include <string>

#include <Eigen/Cholesky>

#include "model/constrained_dynamics.h"
#include "model/kinematics.h"
#include "model/tangent.h"
#include "model/util/error.h"

namespace hbal {
namespace {

constexpr int kMaxIterations = 30;

std::vector<int> Bodies(const std::vector<BodyPose>& targets) {
  std::vector<int> bodies;
  for (const BodyPose& target : targets) bodies.push_back(target.body);
  return bodies;
}

}  // namespace

std::vector<BodyPose> BodyPoses(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                const std::vector<int>& bodies) {
  SetKinematics(m, d, qpos);
  std::vector<BodyPose> poses;
  for (int body : bodies) {
    BodyPose pose;
    pose.body = body;
    pose.pos = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
    pose.quat = Eigen::Map<const Eigen::Vector4d>(d->xquat + 4 * body);
    poses.push_back(pose);
  }
  return poses;
}

Eigen::VectorXd PoseError(const mjData* d, const std::vector<BodyPose>& targets) {
  Eigen::VectorXd error(6 * targets.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    int body = targets[i].body;
    error.segment<3>(6 * i) = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) -
                              targets[i].pos;
    // q = q_err q_target: q_err = q conj(q_target), as a world-frame rotation vector
    mjtNum conj[4], q_err[4];
    mju_negQuat(conj, targets[i].quat.data());
    mju_mulQuat(q_err, d->xquat + 4 * body, conj);
    mju_quat2Vel(error.data() + 6 * i + 3, q_err, 1.0);
  }
  return error;
}

Eigen::VectorXd ProjectOntoContacts(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                    const std::vector<BodyPose>& targets, double tolerance) {
  std::vector<int> bodies = Bodies(targets);
  Eigen::VectorXd current = qpos;
  for (int iteration = 0; iteration <= kMaxIterations; ++iteration) {
    SetKinematics(m, d, current);
    Eigen::VectorXd error = PoseError(d, targets);
    if (error.lpNorm<Eigen::Infinity>() <= tolerance) return current;
    if (iteration == kMaxIterations || !error.allFinite()) break;
    Eigen::MatrixXd jac = ContactJacobian(m, d, bodies);
    // least-norm step: Δ = −Jᵀ (J Jᵀ)⁻¹ e
    Eigen::VectorXd step = -jac.transpose() * (jac * jac.transpose()).ldlt().solve(error);
    current = IntegratePose(m, current, step);
  }
  throw Error("contact ik: the contact bodies cannot keep their poses from this pose");
}

}  // namespace hbal
