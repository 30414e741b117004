// the torque optimisation on soles of 3, 4 and 6 points (tests/robots/mesh_feet.xml: sites, and
// its hexagonal mesh feet): the friction pyramid rows, f_z ≥ 0 and W_c of every point, and the
// solution's centre of pressure inside each sole's polygon.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/torque_optimization.h"
#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/robot.h"
#include "qp/qp_backends.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector2d;
using Eigen::VectorXd;

class SoleShapesQpTest : public ::testing::Test {
 protected:
  SoleShapesQpTest() : robot_(Robot::Load(testing::RepoPath("tests/robots/mesh_feet.xml"))) {
    DeriveOptions options;
    options.contacts = {"left_foot", "right_foot"};
    options.order = 2;
    model_ = DeriveReducedModel(robot_, robot_.PoseQpos("stand"), options);
    feet_ = robot_.BodyIds(options.contacts);
  }

  // a foot's sole: its mesh (6 points) or the named sites of the foot
  ContactSurface Sole(int foot, const std::vector<std::string>& sites) {
    mjData* d = robot_.data();
    mju_copy(d->qpos, model_.qpos0.data(), robot_.nq());
    mj_kinematics(robot_.model(), d);
    ContactSurfaceOptions options;
    const std::string side = foot == feet_[0] ? "left" : "right";
    for (const std::string& site : sites) {
      options.sites.push_back(mj_name2id(robot_.model(), mjOBJ_SITE, (side + "_" + site).c_str()));
    }
    return FindContactSurface(robot_.model(), d, foot, options);
  }

  // the terms at the nominal pose, at rest, with u* and θ̈* = 0
  TorqueProblemTerms Terms(const std::vector<ContactSurface>& soles, const VectorXd& w_c,
                           const VectorXd& u_star) {
    mjData* d = robot_.data();
    dynamics_ = ComputeConstrainedDynamics(robot_.model(), d, model_.qpos0,
                                           VectorXd::Zero(robot_.nv()), feet_);
    std::vector<ContactSurface> moved = soles;
    UpdateContactSurfaces(robot_.model(), d, &moved);
    return {&dynamics_, ContactPointJacobian(robot_.model(), d, moved), u_star,
            VectorXd::Zero(robot_.nv()), w_c, ContactPointCounts(moved)};
  }

  Robot robot_;
  ReducedModel model_;
  std::vector<int> feet_;
  ConstrainedDynamics dynamics_;
};

// true when p is inside (or on, to 1e-9 m) the convex polygon of the points, ccw
bool InsidePolygon(const std::vector<Eigen::Vector3d>& points, const Vector2d& p) {
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i) {
    const Vector2d a = points[i].head<2>(), b = points[(i + 1) % n].head<2>();
    const Vector2d edge = b - a, to = p - a;
    if ((edge.x() * to.y() - edge.y() * to.x()) / edge.norm() < -1e-9) return false;
  }
  return true;
}

