// contact surfaces: robot a's box soles against the box soles as they always were computed,
// mujoco's capsule feet, a mesh foot, sites, the other shapes, the contact point jacobian
// against finite differences, and the errors.
#include "model/contact_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// the box sole as src/model/sole.cc computed it before contact surfaces (commit ede48e5): the
// first box geom's face whose normal points most down, its corners from (+a, +b) around
constexpr int kOldCorners = 4;
std::array<Vector3d, kOldCorners> OldSoleCorners(const mjModel* m, const mjData* d, int body) {
  int geom = -1;
  for (int g = 0; g < m->ngeom && geom < 0; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_type[g] == mjGEOM_BOX) geom = g;
  }
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * geom);
  Eigen::Map<const Vector3d> pos(d->geom_xpos + 3 * geom);
  Eigen::Map<const Vector3d> half(m->geom_size + 3 * geom);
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
  const Vector3d normal = sign * rot.col(axis);
  const Vector3d center = pos + half[axis] * normal;
  const double signs[kOldCorners][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  std::array<Vector3d, kOldCorners> corners;
  for (int c = 0; c < kOldCorners; ++c) {
    corners[c] = center + signs[c][0] * half[a] * rot.col(a) + signs[c][1] * half[b] * rot.col(b);
  }
  return corners;
}

