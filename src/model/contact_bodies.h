// the contact bodies of a model whose feet are not named (a scenario without contacts:, hbal
// info and derive without --contacts): per leg, the lowest body with collision geometry.
#ifndef HBAL_MODEL_CONTACT_BODIES_H_
#define HBAL_MODEL_CONTACT_BODIES_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/robot.h"

namespace hbal {

// a body is a foot when its collision geoms' lowest point is within this of the robot's lowest
// (a sole tilted 3° over 0.3 m; a shin or a knee is a leg's length above)
constexpr double kFootBand = 0.03;  // m

struct FoundContacts {
  std::vector<int> bodies;  // left (+y) first
  std::string how;          // how they were chosen, for printing
};

// at qpos (d is scratch: its state is overwritten): the bodies whose collision geoms (contype
// or conaffinity non-zero, sole points as contact_surface.h finds them) reach within kFootBand
// of the lowest point of all, less each one below another of them in the tree (a toe under
// its foot), left first. throws Error naming `path`, the candidates and how to name the feet
// (--contacts, contacts:) unless exactly two are found
FoundContacts FindContactBodies(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                const std::string& path);

// `names` when there are any, else the model's feet at qpos0 by name, what found them in *how
// (left empty for names given)
std::vector<std::string> NamedOrFoundContacts(Robot& robot, const std::vector<std::string>& names,
                                              std::string* how);

}  // namespace hbal

#endif  // HBAL_MODEL_CONTACT_BODIES_H_
