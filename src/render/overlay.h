// what is drawn over the model: push arrows, contact forces, a line of text.
#ifndef HBAL_RENDER_OVERLAY_H_
#define HBAL_RENDER_OVERLAY_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hbal {

// an arrow between two points of the world frame
struct Arrow {
  Eigen::Vector3d from;
  Eigen::Vector3d to;
};

struct Overlay {
  std::vector<Arrow> pushes;   // red arrows, the head at `to` (e.g. the pushed point)
  bool contact_forces = true;  // white lines along each contact force
  // length of a contact-force line, m per N: 2 mm/N makes the 20-70 N of one sole corner
  // stick out of the 5 cm tall shoe it starts inside
  double force_scale = 0.002;
  std::string text;  // top-left text, e.g. "t = 0.40 s"; empty for none
};

}  // namespace hbal

#endif  // HBAL_RENDER_OVERLAY_H_
