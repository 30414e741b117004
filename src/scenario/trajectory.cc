#include "scenario/trajectory.h"

#include <algorithm>
#include <cmath>

namespace hbal {

int Trajectory::Column(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

// reduced quantities for k modes (NaN beyond a controller's own k), the base, the com, each
// foot's force, centre of pressure and position, the qp's expected force and centre of pressure,
// the pushes, the joint angles, torques
std::vector<std::string> TrajectoryColumns(const Robot& robot, int k,
                                           const std::vector<int>& foot_list) {
  const mjModel* m = robot.model();
  std::vector<std::string> columns = {"time", "controller"};
  for (const char* prefix : {"q", "qred", "qhat", "qdhat", "u", "ua"}) {
    for (int i = 1; i <= k; ++i) columns.push_back(prefix + std::to_string(i));
  }
  for (const char* column : {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy",
                             "base_qz", "com_x", "com_y", "com_z", "xi_x", "xi_y"}) {
    columns.push_back(column);
  }
  for (int body : foot_list) {
    for (const char* prefix : {"fz_", "copx_", "copy_", "x_", "y_", "z_", "qp_fz_", "qp_copx_",
                               "qp_copy_"}) {
      columns.push_back(prefix + robot.BodyName(body));
    }
  }
  for (const char* column : {"push_x", "push_y", "push_z", "qp_status"}) {
    columns.push_back(column);
  }
  for (int j : HingeJoints(m)) {
    columns.push_back("theta_" + ObjectName(m, mjOBJ_JOINT, j, "joint"));
  }
  for (int i = 0; i < m->nu; ++i) {
    columns.push_back("tau_" + ObjectName(m, mjOBJ_ACTUATOR, i, "actuator"));
  }
  return columns;
}

std::vector<double> TrajectoryRow(const mjData* d, int root_body, int k,
                                  const std::vector<int>& foot_list, const RowInputs& in) {
  const ControlStep& control = *in.control;
  std::vector<double> row;
  row.push_back(in.time);
  row.push_back(in.controller);
  AppendPadded(&row, control.y, k);
  AppendPadded(&row, in.q_reduced, k);
  const int own_k = control.y.size();
  AppendPadded(&row, control.x_hat.head(own_k), k);
  AppendPadded(&row, control.x_hat.tail(own_k), k);
  AppendPadded(&row, control.u_star, k);
  AppendPadded(&row, control.u_applied, k);
  row.insert(row.end(), d->xpos + 3 * root_body, d->xpos + 3 * root_body + 3);
  row.insert(row.end(), d->xquat + 4 * root_body, d->xquat + 4 * root_body + 4);
  row.insert(row.end(), d->subtree_com, d->subtree_com + 3);
  row.insert(row.end(), {in.capture_point.x(), in.capture_point.y()});
  const FootForces& forces = *in.forces;
  for (size_t b = 0; b < foot_list.size(); ++b) {
    row.insert(row.end(), {forces.fz[b], forces.cop[b].x(), forces.cop[b].y()});
    row.insert(row.end(), d->xpos + 3 * foot_list[b], d->xpos + 3 * foot_list[b] + 3);
    // what the qp expected of this foot, NaN if it is not a contact of the running controller
    const auto it = std::find(in.contacts->begin(), in.contacts->end(), foot_list[b]);
    const int c = static_cast<int>(it - in.contacts->begin());
    if (in.controlled && it != in.contacts->end() && c < control.expected_fz.size()) {
      row.insert(row.end(), {control.expected_fz[c], control.expected_cop(c, 0),
                             control.expected_cop(c, 1)});
    } else {
      row.insert(row.end(), 3, std::nan(""));
    }
  }
  row.insert(row.end(), in.push.data(), in.push.data() + 3);
  row.push_back(in.controlled ? static_cast<double>(control.status) : -1.0);  // -1: off
  row.insert(row.end(), in.theta->begin(), in.theta->end());
  row.insert(row.end(), control.tau.data(), control.tau.data() + control.tau.size());
  return row;
}

std::vector<int> HingeJoints(const mjModel* m) {
  std::vector<int> joints;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) joints.push_back(j);
  }
  return joints;
}

void AppendPadded(std::vector<double>* row, const Eigen::VectorXd& v, int k) {
  row->insert(row->end(), v.data(), v.data() + v.size());
  row->insert(row->end(), k - v.size(), std::nan(""));
}

}  // namespace hbal
