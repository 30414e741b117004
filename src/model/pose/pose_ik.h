// inverse kinematics for nominal poses (paper IV-C-2): com, trunk and knee targets relative to a
// starting pose while the contact bodies keep their world poses.
#ifndef HBAL_MODEL_POSE_POSE_IK_H_
#define HBAL_MODEL_POSE_POSE_IK_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/pose/robot_roles.h"
#include "model/robot.h"

namespace hbal {

// a body moved from its place in the from pose, keeping its orientation (a swing foot), or
// turned by a world-frame rotation about its origin as well (a sole levelled)
struct BodyShift {
  std::string body;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // m, world frame
  Eigen::Vector4d rotation = Eigen::Vector4d(1, 0, 0, 0);  // unit quaternion (w, x, y, z)
};

// a generated pose: targets relative to a starting pose, with the contact bodies fixed. a zero
// entry adds no target. the bodies and joints they act on are roles (robot_roles.h: the base,
// the torso, the knees; robot A's pelvis, chest, left_knee and right_knee). entries combine: the
// base's orientation is held when com_shift, knee_bend or body_shift is set, the torso's when
// com_shift or body_shift is (it follows torso_pitch when that is set; when the torso is the
// base, torso_pitch wins), and with knee_bend the knees set the com height, so com_shift then
// moves the com in x, y only (its z must be 0). body_shift without knee_bend keeps the com
// height too.
struct PoseSpec {
  std::string from = "upright";  // keyframe name or "default"; names from_qpos when that is set
  Eigen::VectorXd from_qpos;     // the starting pose itself (another generated pose), if set
  // m, world frame; the trunk (base and torso) keeps its orientation
  Eigen::Vector3d com_shift = Eigen::Vector3d::Zero();
  // rad, positive = torso bent forward (about world y, toward +x); the com keeps its x, y
  double torso_pitch = 0;
  // rad by which every knee bends more; the base keeps its orientation, the com its x, y
  double knee_bend = 0;
  // bodies moved by a world-frame shift with their orientation kept (not also in fixed)
  std::vector<BodyShift> body_shift;
  // bodies that keep their world pose
  std::vector<std::string> fixed = {"left_foot", "right_foot"};
  RoleNames roles;  // the torso and knees, when the robot's rules do not find them
  // false: the body shifts alone are the targets, the com and the trunk's orientation free (a
  // sole levelled may need the base to roll)
  bool hold_trunk = true;
};

struct PoseIkResult {
  Eigen::VectorXd qpos;
  double fixed_error = 0;   // largest fixed-body error, m or rad
  double target_error = 0;  // largest target error, m or rad
  int iterations = 0;       // gauss-newton steps tried
};

// every other dof moves as little as possible (damped least change per step). throws Error
// when the spec is not finite, a target cannot be reached, or a joint leaves its range; the
// robot's errors for unknown bodies and poses. uses robot.data() as scratch.
PoseIkResult SolvePoseIk(Robot& robot, const PoseSpec& spec);

// whole-robot com and its 3 x nv jacobian, at the kinematics in d (mj_kinematics, mj_comPos)
Eigen::Vector3d CenterOfMass(const mjData* d);
Eigen::MatrixXd CenterOfMassJacobian(const mjModel* m, mjData* d);

}  // namespace hbal

#endif  // HBAL_MODEL_POSE_POSE_IK_H_
