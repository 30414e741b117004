#include "model/pose/pose_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact_surface.h"
#include "model/pose/contact_ik.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// counter-clockwise convex hull (andrew's monotone chain)
std::vector<Vector2d> ConvexHull(std::vector<Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// distance from p to the nearest edge of a ccw convex polygon, negative outside
double InsideMargin(const std::vector<Vector2d>& polygon, const Vector2d& p) {
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    Vector2d edge = (b - a).normalized();
    margin = std::min(margin, edge.x() * (p - a).y() - edge.y() * (p - a).x());
  }
  return margin;
}

class PoseIkTest : public ::testing::Test {
 protected:
  PoseIkTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    m_ = robot_.model();
    d_ = robot_.data();
    upright_ = robot_.PoseQpos("upright");
    feet_ = robot_.BodyIds({"left_foot", "right_foot"});
    trunk_ = robot_.BodyIds({"pelvis", "chest"});
  }

  // 6 rows per body: the pose error at qpos against the same bodies at upright
  VectorXd PoseChange(const VectorXd& qpos, const std::vector<int>& bodies) {
    std::vector<BodyPose> before = BodyPoses(m_, d_, upright_, bodies);
    BodyPoses(m_, d_, qpos, bodies);
    return PoseError(d_, before);
  }

  // the largest position (m) and rotation (rad) error of the feet against upright
  void ExpectFeetFixed(const VectorXd& qpos, double tolerance) {
    VectorXd change = PoseChange(qpos, feet_);
    for (int i = 0; i < change.size(); ++i) {
      EXPECT_LE(std::abs(change[i]), tolerance) << "foot row " << i;
    }
  }

  Vector3d Com(const VectorXd& qpos) {
    BodyPoses(m_, d_, qpos, {});
    return CenterOfMass(d_);
  }

  double Joint(const VectorXd& qpos, const char* name) {
    return qpos[m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, name)]];
  }

  std::string ErrorOf(const PoseSpec& spec) {
    try {
      SolvePoseIk(robot_, spec);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  Robot robot_;
  const mjModel* m_;
  mjData* d_;
  VectorXd upright_;
  std::vector<int> feet_;
  std::vector<int> trunk_;
};

TEST_F(PoseIkTest, ComJacobianMatchesFiniteDifferences) {
  // away from the keyframe so that no column vanishes by symmetry
  VectorXd dq = VectorXd::Zero(m_->nv);
  for (int i = 0; i < m_->nv; ++i) dq[i] = 0.1 * std::sin(1.0 + 1.7 * i);
  VectorXd qpos = IntegratePose(m_, upright_, dq);
  BodyPoses(m_, d_, qpos, {});
  Eigen::MatrixXd jac = CenterOfMassJacobian(m_, d_);
  const double h = 1e-6;
  for (int i = 0; i < m_->nv; ++i) {
    VectorXd e = VectorXd::Unit(m_->nv, i);
    Vector3d diff = (Com(IntegratePose(m_, qpos, e, h)) - Com(IntegratePose(m_, qpos, e, -h))) /
                    (2 * h);
    // central differences: h² terms ~1e-12 plus round-off ~1e-16 / h
    EXPECT_LE((jac.col(i) - diff).norm(), 1e-8) << robot_.DofName(i);
  }
}

TEST_F(PoseIkTest, ComLeftReachesItsTargetWithTheFeetAndTrunkFixed) {
  PoseSpec spec;
  spec.com_shift = Vector3d(0, 0.11, 0);
  PoseIkResult result = SolvePoseIk(robot_, spec);
  EXPECT_LE(result.target_error, 1e-8);
  EXPECT_LE(result.fixed_error, 1e-12);
  // the bound on the com
  EXPECT_LE((Com(result.qpos) - Com(upright_) - spec.com_shift).norm(), 1e-4);
  // the feet are hard constraints, met to round-off
  ExpectFeetFixed(result.qpos, 1e-9);
  // the trunk keeps its orientation: rotation rows of pelvis and chest
  VectorXd trunk = PoseChange(result.qpos, trunk_);
  EXPECT_LE(trunk.segment<3>(3).norm(), 1e-6) << "pelvis";
  EXPECT_LE(trunk.segment<3>(9).norm(), 1e-6) << "chest";
}

TEST_F(PoseIkTest, ComLeftIsStaticallyFeasible) {
  PoseSpec spec;
  spec.com_shift = Vector3d(0, 0.11, 0);
  VectorXd qpos = SolvePoseIk(robot_, spec).qpos;
  Vector3d com = Com(qpos);
  std::vector<Vector2d> corners;
  for (int foot : feet_) {
    ContactSurface sole = FindContactSurface(m_, d_, foot);
    for (const ContactAnchor& anchor : sole.anchors) {
      EXPECT_EQ(mj_id2name(m_, mjOBJ_GEOM, anchor.geom), robot_.BodyName(foot) + "_sole");
    }
    for (const Vector3d& corner : sole.points) corners.push_back(corner.head<2>());
  }
  // the outer edge of the left sole is 0.14 m left: 3 cm to spare, at least 1 cm asserted
  double margin = InsideMargin(ConvexHull(corners), com.head<2>());
  EXPECT_GE(margin, 0.01) << "com " << com.transpose();
}

TEST_F(PoseIkTest, TorsoForwardPitchesTheChestAndHoldsTheCom) {
  PoseSpec spec;
  spec.torso_pitch = 0.5;
  PoseIkResult result = SolvePoseIk(robot_, spec);
  VectorXd chest = PoseChange(result.qpos, {robot_.BodyId("chest")});
  // world-frame rotation of the chest from upright: 0.5 rad about +y
  EXPECT_LE((chest.tail<3>() - Vector3d(0, 0.5, 0)).norm(), 1e-4);
  EXPECT_LE((Com(result.qpos) - Com(upright_)).head<2>().norm(), 1e-4);
  ExpectFeetFixed(result.qpos, 1e-9);
  // positive bends forward: the head moves toward +x, by more than 0.1 m at 0.5 rad
  VectorXd head = PoseChange(result.qpos, {robot_.BodyId("head")});
  EXPECT_GT(head[0], 0.1);
}

TEST_F(PoseIkTest, KneeBendAddsToBothKneesAndHoldsTheCom) {
  PoseSpec spec;
  spec.knee_bend = 0.3;
  PoseIkResult result = SolvePoseIk(robot_, spec);
  for (const char* knee : {"left_knee", "right_knee"}) {
    EXPECT_NEAR(Joint(result.qpos, knee), Joint(upright_, knee) + 0.3, 1e-6) << knee;
  }
  EXPECT_LE((Com(result.qpos) - Com(upright_)).head<2>().norm(), 1e-4);
  ExpectFeetFixed(result.qpos, 1e-9);
  VectorXd pelvis = PoseChange(result.qpos, {robot_.BodyId("pelvis")});
  EXPECT_LE(pelvis.tail<3>().norm(), 1e-6) << "pelvis orientation";
  // bending the knees with the feet fixed lowers the pelvis (by about 2.6 cm)
  EXPECT_LT(pelvis[2], -0.01);
}

TEST_F(PoseIkTest, UnreachableTargetsThrowOneLineNamingTheTarget) {
  PoseSpec far_left;
  far_left.com_shift = Vector3d(0, 0.5, 0);
  std::string message = ErrorOf(far_left);
  EXPECT_NE(message.find("com_shift [0, 0.5, 0] cannot be reached with left_foot, right_foot "
                         "fixed (com error "),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);

  // the waist cannot bend the chest 3 rad
  PoseSpec folded;
  folded.torso_pitch = 3.0;
  message = ErrorOf(folded);
  EXPECT_NE(message.find("torso_pitch 3"), std::string::npos) << message;
  EXPECT_NE(message.find("waist_pitch"), std::string::npos) << message;
}

TEST_F(PoseIkTest, JointRangesBoundTheReach) {
  // the knees at -0.2 rad hyperextend past their range [0, 2.3]
  PoseSpec straight;
  straight.knee_bend = -0.5;
  std::string message = ErrorOf(straight);
  EXPECT_NE(message.find("out of reach: left_knee -0.2 not in [0, 2.3]"), std::string::npos)
      << message;
  // a deep squat with the com held needs ankle dorsiflexion past -0.8 rad
  PoseSpec squat;
  squat.knee_bend = 1.5;
  message = ErrorOf(squat);
  EXPECT_NE(message.find("left_ankle_pitch"), std::string::npos) << message;
  EXPECT_NE(message.find("[-0.8, 0.6]"), std::string::npos) << message;
}

TEST_F(PoseIkTest, NonFiniteSpecsAndUnknownNamesThrow) {
  PoseSpec spec;
  spec.com_shift = Vector3d(0, std::nan(""), 0);
  EXPECT_NE(ErrorOf(spec).find("not finite"), std::string::npos) << ErrorOf(spec);
  spec = PoseSpec();
  spec.knee_bend = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorOf(spec).find("not finite"), std::string::npos) << ErrorOf(spec);
  spec = PoseSpec();
  spec.from = "crouch";
  EXPECT_NE(ErrorOf(spec).find("unknown pose 'crouch'"), std::string::npos) << ErrorOf(spec);
  spec = PoseSpec();
  spec.fixed = {"left_foot", "left_toe"};
  EXPECT_NE(ErrorOf(spec).find("unknown body 'left_toe'"), std::string::npos) << ErrorOf(spec);
}

