#include "model/equality_constraints.h"

#include "model/mujoco_compat.h"
#include "model/util/error.h"

namespace hbal {
namespace {

const char* TypeName(int type) {
  switch (type) {
    case mjEQ_CONNECT: return "connect";
    case mjEQ_WELD: return "weld";
    case mjEQ_JOINT: return "joint";
    case mjEQ_TENDON: return "tendon";
    default: return "distance";
  }
}

}  // namespace

void CheckEqualityConstraints(const mjModel* m, const std::string& robot_name) {
  for (int i = 0; i < m->neq; ++i) {
    if (!mjcompat::EqualityActive(m, i) || m->eq_type[i] == mjEQ_JOINT) continue;
    const char* name = mj_id2name(m, mjOBJ_EQUALITY, i);
    throw Error(robot_name + ": equality constraint " +
                (name ? "'" + std::string(name) + "'" : "number " + std::to_string(i)) +
                " is a " + TypeName(m->eq_type[i]) + " constraint; only joint couplings "
                "(<equality><joint .../>) are supported: remove it or make it active=\"false\"");
  }
}

int ActiveEqualityCount(const mjModel* m) {
  int count = 0;
  for (int i = 0; i < m->neq; ++i) count += mjcompat::EqualityActive(m, i);
  return count;
}

EqualityRows ComputeEqualityRows(const mjModel* m, const Eigen::VectorXd& qpos,
                                 const Eigen::VectorXd& qvel) {
  EqualityRows rows;
  const int count = ActiveEqualityCount(m);
  rows.J = Eigen::MatrixXd::Zero(count, m->nv);
  rows.Jdot_qvel = Eigen::VectorXd::Zero(count);
  int row = 0;
  for (int i = 0; i < m->neq; ++i) {
    if (!mjcompat::EqualityActive(m, i)) continue;
    if (m->eq_type[i] != mjEQ_JOINT) throw Error("dynamics: an unsupported equality constraint");
    const int joint1 = m->eq_obj1id[i], joint2 = m->eq_obj2id[i];
    rows.J(row, m->jnt_dofadr[joint1]) = 1;
    if (joint2 >= 0) {
      // f(x) = a₀ + a₁x + a₂x² + a₃x³ + a₄x⁴ with x = q₂ − q₂₀ (mujoco's polycoef)
      const mjtNum* a = m->eq_data + mjNEQDATA * i;
      const int adr = m->jnt_qposadr[joint2], dof = m->jnt_dofadr[joint2];
      const double x = qpos[adr] - m->qpos0[adr];
      const double slope = a[1] + x * (2 * a[2] + x * (3 * a[3] + x * 4 * a[4]));
      const double curvature = 2 * a[2] + x * (6 * a[3] + x * 12 * a[4]);
      rows.J(row, dof) -= slope;
      rows.Jdot_qvel[row] = -curvature * qvel[dof] * qvel[dof];
    }
    ++row;
  }
  return rows;
}

}  // namespace hbal
