// the sole of a foot: its corners against the mjcf's box, and the corner jacobian against finite
// differences of the corner positions through mj_kinematics.
#include "model/sole.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/error.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

class SoleTest : public ::testing::Test {
 protected:
  SoleTest() : robot_(Robot::Load(testing::HumanoidPath())), m_(robot_.model()) {}
  // the soles of both feet at qpos (kinematics in the robot's scratch data, and mj_comPos:
  // mj_jac, under CornerJacobian, reads its cdof and subtree com)
  std::vector<Sole> SolesAt(const VectorXd& qpos) const {
    mjData* d = robot_.data();
    mju_copy(d->qpos, qpos.data(), m_->nq);
    mj_kinematics(m_, d);
    mj_comPos(m_, d);
    return {FindSole(m_, d, robot_.BodyId("left_foot")),
            FindSole(m_, d, robot_.BodyId("right_foot"))};
  }
  Robot robot_;
  const mjModel* m_;
};

TEST_F(SoleTest, UprightSolesAreTheMjcfBoxesBottomFaceOnTheFloor) {
  const std::vector<Sole> soles = SolesAt(robot_.PoseQpos("upright"));
  for (size_t f = 0; f < soles.size(); ++f) {
    const Sole& sole = soles[f];
    SCOPED_TRACE(f);
    // the keyframe's leg pitches sum to 0 (−0.0964 + 0.3 − 0.2036) and no roll: flat, facing down
    EXPECT_LE((sole.normal - Vector3d(0, 0, -1)).norm(), 1e-12);
    // class "sole": a box of half sizes 0.11 x 0.05 x 0.025: corners around a 0.22 x 0.10 m
    // rectangle, consecutive ones one edge apart, diagonals sqrt(0.22² + 0.1²)
    for (int c = 0; c < kSoleCorners; ++c) {
      const double edge = (sole.corners[(c + 1) % 4] - sole.corners[c]).norm();
      EXPECT_NEAR(edge, c % 2 == 0 ? 0.22 : 0.10, 1e-12) << "edge " << c;
      EXPECT_NEAR(sole.corners[c].z(), sole.center.z(), 1e-12);
    }
    EXPECT_NEAR((sole.corners[2] - sole.corners[0]).norm(), std::hypot(0.22, 0.10), 1e-12);
    // the soles' height: the keyframe's z was found standing on the floor (mjcf comment), so
    // the sole is within the contact's 1 mm penetration of z = 0
    EXPECT_NEAR(sole.center.z(), 0.0, 1e-3);
    // the feet under the hips, ±0.09 m (the thighs' offsets), unrolled
    EXPECT_NEAR(sole.center.y(), f == 0 ? 0.09 : -0.09, 1e-12);
  }
}

TEST_F(SoleTest, CornerJacobianIsTheDerivativeOfTheCornerPositions) {
  // a pose away from upright, so no entry vanishes by symmetry
  VectorXd qpos = robot_.PoseQpos("upright");
  for (int i = 7; i < m_->nq; ++i) qpos[i] += 0.05 * std::sin(3.0 * i);
  qpos[4] = 0.05;
  qpos.segment<4>(3).normalize();
  mjData* d = robot_.data();
  const std::vector<Sole> soles = SolesAt(qpos);
  const Eigen::MatrixXd jac = CornerJacobian(m_, d, soles);
  ASSERT_EQ(jac.rows(), 2 * 4 * 3);
  ASSERT_EQ(jac.cols(), m_->nv);
  // central differences of the corners along each dof, through qpos ⊕ ±h e_i: the error is
  // h² × the corners' curvature (~1 m) plus rounding 1e-16 / h: both ~1e-10 at h = 1e-5,
  // against entries of up to ~1 m/rad (measured worst 2e-11 m/rad). 1e-8 asked
  const double h = 1e-5;
  double worst = 0;
  for (int dof = 0; dof < m_->nv; ++dof) {
    VectorXd step = VectorXd::Zero(m_->nv);
    step[dof] = h;
    const std::vector<Sole> plus = SolesAt(IntegratePose(m_, qpos, step));
    const std::vector<Sole> minus = SolesAt(IntegratePose(m_, qpos, -step));
    for (size_t s = 0; s < soles.size(); ++s) {
      for (int c = 0; c < kSoleCorners; ++c) {
        const Vector3d numeric = (plus[s].corners[c] - minus[s].corners[c]) / (2 * h);
        const Vector3d analytic = jac.block<3, 1>(3 * (4 * s + c), dof);
        worst = std::max(worst, (numeric - analytic).norm());
        EXPECT_LE((numeric - analytic).norm(), 1e-8) << "dof " << dof << " corner " << c;
      }
    }
  }
  EXPECT_GT(worst, 0.0);  // measured 2e-11: the differences are real numbers, not copies
  // and the jacobian is not trivially zero: a hip pitch moves the foot ~0.8 m/rad
  EXPECT_GT(jac.col(m_->jnt_dofadr[mj_name2id(m_, mjOBJ_JOINT, "left_hip_pitch")]).norm(), 0.5);
}

TEST_F(SoleTest, ABodyWithoutABoxIsAnErrorNamingIt) {
  mjData* d = robot_.data();
  mj_kinematics(m_, d);
  try {
    FindSole(m_, d, robot_.BodyId("head"));  // a sphere and a capsule
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'head' has no box geom"), std::string::npos)
        << e.what();
  }
}

TEST_F(SoleTest, ATiltedFootKeepsTheFaceThatPointsMostDown) {
  // the base rolled 0.3 rad about x: the soles roll with it, their normal is R_x(0.3)(−z)
  VectorXd qpos = robot_.PoseQpos("upright");
  qpos.segment<4>(3) << std::cos(0.15), std::sin(0.15), 0, 0;
  const std::vector<Sole> soles = SolesAt(qpos);
  const Vector3d expected(0, std::sin(0.3), -std::cos(0.3));
  EXPECT_LE((soles[0].normal - expected).norm(), 1e-12) << soles[0].normal.transpose();
  // the corners still span the same rectangle, now tilted: all at the normal's offset
  for (int c = 0; c < kSoleCorners; ++c) {
    EXPECT_NEAR((soles[0].corners[c] - soles[0].center).dot(soles[0].normal), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace hbal
