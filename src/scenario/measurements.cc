#include "scenario/measurements.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "model/kinematics.h"
#include "model/robot.h"
#include "model/support_polygon.h"
#include "model/tip_bound.h"
#include "model/util/error.h"

namespace hbal {

FootForces MeasureFootForces(const mjModel* m, const mjData* d, const std::vector<int>& bodies) {
  FootForces out;
  out.fz.assign(bodies.size(), 0.0);
  std::vector<Eigen::Vector2d> moment(bodies.size(), Eigen::Vector2d::Zero());
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const int body1 = m->geom_bodyid[contact.geom1], body2 = m->geom_bodyid[contact.geom2];
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    // the force of geom1 on geom2, rotated from the contact frame to the world
    double world_z = 0;
    for (int axis = 0; axis < 3; ++axis) world_z += local[axis] * contact.frame[3 * axis + 2];
    for (size_t b = 0; b < bodies.size(); ++b) {
      double fz = 0;
      if (body2 == bodies[b] && body1 == 0) fz = world_z;
      if (body1 == bodies[b] && body2 == 0) fz = -world_z;
      out.fz[b] += fz;
      moment[b] += fz * Eigen::Vector2d(contact.pos[0], contact.pos[1]);
    }
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    out.cop.push_back(out.fz[b] > 1e-9 ? Eigen::Vector2d(moment[b] / out.fz[b])
                                       : Eigen::Vector2d::Constant(std::nan("")));
  }
  return out;
}

void RecordTorqueBounds(const mjModel* m, const ActuatorBounds& bounds, const Eigen::VectorXd& tau,
                        double time, double dt, std::vector<TorqueBoundEvent>* events) {
  for (int i = 0; i < tau.size() && i < bounds.upper.size(); ++i) {
    for (const bool upper : {true, false}) {
      const double bound = upper ? bounds.upper[i] : bounds.lower[i];
      if (!std::isfinite(bound)) continue;
      const double tolerance = 1e-6 * std::max(1.0, std::abs(bound));
      if (upper ? tau[i] < bound - tolerance : tau[i] > bound + tolerance) continue;
      const std::string actuator = ObjectName(m, mjOBJ_ACTUATOR, i, "actuator");
      auto it = std::find_if(events->begin(), events->end(), [&](const TorqueBoundEvent& e) {
        return e.actuator == actuator && e.upper == upper;
      });
      if (it == events->end()) {
        events->push_back({actuator, upper, bound, time, 0});
        it = events->end() - 1;
      }
      it->seconds += dt;
    }
  }
}

void RecordJointLimits(const mjModel* m, const mjData* d, double time, double dt,
                       std::vector<JointLimitEvent>* events) {
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_type[i] != mjCNSTR_LIMIT_JOINT) continue;
    const std::string joint = ObjectName(m, mjOBJ_JOINT, d->efc_id[i], "joint");
    auto it = std::find_if(events->begin(), events->end(),
                           [&](const JointLimitEvent& e) { return e.joint == joint; });
    if (it == events->end()) {
      events->push_back({joint, time, 0, 0});
      it = events->end() - 1;
    }
    it->seconds += dt;
    it->max_torque = std::max(it->max_torque, std::abs(d->efc_force[i]));
  }
}

void AppliedGeneralizedForce(const mjModel* m, mjData* d, Eigen::VectorXd* qfrc) {
  qfrc->setZero(m->nv);
  for (int b = 1; b < m->nbody; ++b) {
    const double* xfrc = d->xfrc_applied + 6 * b;
    if (xfrc[0] == 0 && xfrc[1] == 0 && xfrc[2] == 0 && xfrc[3] == 0 && xfrc[4] == 0 &&
        xfrc[5] == 0) {
      continue;
    }
    mj_applyFT(m, d, xfrc, xfrc + 3, d->xipos + 3 * b, b, qfrc->data());
  }
}

double RunawayTorque(const mjModel* m, const mjData* d) {
  const double g = Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm();
  return 10 * mj_getTotalmass(m) * g * std::abs(d->subtree_com[2]);
}