TEST_F(PoseIkTest, ZeroSpecReturnsTheFromPose) {
  PoseIkResult result = SolvePoseIk(robot_, PoseSpec());
  // no target: the least-change step is zero
  EXPECT_LE(PoseDifference(m_, upright_, result.qpos).norm(), 1e-9);
  EXPECT_EQ(result.iterations, 0);
}

TEST_F(PoseIkTest, CombinedTargetsAreMetTogether) {
  PoseSpec spec;
  spec.com_shift = Vector3d(0, 0.05, 0);
  spec.knee_bend = 0.3;
  spec.torso_pitch = 0.3;
  PoseIkResult result = SolvePoseIk(robot_, spec);
  // the knees set the height: com x, y only
  EXPECT_LE((Com(result.qpos) - Com(upright_) - spec.com_shift).head<2>().norm(), 1e-4);
  EXPECT_NEAR(Joint(result.qpos, "left_knee"), Joint(upright_, "left_knee") + 0.3, 1e-6);
  VectorXd trunk = PoseChange(result.qpos, trunk_);
  EXPECT_LE(trunk.segment<3>(3).norm(), 1e-6) << "pelvis";
  EXPECT_LE((trunk.segment<3>(9) - Vector3d(0, 0.3, 0)).norm(), 1e-4) << "chest";
  ExpectFeetFixed(result.qpos, 1e-9);
  // a height from com_shift as well would over-determine the legs
  spec.com_shift.z() = -0.02;
  EXPECT_NE(ErrorOf(spec).find("knee_bend sets the com height"), std::string::npos)
      << ErrorOf(spec);
}

