#include "model/sole.h"

#include <string>

#include "model/error.h"

namespace hbal {

Sole FindSole(const mjModel* m, const mjData* d, int body) {
  int geom = -1;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_type[g] == mjGEOM_BOX) {
      geom = g;
      break;
    }
  }
  if (geom < 0) {
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    throw Error(std::string("contact body '") + (name ? name : "?") +
                "' has no box geom to define its sole");
  }
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * geom);
  Eigen::Map<const Eigen::Vector3d> pos(d->geom_xpos + 3 * geom);
  Eigen::Map<const Eigen::Vector3d> half(m->geom_size + 3 * geom);

  // the face whose outward normal points most downwards
  int axis = 0;
  double sign = 1;
  double lowest = 2;
  for (int i = 0; i < 3; ++i) {
    for (double s : {-1.0, 1.0}) {
      double z = s * rot(2, i);
      if (z < lowest) {
        lowest = z;
        axis = i;
        sign = s;
      }
    }
  }
  int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Sole sole;
  sole.body = body;
  sole.geom = geom;
  sole.normal = sign * rot.col(axis);
  sole.center = pos + half[axis] * sole.normal;
  const double signs[kSoleCorners][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (int c = 0; c < kSoleCorners; ++c) {
    sole.corners[c] = sole.center + signs[c][0] * half[a] * rot.col(a) +
                      signs[c][1] * half[b] * rot.col(b);
  }
  return sole;
}

Eigen::MatrixXd CornerJacobian(const mjModel* m, const mjData* d, const std::vector<Sole>& soles) {
  const int nv = m->nv;
  Eigen::MatrixXd jac(3 * kSoleCorners * soles.size(), nv);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv);
  int row = 0;
  for (const Sole& sole : soles) {
    for (const Eigen::Vector3d& corner : sole.corners) {
      mj_jac(m, d, jacp.data(), nullptr, corner.data(), sole.body);
      jac.middleRows(row, 3) = jacp;
      row += 3;
    }
  }
  return jac;
}

}  // namespace hbal