// d's kinematics at qpos (and mj_comPos, which mj_jac reads)
void PoseAt(const mjModel* m, mjData* d, const VectorXd& qpos) {
  mju_copy(d->qpos, qpos.data(), m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

// whether `points` holds `expected` (to tolerance), in some order
bool SamePoints(std::vector<Vector3d> points, std::vector<Vector3d> expected, double tolerance) {
  if (points.size() != expected.size()) return false;
  for (const Vector3d& e : expected) {
    auto it = std::find_if(points.begin(), points.end(),
                           [&](const Vector3d& p) { return (p - e).norm() <= tolerance; });
    if (it == points.end()) return false;
    points.erase(it);
  }
  return true;
}

// the points turn left at every vertex seen from above (a convex polygon, counter-clockwise)
bool CounterClockwise(const std::vector<Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i) {
    const Vector2d a = points[i].head<2>(), b = points[(i + 1) % n].head<2>(),
                   c = points[(i + 2) % n].head<2>();
    const Vector2d u = b - a, v = c - b;
    if (u.x() * v.y() - u.y() * v.x() <= 0) return false;
  }
  return true;
}

class HumanoidSoleTest : public ::testing::Test {
 protected:
  HumanoidSoleTest() : robot_(Robot::Load(testing::HumanoidPath())), m_(robot_.model()) {
    feet_ = robot_.BodyIds({"left_foot", "right_foot"});
  }
  // the soles found at upright (d's kinematics left there), and a pose away from upright, so
  // that no jacobian entry vanishes by symmetry
  std::vector<ContactSurface> UprightSoles(mjData* d) {
    PoseAt(m_, d, robot_.PoseQpos("upright"));
    return FindContactSurfaces(m_, d, feet_);
  }
  VectorXd TiltedPose() {
    VectorXd qpos = robot_.PoseQpos("upright");
    for (int i = 7; i < m_->nq; ++i) qpos[i] += 0.05 * std::sin(3.0 * i);
    qpos[4] = 0.05;
    qpos.segment<4>(3).normalize();
    return qpos;
  }
  Robot robot_;
  const mjModel* m_;
  std::vector<int> feet_;
};

TEST_F(HumanoidSoleTest, BoxSolesAreTheOldCornersInTheOldOrder) {
  // found at upright, and at upright turned 0.4 rad about z (the feet yawed, still level): the
  // box's four bottom corners as they always were, in the same order, to round-off (1e-12 m;
  // the same arithmetic: measured bit for bit)
  VectorXd upright = robot_.PoseQpos("upright");
  VectorXd yawed = upright;
  yawed.segment<4>(3) << std::cos(0.2), 0, 0, std::sin(0.2);
  // then carried (as the controller does) to a pose with every joint moved, the feet tilted
  // ~0.1 rad: still the old corners, which took the face pointing most down wherever it was
  VectorXd moved = upright;
  for (int i = 7; i < m_->nq; ++i) moved[i] += 0.05 * std::sin(3.0 * i);
  mjData* d = robot_.data();
  for (const VectorXd& qpos : {upright, yawed}) {
    PoseAt(m_, d, qpos);
    std::vector<ContactSurface> soles = FindContactSurfaces(m_, d, feet_);
    for (int pose = 0; pose < 2; ++pose) {
      if (pose == 1) {
        PoseAt(m_, d, moved);
        UpdateContactSurfaces(m_, d, &soles);
      }
      for (size_t f = 0; f < feet_.size(); ++f) {
        const ContactSurface& sole = soles[f];
        const std::array<Vector3d, kOldCorners> old = OldSoleCorners(m_, d, feet_[f]);
        EXPECT_EQ(sole.body, feet_[f]);
        ASSERT_EQ(sole.size(), kOldCorners);
        for (int c = 0; c < kOldCorners; ++c) {
          EXPECT_LE((sole.points[c] - old[c]).norm(), 1e-12) << "pose " << pose << " corner " << c;
          EXPECT_EQ(sole.points[c], old[c]) << "pose " << pose << " corner " << c;
          EXPECT_EQ(mj_id2name(m_, mjOBJ_GEOM, sole.anchors[c].geom),
                    robot_.BodyName(feet_[f]) + "_sole");
        }
      }
    }
  }
}

TEST_F(HumanoidSoleTest, UprightSolesAreTheBoxesBottomFacesOnTheFloor) {
  mjData* d = robot_.data();
  PoseAt(m_, d, robot_.PoseQpos("upright"));
  const std::vector<ContactSurface> soles = FindContactSurfaces(m_, d, feet_);
  for (size_t f = 0; f < soles.size(); ++f) {
    const ContactSurface& sole = soles[f];
    SCOPED_TRACE(f);
    // class "sole": a box of half sizes 0.11 x 0.05 x 0.025: corners around a 0.22 x 0.10 m
    // rectangle, front left first, counter-clockwise, level (the keyframe's leg pitches sum to 0)
    ASSERT_EQ(sole.size(), 4);
    EXPECT_TRUE(CounterClockwise(sole.points));
    for (int c = 0; c < 4; ++c) {
      const double edge = (sole.points[(c + 1) % 4] - sole.points[c]).norm();
      EXPECT_NEAR(edge, c % 2 == 0 ? 0.22 : 0.10, 1e-12) << "edge " << c;
      EXPECT_NEAR(sole.points[c].z(), sole.Center().z(), 1e-12);
    }
    const Vector3d front_left = sole.points[0] - sole.Center();
    EXPECT_NEAR(front_left.x(), 0.11, 1e-12);
    EXPECT_NEAR(front_left.y(), 0.05, 1e-12);
    // within the contact's 1 mm penetration of z = 0 (the keyframe stands on the floor), under
    // the hips (±0.09 m)
    EXPECT_NEAR(sole.Center().z(), 0.0, 1e-3);
    EXPECT_NEAR(sole.Center().y(), f == 0 ? 0.09 : -0.09, 1e-12);
  }
}

TEST_F(HumanoidSoleTest, ATiltedFootStandsOnItsLowestEdgeAndACarriedSoleKeepsItsCorners) {
  // the base rolled 0.3 rad about x: the left sole's outer long edge (+y) rises 0.1 sin 0.3 =
  // 3 cm above its inner one, far beyond the 3.4 mm tolerance: found there, the sole is that
  // inner edge's two corners
  VectorXd upright = robot_.PoseQpos("upright");
  VectorXd rolled = upright;
  rolled.segment<4>(3) << std::cos(0.15), std::sin(0.15), 0, 0;
  mjData* d = robot_.data();
  PoseAt(m_, d, upright);
  ContactSurface carried = FindContactSurface(m_, d, feet_[0]);
  PoseAt(m_, d, rolled);
  const ContactSurface found = FindContactSurface(m_, d, feet_[0]);
  const std::array<Vector3d, 4> box = OldSoleCorners(m_, d, feet_[0]);
  ASSERT_EQ(found.size(), 2);
  // the corners (−a, −b) and (+a, −b): the face's −y edge, the lowest when rolled about +x
  EXPECT_TRUE(SamePoints(found.points, {box[2], box[3]}, 1e-12));
  // carried with the foot, the sole found at upright keeps its four corners
  carried.Update(m_, d);
  ASSERT_EQ(carried.size(), 4);
  for (int c = 0; c < 4; ++c) EXPECT_LE((carried.points[c] - box[c]).norm(), 1e-12);
}

TEST_F(HumanoidSoleTest, ContactPointJacobianIsTheDerivativeOfTheCarriedPoints) {
  mjData* d = robot_.data();
  const std::vector<ContactSurface> soles = UprightSoles(d);
  const VectorXd qpos = TiltedPose();
  auto points_at = [&](const VectorXd& q) {
    PoseAt(m_, d, q);
    std::vector<ContactSurface> moved = soles;
    UpdateContactSurfaces(m_, d, &moved);
    return moved;
  };
  const std::vector<ContactSurface> at = points_at(qpos);
  const Eigen::MatrixXd jac = ContactPointJacobian(m_, d, at);
  ASSERT_EQ(jac.rows(), 3 * CountContactPoints(at));
  ASSERT_EQ(jac.rows(), 2 * 4 * 3);
  ASSERT_EQ(jac.cols(), m_->nv);
  // central differences along each dof, through qpos ⊕ ±h e_i: the error is h² × the points'
  // curvature (~1 m) plus rounding 1e-16 / h: both ~1e-10 at h = 1e-5, against entries of up
  // to ~1 m/rad (measured worst 2e-11 m/rad). 1e-8 asked
  const double h = 1e-5;
  double worst = 0;
  for (int dof = 0; dof < m_->nv; ++dof) {
    VectorXd step = VectorXd::Zero(m_->nv);
    step[dof] = h;
    const std::vector<ContactSurface> plus = points_at(IntegratePose(m_, qpos, step));
    const std::vector<ContactSurface> minus = points_at(IntegratePose(m_, qpos, -step));
    int row = 0;
    for (size_t s = 0; s < at.size(); ++s) {
      for (int c = 0; c < at[s].size(); ++c, row += 3) {
        const Vector3d numeric = (plus[s].points[c] - minus[s].points[c]) / (2 * h);
        const Vector3d analytic = jac.block<3, 1>(row, dof);
        worst = std::max(worst, (numeric - analytic).norm());
        EXPECT_LE((numeric - analytic).norm(), 1e-8) << "dof " << dof << " point " << c;
      }
    }
  }
  EXPECT_GT(worst, 0.0);  // the differences are real numbers, not copies
  // and not trivially zero: a hip pitch moves the foot ~0.8 m/rad
  EXPECT_GT(jac.col(m_->jnt_dofadr[mj_name2id(m_, mjOBJ_JOINT, "left_hip_pitch")]).norm(), 0.5);
}

// from the bodies' jacobians (J_v − [p − x_b]× J_ω, what the controller uses every tick) the
// same as mj_jac's, point by point, at a pose away from upright: 1e-12 m/rad, rounding of
// entries up to ~1 m/rad; a surface whose body is not its block's is taken through mj_jac
TEST_F(HumanoidSoleTest, ContactPointJacobianFromTheBodiesJacobiansIsMujocos) {
  mjData* d = robot_.data();
  std::vector<ContactSurface> soles = UprightSoles(d);
  PoseAt(m_, d, TiltedPose());
  UpdateContactSurfaces(m_, d, &soles);
  const Eigen::MatrixXd expected = ContactPointJacobian(m_, d, soles);
  const Eigen::MatrixXd bodies = ContactJacobian(m_, d, feet_);
  EXPECT_LT((ContactPointJacobian(m_, d, soles, feet_, bodies) - expected).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 0.5);
  // the blocks in the other order: neither surface is its block's body, both through mj_jac
  const std::vector<int> swapped = {feet_[1], feet_[0]};
  EXPECT_EQ(ContactPointJacobian(m_, d, soles, swapped, ContactJacobian(m_, d, swapped)),
            expected);
}

TEST(ContactSurfaceTest, MujocoHumanoidsCapsuleFeetGiveTheirBottomSegmentEnds) {
  // /usr/share/mujoco/model/humanoid/humanoid.xml (libmujoco-samples): two capsules per foot
  // (radius 0.027, fromto in the foot's frame at z = 0), level at qpos0: each foot's sole is the
  // four ends of its capsules' bottom segments, 0.027 m below their axes
  Robot robot = Robot::Load("/usr/share/mujoco/model/humanoid/humanoid.xml");
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  PoseAt(m, d, robot.PoseQpos("default"));
  for (const std::string foot : {"left_foot", "right_foot"}) {
    SCOPED_TRACE(foot);
    const int body = robot.BodyId(foot);
    std::vector<Vector3d> ends;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      ASSERT_EQ(m->geom_type[g], mjGEOM_CAPSULE);
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
      Eigen::Map<const Vector3d> pos(d->geom_xpos + 3 * g);
      for (double end : {1.0, -1.0}) {
        ends.push_back(pos + end * m->geom_size[3 * g + 1] * rot.col(2) -
                       m->geom_size[3 * g] * Vector3d::UnitZ());
      }
    }
    ASSERT_EQ(ends.size(), 4u);
    const ContactSurface sole = FindContactSurface(m, d, body);
    ASSERT_EQ(sole.size(), 4);
    // 1e-12 m: the same points, by another route (the capsule's axis in the world)
    EXPECT_TRUE(SamePoints(sole.points, ends, 1e-12));
    EXPECT_TRUE(CounterClockwise(sole.points));
    for (const Vector3d& p : sole.points) EXPECT_NEAR(p.z(), ends[0].z(), 1e-12);
  }
}

