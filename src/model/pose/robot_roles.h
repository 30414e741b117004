// the roles the pose generators give bodies and joints (the base, the torso, the knees), found
// from the kinematic tree unless a robot names them.
#ifndef HBAL_MODEL_POSE_ROBOT_ROLES_H_
#define HBAL_MODEL_POSE_ROBOT_ROLES_H_

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace hbal {

// what a scenario's robot section (torso:, knees:) or the command line (--torso, --knees) names;
// empty entries are found by the rules of FindRobotRoles
struct RoleNames {
  std::string torso;
  std::vector<std::string> knees;
};

struct RobotRoles {
  int base = -1;           // body: the free joint's; its orientation is held by com and knee moves
  int torso = -1;          // body: rotated by torso_pitch, held upright by com moves
  std::vector<int> knees;  // hinge joints of knee_bend, one per leg
  std::vector<double> knee_signs;  // +1 or -1: the direction that bends each knee
};

// the rules, for help texts and errors:
//   base   the body of the model's one free joint
//   torso  the heaviest body (own mass) of the base and those of its children whose subtrees
//          hold no contact body
//   knees  per contact body, on the chain from the base to it, the hinge nearest to it (not
//          its own joints) whose axis is within 30° of the world's lateral (y) axis at the pose;
//          it bends toward the side of its range with more room from the pose
// legs: the contact bodies (and moved feet) whose chains hold the knees. d holds the kinematics
// of the pose (mj_kinematics done). knees are found only when with_knees. throws Error naming
// the setting to use (torso, knees) when a rule finds nothing or a named body or joint does not
// exist
RobotRoles FindRobotRoles(const mjModel* m, const mjData* d, const std::vector<int>& legs,
                          const RoleNames& names, const std::string& robot_name,
                          bool with_knees = true);

// the body of the model's one free joint; throws Error when it has none or several
int BaseBody(const mjModel* m, const std::string& robot_name);

}  // namespace hbal

#endif  // HBAL_MODEL_POSE_ROBOT_ROLES_H_
