#include "model/contact_bodies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/contact_surface.h"
#include "model/kinematics.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "model/util/names.h"

namespace hbal {
namespace {

bool Below(const mjModel* m, int body, int ancestor) {
  for (int b = m->body_parentid[body]; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return false;
}

std::string Names(const mjModel* m, const std::vector<int>& bodies) {
  std::vector<std::string> names;
  for (int body : bodies) names.push_back(ObjectName(m, mjOBJ_BODY, body, "body"));
  return names.empty() ? "none" : JoinNames(names);
}

}  // namespace

FoundContacts FindContactBodies(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                                const std::string& path) {
  SetKinematics(m, d, qpos);
  // each robot body's lowest sole point (the world's own geoms, a floor, are not the robot's)
  std::vector<double> lowest(m->nbody, std::numeric_limits<double>::infinity());
  double bottom = std::numeric_limits<double>::infinity();
  for (int body = 1; body < m->nbody; ++body) {
    for (const Eigen::Vector3d& p : SoleCandidatePoints(m, d, body)) {
      lowest[body] = std::min(lowest[body], p.z());
    }
    bottom = std::min(bottom, lowest[body]);
  }
  std::vector<int> candidates;
  for (int body = 1; body < m->nbody; ++body) {
    if (lowest[body] <= bottom + kFootBand) candidates.push_back(body);
  }
  std::vector<int> feet;
  for (int body : candidates) {
    const bool under = std::any_of(candidates.begin(), candidates.end(),
                                   [&](int other) { return Below(m, body, other); });
    if (!under) feet.push_back(body);
  }
  char band[64];
  std::snprintf(band, sizeof(band), "%.0f cm", kFootBand * 100);
  if (feet.size() != 2) {
    throw Error(path + ": cannot tell the feet: " + std::to_string(feet.size()) +
                " bodies reach within " + band + " of the robot's lowest point (" +
                Names(m, feet) + "); name the contact bodies with --contacts A,B (a scenario: "
                "contacts: [A, B])");
  }
  std::sort(feet.begin(), feet.end(),
            [&](int a, int b) { return d->xpos[3 * a + 1] > d->xpos[3 * b + 1]; });
  return {feet, std::string("the lowest body with collision geoms of each leg (within ") + band +
                    " of the robot's lowest point)"};
}

std::vector<std::string> NamedOrFoundContacts(Robot& robot, const std::vector<std::string>& names,
                                              std::string* how) {
  how->clear();
  if (!names.empty()) return names;
  const mjModel* m = robot.model();
  const FoundContacts found = FindContactBodies(
      m, robot.data(), Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq), robot.path());
  std::vector<std::string> feet;
  for (int body : found.bodies) feet.push_back(robot.BodyName(body));
  *how = found.how;
  return feet;
}

}  // namespace hbal