TEST(ContactSurfaceTest, MeshFootIsItsBottomHexagon) {
  // tests/robots/mesh_feet.xml: a hexagonal prism (hex_foot.obj, bottom 0.05 m below the
  // ankle's 0.02 under the geom) per foot: six points, counter-clockwise from the toe
  Robot robot = Robot::Load(testing::RepoPath("tests/robots/mesh_feet.xml"));
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  PoseAt(m, d, robot.PoseQpos("stand"));
  const int foot = robot.BodyId("left_foot");
  const ContactSurface sole = FindContactSurface(m, d, foot);
  ASSERT_EQ(sole.size(), 6);
  EXPECT_TRUE(CounterClockwise(sole.points));
  // in the foot's frame (level at the keyframe): the obj's bottom vertices, shifted by the
  // geom's 0.04 forward and 0.05 down; mesh_vert is float: 1e-7 m
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->xmat + 9 * foot);
  Eigen::Map<const Vector3d> origin(d->xpos + 3 * foot);
  const std::vector<Vector2d> hexagon = {{0.10, 0},    {0.05, 0.045},  {-0.05, 0.045},
                                         {-0.10, 0},   {-0.05, -0.045}, {0.05, -0.045}};
  std::vector<Vector3d> expected;
  for (const Vector2d& v : hexagon) {
    expected.push_back(origin + rot * Vector3d(v.x() + 0.04, v.y(), -0.07));
  }
  EXPECT_TRUE(SamePoints(sole.points, expected, 1e-7));
  // the toe is straight ahead of the centre, on the body's x axis: first
  EXPECT_LE((sole.points.front() - expected[0]).norm(), 1e-7);
}

