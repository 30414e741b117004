// what hbal info prints of a robot: its model, the pose generators' roles, a pose with its
// constraints, rank, τ₀, support margins and the tip bound of a push.
#ifndef HBAL_CLI_INFO_PRINTING_H_
#define HBAL_CLI_INFO_PRINTING_H_

#include <string>
#include <vector>

#include "model/floor.h"
#include "model/pose/named_pose.h"
#include "model/robot.h"

namespace hbal {

// hbal info's options
struct InfoOptions {
  std::string mjcf;
  std::string contacts;
  PoseOptions pose;
  std::string push_body;
  std::vector<double> push_point;      // body frame; empty: the body's com
  std::vector<double> push_direction = {1, 0};
  double push_duration = 0.1;
  std::string floor = "auto";
  std::string save_pose;  // write the pose's qpos here (json)
  std::string actuators = "model";  // or torque: the servos made motors
};

// the model's sizes, bodies, keyframes and actuators: what any mjcf has
void PrintModel(const InfoOptions& options, const LoadedRobot& loaded);

// the roles of the pose generators (robot_roles.h), with what found them
void PrintRoles(Robot& robot, const std::vector<int>& legs, const PoseOptions& pose);

// the pose, its constraints, rank, τ₀ and margins
void PrintPose(const InfoOptions& options, Robot& robot, const std::vector<int>& bodies,
               const std::vector<std::string>& contacts);

}  // namespace hbal

#endif  // HBAL_CLI_INFO_PRINTING_H_
