// whether the contact bodies stand on the floor at a pose: a contact body in the air makes a
// model and a controller of a constraint that does not hold (a run "falls" at its first step).
#ifndef HBAL_MODEL_FLOOR_CONTACT_H_
#define HBAL_MODEL_FLOOR_CONTACT_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// a sole's lowest point may stand this far above the floor: 5 mm, well above the sub-mm
// penetration of a keyframe or an ik pose and well below a lifted foot (5 cm in stepping.yaml)
constexpr double kSoleFloorTolerance = 0.005;

// the floor's height: the highest plane geom of the world body with its normal up, 0 if none
double FloorHeight(const mjModel* m);

// throws Error "contact body 'chest' is 1.181 m above the floor ..." when a contact body's sole
// (contact_surface.h) has its lowest point more than kSoleFloorTolerance above the floor at
// qpos; also the error of a body with no collision geom. d is scratch
void CheckContactsOnFloor(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                          const std::vector<int>& bodies);

}  // namespace hbal

#endif  // HBAL_MODEL_FLOOR_CONTACT_H_