// a body of each shape, one geom each, standing on z = 0 at qpos0
constexpr char kShapes[] = R"(
<mujoco>
  <compiler angle="radian"/>
  <asset>
    <mesh name="tetra" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/>
  </asset>
  <worldbody>
    <body name="sphere" pos="0 0 0.1"><geom type="sphere" size="0.1"/></body>
    <body name="ellipsoid" pos="1 0 0.3" euler="0.4 0.3 0">
      <geom type="ellipsoid" size="0.3 0.2 0.1"/></body>
    <body name="lying_cylinder" pos="2 0 0.05" euler="0 1.5707963267948966 0">
      <geom type="cylinder" size="0.05 0.2"/></body>
    <body name="standing_cylinder" pos="3 0 0.2"><geom type="cylinder" size="0.05 0.2"/></body>
    <body name="capsule_up" pos="4 0 0.3"><geom type="capsule" size="0.05 0.2"/></body>
    <body name="two_boxes" pos="5 0 0.05">
      <geom type="box" size="0.1 0.05 0.05" pos="0 0.1 0"/>
      <geom type="box" size="0.1 0.05 0.05" pos="0 -0.1 0.003"/>
      <geom type="box" size="0.1 0.05 0.05" pos="0 -0.3 0.05"/>
    </body>
    <body name="visual_only" pos="6 0 0.1">
      <geom type="sphere" size="0.1" contype="0" conaffinity="0"/>
      <site name="a" pos="0.1 0 -0.1"/><site name="b" pos="0 0.1 -0.1"/>
      <site name="c" pos="-0.1 -0.1 -0.1"/><site name="inside" pos="0 0 -0.1"/>
    </body>
    <body name="tetrahedron" pos="7 0 0"><geom type="mesh" mesh="tetra"/></body>
  </worldbody>
