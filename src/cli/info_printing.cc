#include "cli/info_printing.h"

#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "model/actuators.h"
#include "model/constrained_dynamics.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/holding_torque.h"
#include "model/pose/robot_roles.h"
#include "model/support_polygon.h"
#include "model/tip_bound.h"
#include "model/util/error.h"
#include "model/util/output_file.h"

namespace hbal {
namespace {

// how far the pose is from tipping over its soles, and (with a push body) the ankle-strategy
// bound on a push there
void PrintMargins(const InfoOptions& options, Robot& robot, const Eigen::VectorXd& qpos,
                  const std::vector<int>& bodies) {
  const mjModel* m = robot.model();
  SupportMargins margins = ComputeSupportMargins(m, robot.data(), qpos, bodies);
  std::printf("com %.4f %.4f %.4f\n", margins.com.x(), margins.com.y(), margins.com.z());
  std::printf("com_height %.4f\n", margins.com_height);
  if (!margins.inside) {
    if (!options.push_body.empty()) {
      throw Error("info: no tip bound for --push " + options.push_body + ": the com is outside " +
                  "the support polygon of " + robot.BodyName(bodies[0]) +
                  (bodies.size() > 1 ? " and the others" : ""));
    }
    std::printf("support_margin none (the com is outside the support polygon)\n");
    return;
  }
  std::printf("support_margin forward %.4f backward %.4f left %.4f right %.4f\n",
              margins.forward, margins.backward, margins.left, margins.right);
  std::printf("lipm_omega %.3f\n", margins.lipm_omega);
  // the linear inverted pendulum's capture bound on a com velocity change: v ≤ ω d
  double capture = robot.TotalMass() * margins.lipm_omega;
  std::printf("lipm_impulse forward %.2f backward %.2f left %.2f right %.2f\n",
              capture * margins.forward, capture * margins.backward, capture * margins.left,
              capture * margins.right);
  if (options.push_body.empty()) return;
  std::optional<Eigen::Vector3d> point;
  if (!options.push_point.empty()) {
    point = Eigen::Vector3d(options.push_point[0], options.push_point[1], options.push_point[2]);
  }
  Eigen::Vector2d direction(options.push_direction[0], options.push_direction[1]);
  TipBound bound = ComputeTipBound(m, robot.data(), qpos, bodies, robot.BodyId(options.push_body),
                                   point, direction, options.push_duration);
  std::printf("tip_bound %s impulse %.2f force %.1f duration %.3f\n", options.push_body.c_str(),
              bound.impulse, bound.force, options.push_duration);
  std::printf("tip_pivot edge_distance %.4f lever %.4f inertia %.3f barrier %.3f\n",
              bound.edge_distance, bound.lever, bound.inertia, bound.barrier);
}

// how many actuators of each kind (model/actuators.h), the force-limited ones, the servos made
// motors by --actuators torque
void PrintActuators(const mjModel* m, const std::vector<std::string>& motors_made) {
  int kinds[4] = {0, 0, 0, 0};
  for (int i = 0; i < m->nu; ++i) ++kinds[static_cast<int>(KindOf(m, i))];
  std::printf("actuators %d motors, %d position servos, %d velocity servos, %d other; "
              "force-limited %d\n",
              kinds[0], kinds[1], kinds[2], kinds[3], ReadActuatorBounds(m).Count());
  if (!motors_made.empty()) {
    std::printf("servos made motors %zu (--actuators torque)\n", motors_made.size());
  }
}

}  // namespace

void PrintRoles(Robot& robot, const std::vector<int>& legs, const PoseOptions& pose) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  bool free_joint = false;
  for (int j = 0; j < m->njnt; ++j) free_joint |= m->jnt_type[j] == mjJNT_FREE;
  if (!free_joint && legs.empty()) {
    std::printf("base none (no free joint: a fixed-base model)\n");
    return;
  }
  mju_copy(d->qpos, m->qpos0, m->nq);
  mj_kinematics(m, d);
  RoleNames names{pose.torso, pose.knees};
  const RobotRoles roles = FindRobotRoles(m, d, legs, names, robot.path(), false);
  std::printf("base %s\n", robot.BodyName(roles.base).c_str());
  std::printf("torso %s%s\n", robot.BodyName(roles.torso).c_str(),
              pose.torso.empty() ? "" : " (--torso)");
  if (legs.empty()) return;
  // the knees matter only to --knee-bend: a robot without them is still described
  RobotRoles legged;
  try {
    legged = FindRobotRoles(m, d, legs, names, robot.path(), true);
  } catch (const Error& e) {
    std::printf("knees none (%s)\n", e.what());
    return;
  }
  std::printf("knees");
  for (size_t i = 0; i < legged.knees.size(); ++i) {
    std::printf(" %s(%+g)", ObjectName(m, mjOBJ_JOINT, legged.knees[i], "joint").c_str(),
                legged.knee_signs[i]);
  }
  std::printf("%s\n", pose.knees.empty() ? "" : " (--knees)");
}

