#include "model/support_polygon.h"

#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

ContactSurface SoleWithCorners(std::vector<Eigen::Vector3d> corners) {
  ContactSurface sole;
  sole.points = std::move(corners);
  return sole;
}

// a diamond (the unit square turned 45°) from one sole, and a square from another
TEST(SupportPolygonTest, RayExitMeetsTheEdgeItCrosses) {
  SupportPolygon diamond({SoleWithCorners({Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                           Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, -1, 0)})});
  ASSERT_EQ(diamond.vertices().size(), 4u);
  // from the centre along x: the vertex at 1; along the diagonal: the edge's midpoint at 1/√2
  EXPECT_NEAR(diamond.RayExit({0, 0}, {1, 0}).distance, 1, 1e-12);
  EXPECT_NEAR(diamond.RayExit({0, 0}, Eigen::Vector2d(1, 1).normalized()).distance,
              std::sqrt(0.5), 1e-12);
  // off centre: from (0.5, 0) along +y the edge x + y = 1 is 0.5 away
  EXPECT_NEAR(diamond.RayExit({0.5, 0}, {0, 1}).distance, 0.5, 1e-12);
  // from the centre every edge line is 1/√2 away; (0.6, 0.6) is 0.2/√2 past the edge x + y = 1
  EXPECT_NEAR(diamond.SignedMargin({0, 0}), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(diamond.SignedMargin({0.6, 0.6}), -0.2 * std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(diamond.Contains({0.4, 0.4}));
  EXPECT_FALSE(diamond.Contains({0.6, 0.6}));
}

TEST(SupportPolygonTest, HullOfTwoSolesSpansTheGapBetweenThem) {
  auto square = [](double x, double y) {
    return SoleWithCorners(
        {Eigen::Vector3d(x + 1, y + 1, 0.2), Eigen::Vector3d(x - 1, y + 1, 0.2),
         Eigen::Vector3d(x - 1, y - 1, 0.2), Eigen::Vector3d(x + 1, y - 1, 0.2)});
  };
  // the second sole 1 ahead of and 4 beside the first: a hexagon, not two squares
  SupportPolygon polygon({square(0, 0), square(1, 4)});
  EXPECT_EQ(polygon.vertices().size(), 6u);
  EXPECT_NEAR(polygon.floor_height(), 0.2, 1e-15);
  EXPECT_TRUE(polygon.Contains({0.5, 2}));  // between the soles
  // from (0, 2) along +x the edge from (1, -1) to (2, 3) is at x = 1.75
  EXPECT_NEAR(polygon.RayExit({0, 2}, {1, 0}).distance, 1.75, 1e-12);
}

TEST(SupportPolygonTest, HumanoidMarginsAreTheSoleExtentsAroundTheCom) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  Eigen::VectorXd upright = robot.PoseQpos("upright");
  std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  SupportMargins margins = ComputeSupportMargins(robot.model(), robot.data(), upright, feet);
  std::vector<ContactSurface> soles = SurfacesAt(robot.model(), robot.data(), upright, feet);
  // the feet are level and side by side, so the polygon is the corners' bounding box
  double x_max = -1e9, x_min = 1e9, y_max = -1e9, y_min = 1e9;
  for (const ContactSurface& sole : soles) {
    for (const Eigen::Vector3d& c : sole.points) {
      x_max = std::max(x_max, c.x()), x_min = std::min(x_min, c.x());
      y_max = std::max(y_max, c.y()), y_min = std::min(y_min, c.y());
    }
  }
  ASSERT_TRUE(margins.inside);
  // 1e-9 m: the soles are level to round-off in the keyframe
  EXPECT_NEAR(margins.forward, x_max - margins.com.x(), 1e-9);
  EXPECT_NEAR(margins.backward, margins.com.x() - x_min, 1e-9);
  EXPECT_NEAR(margins.left, y_max - margins.com.y(), 1e-9);
  EXPECT_NEAR(margins.right, margins.com.y() - y_min, 1e-9);
  EXPECT_NEAR(margins.com_height, margins.com.z() - soles[0].points[0].z(), 1e-9);
  EXPECT_NEAR(margins.lipm_omega, std::sqrt(9.81 / margins.com_height), 1e-12);
  // and the com is the whole robot's: mass-weighted body coms
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  const mjModel* m = robot.model();
  for (int b = 1; b < m->nbody; ++b) {
    com += m->body_mass[b] * Eigen::Map<const Eigen::Vector3d>(robot.data()->xipos + 3 * b);
  }
  EXPECT_LT((com / robot.TotalMass() - margins.com).norm(), 1e-12);
}

TEST(SupportPolygonTest, ComBesideTheOnlySoleIsOutside) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  SupportMargins margins = ComputeSupportMargins(robot.model(), robot.data(),
                                                 robot.PoseQpos("upright"),
                                                 robot.BodyIds({"left_foot"}));
  EXPECT_FALSE(margins.inside);
  EXPECT_EQ(margins.forward, 0);
  EXPECT_EQ(margins.left, 0);
}

}  // namespace
}  // namespace hbal