</mujoco>)";

class ShapesTest : public ::testing::Test {
 protected:
  ShapesTest() : robot_(Robot::FromXml(kShapes, "shapes.xml")), m_(robot_.model()) {
    PoseAt(m_, robot_.data(), robot_.PoseQpos("default"));
  }
  ContactSurface Find(const std::string& body, const ContactSurfaceOptions& options = {}) {
    return FindContactSurface(m_, robot_.data(), robot_.BodyId(body), options);
  }
  Robot robot_;
  const mjModel* m_;
};

TEST_F(ShapesTest, RoundShapesGiveTheirLowestPoint) {
  ContactSurface sphere = Find("sphere");
  ASSERT_EQ(sphere.size(), 1);
  EXPECT_LE(sphere.points[0].norm(), 1e-12);  // (0, 0, 0.1) − 0.1 z
  // a rotated ellipsoid's lowest point: x = R diag(s) v, lowest z where v ∥ −diag(s)Rᵀz; its
  // height is c_z − |diag(s)Rᵀz|, checked against a dense scan of the surface (1e-4 m apart)
  ContactSurface ellipsoid = Find("ellipsoid");
  ASSERT_EQ(ellipsoid.size(), 1);
  const int g = 1;
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(robot_.data()->geom_xmat +
                                                                     9 * g);
  Eigen::Map<const Vector3d> size(m_->geom_size + 3 * g);
  double lowest = 1e9;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j < 800; ++j) {
      const double theta = M_PI * i / 400, phi = 2 * M_PI * j / 800;
      const Vector3d v(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                       std::cos(theta));
      lowest = std::min(lowest, 0.3 + (rot * size.cwiseProduct(v)).z());
    }
  }
  EXPECT_NEAR(ellipsoid.points[0].z(), lowest, 1e-5);
  EXPECT_LE(ellipsoid.points[0].z(), lowest + 1e-12);  // the exact minimum is below any sample
  // a capsule standing up: the bottom of its lower sphere, 0.3 − 0.2 − 0.05 = 0.05
  ContactSurface capsule = Find("capsule_up");
  ASSERT_EQ(capsule.size(), 1);
  EXPECT_LE((capsule.points[0] - Vector3d(4, 0, 0.05)).norm(), 1e-12);
}

