#include "model/design/robot_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "model/robot.h"
#include "model/util/error.h"

namespace hbal {
namespace {

std::vector<int> SoleGeoms(const Robot& robot) {
  return {mj_name2id(robot.model(), mjOBJ_GEOM, "left_foot_sole"),
          mj_name2id(robot.model(), mjOBJ_GEOM, "right_foot_sole")};
}

// the keyframe's qpos with both hip pitches at `hip_pitch` and the soles kept flat
Eigen::VectorXd LegPose(const Robot& robot, double hip_pitch, double knee) {
  Eigen::VectorXd qpos = robot.PoseQpos("upright");
  for (const char* side : {"left", "right"}) {
    auto set = [&](const std::string& joint, double value) {
      const int id = mj_name2id(robot.model(), mjOBJ_JOINT, (side + ("_" + joint)).c_str());
      qpos[robot.model()->jnt_qposadr[id]] = value;
    };
    set("hip_pitch", hip_pitch);
    set("knee", knee);
    set("ankle_pitch", -(hip_pitch + knee));
  }
  return qpos;
}

// whole-body com x minus the sole centres' mid-point x, and that mid-point
struct ComOffset {
  double offset;
  double midpoint_x;
};
ComOffset ComOverSoles(Robot& robot, const Eigen::VectorXd& qpos) {
  mjData* d = robot.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, robot.nq()) = qpos;
  mj_kinematics(robot.model(), d);
  mj_comPos(robot.model(), d);
  double mid = 0;
  for (int geom : SoleGeoms(robot)) mid += d->geom_xpos[3 * geom] / 2;
  return {d->subtree_com[0] - mid, mid};
}

// bisection on the hip pitch for the com over the soles' mid-point, rounded to 1e-4 rad
double FindHipPitch(Robot& robot, double knee) {
  double low = -1.5, high = 0.5;  // hip flexion moves the com back over the bent knees
  double f_low = ComOverSoles(robot, LegPose(robot, low, knee)).offset;
  const double f_high = ComOverSoles(robot, LegPose(robot, high, knee)).offset;
  if (f_low * f_high > 0) {
    throw Error("robot design: no hip pitch in [-1.5, 0.5] puts the com over the soles");
  }
  while (high - low > 1e-12) {
    const double mid = (low + high) / 2;
    const double f = ComOverSoles(robot, LegPose(robot, mid, knee)).offset;
    if ((f < 0) == (f_low < 0)) {
      low = mid;
      f_low = f;
    } else {
      high = mid;
    }
  }
  return Round((low + high) / 2, 4);
}

}  // namespace

double FindSoftContactHeight(const mjModel* m, mjData* d, const std::vector<int>& soles,
                             double* qpos) {
  // the height at which the lowest sole face touches z = 0, to 1e-6 m
  qpos[2] = 0;
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  double lowest = std::numeric_limits<double>::infinity();
  for (int geom : soles) {
    // a flat box: its bottom face is half its height below its centre
    lowest = std::min(lowest, d->geom_xpos[3 * geom + 2] - m->geom_size[3 * geom + 2]);
  }
  const double touch_micrometres = std::round(-lowest * 1e6);
  double best_z = 0, best_force = std::numeric_limits<double>::infinity();
  for (int i = -1000; i <= 1000; ++i) {
    const double z = (touch_micrometres + i) / 1e6;
    qpos[2] = z;
    mju_copy(d->qpos, qpos, m->nq);
    mju_zero(d->qvel, m->nv);
    mju_zero(d->qacc, m->nv);
    mj_inverse(m, d);
    const double force = std::abs(d->qfrc_inverse[2]);
    if (force < best_force) {
      best_force = force;
      best_z = z;
    }
  }
  qpos[2] = best_z;
  mju_copy(d->qpos, qpos, m->nq);
  mj_inverse(m, d);
  return d->qfrc_inverse[2];
}

GeneratedRobot GenerateHumanoid(const HumanoidDesign& design, const std::string& comment) {
  ValidateDesign(design);
  GeneratedRobot out;
  // a first model with a placeholder keyframe: its kinematics find the real one
  Robot draft = Robot::FromXml(HumanoidMjcf(design, out.pose, comment), "robot design");
  out.pose.hip_pitch = FindHipPitch(draft, design.knee_bend);
  Eigen::VectorXd qpos = LegPose(draft, out.pose.hip_pitch, design.knee_bend);
  out.pose.base_x = Round(-ComOverSoles(draft, qpos).midpoint_x, 4);
  qpos[0] = out.pose.base_x;
  out.residual_fz = FindSoftContactHeight(draft.model(), draft.data(), SoleGeoms(draft),
                                          qpos.data());
  out.pose.base_z = qpos[2];
  out.xml = HumanoidMjcf(design, out.pose, comment);
  return out;
}

}  // namespace hbal
