#include "model/pose/robot_roles.h"

#include <algorithm>
#include <cmath>

#include "model/util/error.h"

namespace hbal {
namespace {

// an axis within 30° of the world's y axis
constexpr double kLateralCosine = 0.8660254037844386;

const char* kNameHint =
    " (name it: robot: {torso: BODY} in a scenario, --torso on the command line)";
const char* kKneeHint =
    " (name them: robot: {knees: [JOINT, ...]} in a scenario, --knees on the command line)";

std::string BodyLabel(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? std::string("'") + name + "'" : "body " + std::to_string(body);
}

bool HoldsContact(const mjModel* m, int body, const std::vector<int>& contacts) {
  for (int contact : contacts) {
    for (int b = contact; b > 0; b = m->body_parentid[b]) {
      if (b == body) return true;
    }
  }
  return false;
}

int FindTorso(const mjModel* m, int base, const std::vector<int>& contacts) {
  int torso = base;
  for (int b = base + 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] != base || HoldsContact(m, b, contacts)) continue;
    if (m->body_mass[b] > m->body_mass[torso]) torso = b;
  }
  return torso;
}

// the lateral hinge nearest to the contact body on its chain from the base, or -1
int FindKnee(const mjModel* m, const mjData* d, int base, int contact) {
  for (int b = m->body_parentid[contact]; b > 0; b = m->body_parentid[b]) {
    for (int j = m->body_jntadr[b] + m->body_jntnum[b] - 1; j >= m->body_jntadr[b]; --j) {
      if (m->jnt_type[j] == mjJNT_HINGE && std::abs(d->xaxis[3 * j + 1]) >= kLateralCosine) {
        return j;
      }
    }
    if (b == base) break;
  }
  return -1;
}

// +1 or -1: toward the end of the range with more room from the pose (+1 when unlimited)
double BendSign(const mjModel* m, const mjData* d, int joint) {
  if (!m->jnt_limited[joint]) return 1;
  const double q = d->qpos[m->jnt_qposadr[joint]];
  return m->jnt_range[2 * joint + 1] - q >= q - m->jnt_range[2 * joint] ? 1 : -1;
}

}  // namespace

int BaseBody(const mjModel* m, const std::string& robot_name) {
  int base = -1;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_FREE) continue;
    if (base >= 0) throw Error(robot_name + ": has more than one free joint; a humanoid has one");
    base = m->jnt_bodyid[j];
  }
  if (base < 0) throw Error(robot_name + ": has no free joint; a standing robot needs one");
  return base;
}

RobotRoles FindRobotRoles(const mjModel* m, const mjData* d, const std::vector<int>& legs,
                          const RoleNames& names, const std::string& robot_name,
                          bool with_knees) {
  RobotRoles roles;
  roles.base = BaseBody(m, robot_name);
  if (names.torso.empty()) {
    roles.torso = FindTorso(m, roles.base, legs);
  } else {
    roles.torso = mj_name2id(m, mjOBJ_BODY, names.torso.c_str());
    if (roles.torso <= 0) {
      throw Error(robot_name + ": torso '" + names.torso + "' is not a body of the robot" +
                  kNameHint);
    }
  }
  if (!with_knees) return roles;
  if (names.knees.empty()) {
    for (int contact : legs) {
      const int knee = FindKnee(m, d, roles.base, contact);
      if (knee < 0) {
        throw Error(robot_name + ": no knee between " + BodyLabel(m, roles.base) + " and " +
                    BodyLabel(m, contact) + " (a hinge within 30° of the lateral axis)" +
                    kKneeHint);
      }
      if (std::find(roles.knees.begin(), roles.knees.end(), knee) == roles.knees.end()) {
        roles.knees.push_back(knee);
      }
    }
  } else {
    for (const std::string& name : names.knees) {
      const int knee = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (knee < 0 || m->jnt_type[knee] != mjJNT_HINGE) {
        throw Error(robot_name + ": knee '" + name + "' is not a hinge joint of the robot" +
                    kKneeHint);
      }
      roles.knees.push_back(knee);
    }
  }
  for (int knee : roles.knees) roles.knee_signs.push_back(BendSign(m, d, knee));
  return roles;
}

}  // namespace hbal