TEST_F(ShapesTest, CylindersStandOnASegmentOrADisc) {
  // lying along x: the ends of its bottom line, (2 ± 0.2, 0, 0)
  ContactSurface lying = Find("lying_cylinder");
  EXPECT_TRUE(SamePoints(lying.points, {Vector3d(2.2, 0, 0), Vector3d(1.8, 0, 0)}, 1e-9));
  // standing: its bottom disc as an octagon of radius 0.05
  ContactSurface standing = Find("standing_cylinder");
  ASSERT_EQ(standing.size(), 8);
  EXPECT_TRUE(CounterClockwise(standing.points));
  for (const Vector3d& p : standing.points) {
    EXPECT_NEAR((p - Vector3d(3, 0, 0)).norm(), 0.05, 1e-12);
  }
}

TEST_F(ShapesTest, SeveralGeomsMakeOnePolygonOfTheLowestWithinTheTolerance) {
  // three boxes: two with bottoms 3 mm apart in height (within 1 mm + 1 % of the 0.5 m extent
  // = 6 mm), one 5 cm up; the hull of the first two's corners: the outer 4 of their 8
  ContactSurface sole = Find("two_boxes");
  ASSERT_EQ(sole.size(), 4);
  EXPECT_TRUE(SamePoints(sole.points,
                         {Vector3d(5.1, 0.15, 0), Vector3d(4.9, 0.15, 0),
                          Vector3d(4.9, -0.15, 0.003), Vector3d(5.1, -0.15, 0.003)},
                         1e-12));
  // front left first
  EXPECT_LE((sole.points[0] - Vector3d(5.1, 0.15, 0)).norm(), 1e-12);
}

TEST_F(ShapesTest, SitesAreTheirConvexPolygon) {
  const int body = robot_.BodyId("visual_only");
  ContactSurfaceOptions options;
  for (const char* name : {"inside", "c", "a", "b"}) {
    options.sites.push_back(mj_name2id(m_, mjOBJ_SITE, name));
  }
  ContactSurface sole = Find("visual_only", options);
  // the inside site is dropped; a, b, c counter-clockwise from the body's x axis
  ASSERT_EQ(sole.size(), 3);
  EXPECT_EQ(sole.anchors[0].site, mj_name2id(m_, mjOBJ_SITE, "a"));
  EXPECT_EQ(sole.anchors[1].site, mj_name2id(m_, mjOBJ_SITE, "b"));
  EXPECT_EQ(sole.anchors[2].site, mj_name2id(m_, mjOBJ_SITE, "c"));
  EXPECT_LE((sole.points[0] - Vector3d(6.1, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(sole.body, body);
}

TEST_F(ShapesTest, ATetrahedronMeshStandsOnItsBottomTriangle) {
  ContactSurface sole = Find("tetrahedron");
  ASSERT_EQ(sole.size(), 3);
  EXPECT_TRUE(SamePoints(sole.points, {Vector3d(7, 0, 0), Vector3d(8, 0, 0), Vector3d(7, 1, 0)},
                         1e-6));
}

TEST_F(ShapesTest, ABodyWithoutCollisionGeomsIsAnErrorSayingWhatToAdd) {
  try {
    Find("visual_only");  // its sphere collides with nothing
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "contact body 'visual_only' has no collision geom (contype or conaffinity "
              "non-zero) to define its sole: add one, or name contact sites for it");
  }
  ContactSurfaceOptions options;
  options.sites = {mj_name2id(m_, mjOBJ_SITE, "a")};
  try {
    Find("sphere", options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "contact body 'sphere': site 'a' is not one of its sites");
  }
}

TEST(ConvexHullTest, DropsInteriorRepeatedAndNearlyCollinearPoints) {
  // a square with a repeated corner, an interior point and a point 1e-8 outside an edge's
  // midpoint: 4 vertices with a 1e-6 tolerance, 5 with none (it is outside)
  const std::vector<Vector2d> points = {{0, 0}, {1, 0}, {1, 1}, {0, 1},
                                        {1, 1}, {0.5, 0.5}, {0.5, -1e-8}};
  const std::vector<int> loose = ConvexHullIndices(points, 1e-6);
  ASSERT_EQ(loose.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(points[loose[i]], points[i]) << i;
  const std::vector<int> exact = ConvexHullIndices(points);
  EXPECT_EQ(exact.size(), 5u);
}

}  // namespace
}  // namespace hbal