void PrintModel(const InfoOptions& options, const LoadedRobot& loaded) {
  const Robot& robot = loaded.robot;
  const mjModel* m = robot.model();
  std::printf("mjcf %s\n", options.mjcf.c_str());
  std::printf("mujoco %s\n", mj_versionString());
  std::printf("nq %d\nnv %d\nnu %d\n", m->nq, m->nv, m->nu);
  std::printf("mass %.3f\n", robot.TotalMass());
  std::printf("bodies %d:", m->nbody - 1);
  for (const std::string& name : robot.BodyNames()) std::printf(" %s", name.c_str());
  std::printf("\n");
  std::printf("keyframes:");
  for (const std::string& name : robot.KeyframeNames()) std::printf(" %s", name.c_str());
  std::printf("\n");
  std::printf("floor %s\n", loaded.floor_added
                                 ? "added (the model has none; --floor none to refuse)"
                                 : HasFloor(m) ? "the model's" : "none");
  std::printf("equality_constraints %d active\n", ActiveEqualityCount(m));
  PrintActuators(m, loaded.motors_made);
}

void PrintPose(const InfoOptions& options, Robot& robot, const std::vector<int>& bodies,
               const std::vector<std::string>& contacts) {
  const mjModel* m = robot.model();
  Eigen::VectorXd qpos = ResolvePoseOptions(robot, options.pose, contacts);
  std::printf("pose %s\n", PoseLabel(options.pose).c_str());
  if (!options.save_pose.empty()) {
    nlohmann::json array = nlohmann::json::array();
    for (int i = 0; i < qpos.size(); ++i) array.push_back(qpos[i]);
    WriteFileAtomically(options.save_pose, array.dump() + "\n");
    std::printf("pose_saved %s\n", options.save_pose.c_str());
  }
  CheckPoseContacts(robot, qpos, bodies, options.pose);
  ConstrainedDynamics dyn = ComputeConstrainedDynamics(
      m, robot.data(), qpos, Eigen::VectorXd::Zero(m->nv), bodies, DynamicsTerms::kPhiOnly);
  std::string names;
  for (const std::string& name : contacts) names += (names.empty() ? "" : ",") + name;
  std::printf("contacts %s\n", names.c_str());
  // legs without an ankle roll: two flat feet's rows depend on each other (Φ from the others)
  const int rows = static_cast<int>(dyn.Jc.rows());
  std::printf("constraints %d, independent %d\n", rows,
              rows - static_cast<int>(dyn.dependent_rows.size()));
  std::printf("rank %d\n", SymmetricRank(dyn.Phi));
  ContactTorque hold = ComputeHoldingTorque(m, robot.data(), qpos, bodies);
  std::printf("tau0_norm %.4f\n", hold.tau.norm());
  std::printf("tau0_residual %.3g\n", hold.acceleration_residual);
  std::printf("tau0_min_corner_fz %.3f\n", hold.min_normal_force);
  std::printf("tau0_floor_can_hold %s\n", hold.FloorCanHold() ? "yes" : "no");
  PrintMargins(options, robot, qpos, bodies);
}

}  // namespace hbal