TEST_F(PoseIkTest, BodyShiftMovesTheSwingFootFromAnotherGeneratedPose) {
  // stepping: com over the left foot with bent knees (straight ones leave the stance knee no
  // room to extend), then the right foot lifted and moved forward from there
  PoseSpec over_left;
  over_left.com_shift = Vector3d(0, 0.09, 0);
  over_left.knee_bend = 0.3;
  const VectorXd start = SolvePoseIk(robot_, over_left).qpos;
  PoseSpec swing;
  swing.from = "over_left";
  swing.from_qpos = start;
  swing.fixed = {"left_foot"};
  swing.body_shift = {{"right_foot", Vector3d(0.1, 0, 0.03)}};
  PoseIkResult result = SolvePoseIk(robot_, swing);
  const std::vector<int> right = robot_.BodyIds({"right_foot"});
  const std::vector<int> left = robot_.BodyIds({"left_foot"});
  std::vector<BodyPose> target = BodyPoses(m_, d_, start, right);
  target[0].pos += Vector3d(0.1, 0, 0.03);
  BodyPoses(m_, d_, result.qpos, {});
  // the bound on a pose target; the sole stays parallel to the floor to the same bound
  EXPECT_LE(PoseError(d_, target).lpNorm<Eigen::Infinity>(), 1e-4);
  std::vector<BodyPose> stance = BodyPoses(m_, d_, start, left);
  BodyPoses(m_, d_, result.qpos, {});
  // the fixed foot is a hard constraint, met to round-off
  EXPECT_LE(PoseError(d_, stance).lpNorm<Eigen::Infinity>(), 1e-9);
  // the com keeps its x, y over the stance foot
  EXPECT_LE((Com(result.qpos) - Com(start)).head<2>().norm(), 1e-4);
  // a body cannot be fixed and moved; an unknown body is named
  swing.fixed = {"left_foot", "right_foot"};
  EXPECT_NE(ErrorOf(swing).find("both fixed and shifted"), std::string::npos) << ErrorOf(swing);
  swing.fixed = {"left_foot"};
  swing.body_shift[0].body = "tail";
  EXPECT_NE(ErrorOf(swing).find("tail"), std::string::npos) << ErrorOf(swing);
}

TEST_F(PoseIkTest, IsDeterministic) {
  PoseSpec spec;
  spec.com_shift = Vector3d(0, 0.11, 0);
  VectorXd first = SolvePoseIk(robot_, spec).qpos;
  VectorXd second = SolvePoseIk(robot_, spec).qpos;
  // same arithmetic in the same order: equal bit for bit
  for (int i = 0; i < m_->nq; ++i) EXPECT_EQ(first[i], second[i]) << "qpos " << i;
}

}  // namespace
}  // namespace hbal
