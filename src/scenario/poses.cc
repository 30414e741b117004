#include "scenario/poses.h"

#include <algorithm>

#include "model/pose/pose_ik.h"
#include "model/pose/stand_pose.h"

namespace hbal {

Eigen::VectorXd ResolvePose(Robot& robot, const PoseRef& pose,
                            const std::vector<std::string>& contacts,
                            const std::vector<std::pair<std::string, Eigen::VectorXd>>& earlier,
                            const StandOptions& stand) {
  const std::string& from = pose.generated ? pose.spec.from : pose.keyframe;
  Eigen::VectorXd start;
  // a keyframe named stand is the model's own: it wins over the generated pose
  if (from == kStandPoseName && mj_name2id(robot.model(), mjOBJ_KEY, kStandPoseName) < 0) {
    start = FindStandPose(robot, robot.BodyIds(contacts), stand).qpos;
  }
  if (!pose.generated) return start.size() ? start : robot.PoseQpos(pose.keyframe);
  PoseSpec spec = pose.spec;
  spec.roles = stand.roles;
  if (start.size()) spec.from_qpos = start;
  for (const auto& [name, qpos] : earlier) {
    if (name == spec.from) spec.from_qpos = qpos;
  }
  spec.fixed.clear();
  for (const std::string& body : contacts) {
    const bool shifted = std::any_of(spec.body_shift.begin(), spec.body_shift.end(),
                                     [&](const BodyShift& b) { return b.body == body; });
    if (!shifted) spec.fixed.push_back(body);
  }
  return SolvePoseIk(robot, spec).qpos;
}

}  // namespace hbal
