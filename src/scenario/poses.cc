#include "scenario/poses.h"

#include <algorithm>

#include "model/pose_ik.h"

namespace hbal {

Eigen::VectorXd ResolvePose(const Robot& robot, const PoseRef& pose,
                            const std::vector<std::string>& contacts,
                            const std::vector<std::pair<std::string, Eigen::VectorXd>>& earlier) {
  if (!pose.generated) return robot.PoseQpos(pose.keyframe);
  PoseSpec spec = pose.spec;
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