std::string FallReason(const mjModel* m, const mjData* d, const std::set<int>& feet,
                       int root_body, double minimum_height) {
  for (int i = 0; i < d->ncon; ++i) {
    const int body1 = m->geom_bodyid[d->contact[i].geom1];
    const int body2 = m->geom_bodyid[d->contact[i].geom2];
    if (body1 != 0 && body2 != 0) continue;
    const int body = body1 == 0 ? body2 : body1;
    if (!feet.count(body)) {
      return "body '" + ObjectName(m, mjOBJ_BODY, body, "body") + "' touched the floor";
    }
  }
  if (d->xpos[3 * root_body + 2] < minimum_height) {
    return "body '" + ObjectName(m, mjOBJ_BODY, root_body, "body") + "' dropped below " +
           std::to_string(minimum_height) + " m";
  }
  return "";
}

std::vector<PushArrow> ApplyPushes(const mjModel* m, mjData* d, const std::vector<PushSpec>& pushes,
                                   const std::vector<int>& push_bodies, double time) {
  std::vector<PushArrow> arrows;
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  for (size_t i = 0; i < pushes.size(); ++i) {
    const PushSpec& push = pushes[i];
    if (time < push.start - 1e-12 || time >= push.end - 1e-12) continue;
    const int b = push_bodies[i];
    Eigen::Map<const Eigen::Vector3d> com(d->xipos + 3 * b);
    Eigen::Vector3d point = com;
    if (push.at_point) {
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->xmat + 9 * b);
      point = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b) + rotation * push.point;
    }
    const Eigen::Vector3d torque = (point - com).cross(push.force);
    for (int axis = 0; axis < 3; ++axis) {
      d->xfrc_applied[6 * b + axis] += push.force[axis];
      d->xfrc_applied[6 * b + 3 + axis] += torque[axis];
    }
    arrows.push_back({point, push.force});
  }
  return arrows;
}

namespace {

CapturePoint CapturePointOn(const mjModel* m, mjData* d,
                            const std::vector<ContactSurface>& surfaces, double omega) {
  CapturePoint capture;
  // body 0's subtree is the whole robot
  capture.xi = Eigen::Map<const Eigen::Vector2d>(d->subtree_com) +
               ComVelocity(m, d).head<2>() / omega;
  capture.margin = SupportPolygon(surfaces).SignedMargin(capture.xi);
  return capture;
}

}  // namespace

CapturePoint MeasureCapturePoint(const mjModel* m, mjData* d,
                                 const std::vector<int>& contact_bodies, double omega) {
  return CapturePointOn(m, d, FindContactSurfaces(m, d, contact_bodies), omega);
}

CapturePoint MeasureCapturePoint(const mjModel* m, mjData* d,
                                 const std::vector<ContactSurface>& surfaces, double omega,
                                 std::vector<ContactSurface>* carried) {
  *carried = surfaces;
  UpdateContactSurfaces(m, d, carried);
  return CapturePointOn(m, d, *carried, omega);
}

std::vector<PushBound> PushBounds(const Robot& robot, const Eigen::VectorXd& initial,
                                  const std::vector<int>& contact_bodies,
                                  const std::vector<PushSpec>& pushes,
                                  const std::vector<int>& push_bodies, const std::string& file) {
  const mjModel* m = robot.model();
  MjDataPtr scratch = robot.MakeData();
  SupportMargins margins = ComputeSupportMargins(m, scratch.get(), initial, contact_bodies);
  std::vector<PushBound> bounds;
  for (size_t i = 0; i < pushes.size(); ++i) {
    const PushSpec& push = pushes[i];
    PushBound bound;
    bound.body = push.body;
    Eigen::Vector2d horizontal = push.force.head<2>();
    bound.force = horizontal.norm();
    // past 1e154 N the squared norm overflows (issue 34: 1e308 N gave "the centre of mass is on
    // the support polygon's edge"): the size by hypot, the direction scaled to its largest part
    if (std::isinf(bound.force) && horizontal.allFinite()) {
      bound.force = std::hypot(horizontal.x(), horizontal.y());
      horizontal /= horizontal.cwiseAbs().maxCoeff();
    }
    if (bound.force > 0 && margins.inside) {
      std::optional<Eigen::Vector3d> point;
      if (push.at_point) point = push.point;
      try {
        TipBound tip = ComputeTipBound(m, scratch.get(), initial, contact_bodies,
                                       push_bodies[i], point, horizontal, push.end - push.start);
        bound.bound_force = tip.force;
        bound.bound_impulse = tip.impulse;
      } catch (const Error& e) {
        throw Error(file + ":" + std::to_string(push.line) + ": the push's ankle bound: " +
                    e.what());
      }
    }
    bounds.push_back(bound);
  }
  return bounds;
}

}  // namespace hbal
