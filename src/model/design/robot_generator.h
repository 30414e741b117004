// the project's humanoid for any design: its mjcf text with the upright keyframe found as robot
// a's was (com over the soles by bisection, then the height where soft contacts carry it).
#ifndef HBAL_MODEL_DESIGN_ROBOT_GENERATOR_H_
#define HBAL_MODEL_DESIGN_ROBOT_GENERATOR_H_

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "model/design/humanoid_design.h"

namespace hbal {

struct GeneratedRobot {
  std::string xml;        // the mjcf text
  UprightPose pose;       // its upright keyframe
  double residual_fz = 0; // N, the vertical force mj_inverse still needs at pose.base_z
};

// throws Error naming the parameter for a design that cannot be built
GeneratedRobot GenerateHumanoid(const HumanoidDesign& design, const std::string& comment);

// the height of the free base at which mujoco's soft contacts carry the robot in `qpos`:
// scans base z in 1e-6 m steps over ±1 mm around the height where the soles' lowest points
// touch z = 0 and keeps the smallest |vertical qfrc_inverse| (qvel = qacc = 0); sets qpos[2].
// `soles`: the geom ids of the flat box soles. returns that residual force, N
double FindSoftContactHeight(const mjModel* m, mjData* d, const std::vector<int>& soles,
                             double* qpos);

}  // namespace hbal

#endif  // HBAL_MODEL_DESIGN_ROBOT_GENERATOR_H_
