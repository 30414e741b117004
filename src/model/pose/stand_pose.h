// a standing pose built from the model alone (--pose stand, initial_pose: stand): the soles flat
// on the floor at mujoco's soft-contact equilibrium, the knees bent, the com over the middle of
// the support polygon.
#ifndef HBAL_MODEL_POSE_STAND_POSE_H_
#define HBAL_MODEL_POSE_STAND_POSE_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/pose/robot_roles.h"
#include "model/robot.h"

namespace hbal {

// the pose name that asks for it, wherever a keyframe name is taken (a model's own keyframe of
// that name is taken instead)
constexpr const char* kStandPoseName = "stand";

struct StandOptions {
  double knee_bend = 0.3;  // rad, each knee (robot_roles.h) from its value there, 0: straight
  RoleNames roles;
  std::string from;  // the keyframe to start from; empty: the model's reference pose qpos0
};

struct StandPose {
  Eigen::VectorXd qpos;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();     // its floor projection, m
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();  // the support polygon's centroid, m
  double depth = 0;  // how far the lowest sole point is below the floor, m (soft contact)
  double vertical_residual = 0;  // N, the vertical base force mj_inverse still needs there
};

// from the model's reference pose qpos0 (or a keyframe): each sole turned level and raised to
// the highest one's when it is not (a model drawn a little out of level; pose ik on the soles'
// poses), the knees bent by knee_bend with the soles kept where they are, the com moved over
// the support polygon's centroid (pose ik, pose_ik.h), then the robot lowered onto the floor
// to the height at which mujoco's contacts carry its weight (mj_inverse, bisection to 0.1 µm).
// throws Error saying what to add or change when the soles cannot be levelled, the model has no
// floor, the pose cannot be reached, or the floor cannot hold τ₀ (eq. 8) there
StandPose FindStandPose(Robot& robot, const std::vector<int>& contacts,
                        const StandOptions& options = {});

}  // namespace hbal

#endif  // HBAL_MODEL_POSE_STAND_POSE_H_