TEST_F(SoleShapesQpTest, EveryPointHasItsPyramidItsBoundAndItsFootsWeight) {
  // left foot 3 sites, right foot 6 mesh points, then 4 sites against the mesh: W_c differs per
  // foot so that a wrong point-to-foot map shows
  const std::vector<std::vector<std::string>> left_sites = {
      {"toe", "heel_left", "heel_right"}, {"front_left", "heel_left", "heel_right", "front_right"}};
  for (const std::vector<std::string>& sites : left_sites) {
    SCOPED_TRACE(sites.size());
    const std::vector<ContactSurface> soles = {Sole(feet_[0], sites), Sole(feet_[1], {})};
    ASSERT_EQ(soles[0].size(), static_cast<int>(sites.size()));
    ASSERT_EQ(soles[1].size(), 6);
    const int points = soles[0].size() + 6;
    const VectorXd w_c = Eigen::Vector2d(1e-3, 5e-3);
    TorqueWeights weights;
    weights.friction = 0.7;
    TorqueOptimizer optimizer(model_.input_map, model_.tau0, weights, MakeQpSolver("active_set"));
    const TorqueProblemTerms terms = Terms(soles, w_c, VectorXd::Zero(model_.k));
    const QuadraticProgram qp = optimizer.Formulate(terms);
    const int n = robot_.nv(), nu = robot_.nu(), f_at = n + nu;
    ASSERT_EQ(qp.variables(), n + nu + 3 * points);
    // 4 rows per point: μf_z ∓ f_x ≥ 0, μf_z ∓ f_y ≥ 0 on that point's columns and no other
    ASSERT_EQ(qp.A_in.rows(), 4 * points);
    for (int c = 0; c < points; ++c) {
      for (int r = 0; r < 4; ++r) {
        const auto row = qp.A_in.row(4 * c + r);
        EXPECT_DOUBLE_EQ(row.cwiseAbs().sum(), 1 + 0.7) << "point " << c << " row " << r;
        EXPECT_EQ(row[f_at + 3 * c + 2], 0.7);
        EXPECT_EQ(std::abs(row[f_at + 3 * c + r / 2]), 1.0);
        EXPECT_EQ(row[f_at + 3 * c + r / 2], r % 2 == 0 ? -1.0 : 1.0);
      }
      EXPECT_EQ(qp.lower[f_at + 3 * c + 2], 0.0);  // f_z ≥ 0
      EXPECT_EQ(qp.lower[f_at + 3 * c], -INFINITY);
      // W_c of the point's foot
      const double w = c < soles[0].size() ? 1e-3 : 5e-3;
      for (int i = 0; i < 3; ++i) EXPECT_EQ(qp.H(f_at + 3 * c + i, f_at + 3 * c + i), w);
    }
    EXPECT_EQ(qp.b_in.size(), 4 * points);
    EXPECT_EQ(qp.b_in.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST_F(SoleShapesQpTest, TheCentreOfPressureStaysInsideEachSoleOfAnyShape) {
  // a lean demand far beyond the soles (u* = 300 in the first mode, the whole-body lean): the
  // floor clips it, some point unloads, and each foot's cop is still inside its polygon
  for (int shape : {3, 4, 6}) {
    SCOPED_TRACE(shape);
    std::vector<std::string> sites;
    if (shape == 3) sites = {"toe", "heel_left", "heel_right"};
    if (shape == 4) sites = {"front_left", "heel_left", "heel_right", "front_right"};
    const std::vector<ContactSurface> soles = {Sole(feet_[0], sites), Sole(feet_[1], sites)};
    for (const ContactSurface& sole : soles) ASSERT_EQ(sole.size(), shape);
    for (double demand : {0.0, 300.0, -300.0}) {
      SCOPED_TRACE(demand);
      TorqueOptimizer optimizer(model_.input_map, model_.tau0, TorqueWeights{},
                                MakeQpSolver("active_set"));
      VectorXd u_star = VectorXd::Zero(model_.k);
      u_star[0] = demand;
      const TorqueProblemTerms terms = Terms(soles, Eigen::Vector2d(1e-3, 1e-3), u_star);
      const TorqueSolution s = optimizer.Solve(terms);
      ASSERT_EQ(s.status, QpStatus::kSolved);
      ASSERT_EQ(s.corner_forces.size(), 3 * 2 * shape);
      // the equation of motion with these point forces holds (1e-6: forces of ~240 N a foot)
      const ConstrainedDynamics& dyn = dynamics_;
      const VectorXd eom = dyn.M * s.qacc + dyn.h - dyn.St * s.tau -
                           terms.corner_jacobian.transpose() * s.corner_forces;
      EXPECT_LT(eom.cwiseAbs().maxCoeff(), 1e-6);
      // at rest the floor carries the weight; every point inside its pyramid (μ = 1) by 1e-9 N
      const double weight = robot_.TotalMass() * 9.81;
      double fz_total = 0, lowest = INFINITY;
      for (int b = 0; b < 2; ++b) {
        double fz = 0;
        Vector2d moment = Vector2d::Zero();
        for (int c = 0; c < shape; ++c) {
          const Eigen::Vector3d f = s.corner_forces.segment<3>(3 * (shape * b + c));
          EXPECT_GE(f.z(), -1e-9);
          EXPECT_LE(std::abs(f.x()), f.z() + 1e-9);
          EXPECT_LE(std::abs(f.y()), f.z() + 1e-9);
          fz += f.z();
          lowest = std::min(lowest, f.z());
          moment += f.z() * soles[b].points[c].head<2>();
        }
        ASSERT_GT(fz, 1.0);
        EXPECT_TRUE(InsidePolygon(soles[b].points, moment / fz)) << (moment / fz).transpose();
        fz_total += fz;
      }
      if (demand == 0) {
        EXPECT_NEAR(fz_total, weight, 0.05 * weight);
      } else {
        // the large demands push the cop to an edge: some point carries nothing
        EXPECT_LT(lowest, 1e-6);
      }
    }
  }
}

}  // namespace
}  // namespace hbal
