// QuadraticProgram::Violation is the oracle every solver test trusts: hand-made points whose
// violations are known exactly.
#include "qp/qp.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// (a, b) as a dynamic vector, filled in place: assigning an Eigen::Vector2d temporary to a
// VectorXd trips gcc 12's -Warray-bounds false positive under avx
Eigen::VectorXd Vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

// two unknowns: x₀ + x₁ = 1, x₀ − x₁ ≥ −2, 2x₁ ≥ 0.5, −1 ≤ x₀ ≤ 3, x₁ ≤ 4 (x₁ unbounded below)
QuadraticProgram TwoVariables() {
  QuadraticProgram qp;
  qp.H = Eigen::Matrix2d::Identity();
  qp.g = Eigen::Vector2d::Zero();
  qp.A_eq = Eigen::RowVector2d(1, 1);
  qp.b_eq = Eigen::VectorXd::Constant(1, 1.0);
  qp.A_in.resize(2, 2);
  qp.A_in << 1, -1, 0, 2;
  qp.b_in = Vec2(-2, 0.5);
  qp.lower = Vec2(-1, -kInf);
  qp.upper = Vec2(3, 4);
  return qp;
}

// every case is exact in binary (halves and quarters), so the expectations are equalities
TEST(QpViolationTest, AFeasiblePointHasNone) {
  const QuadraticProgram qp = TwoVariables();
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0.5, 0.5)), 0.0);
  // on the boundary of an inequality and a bound: still 0
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0.75, 0.25)), 0.0);  // 2x₁ = 0.5
}

TEST(QpViolationTest, AnEqualityCountsBothWays) {
  const QuadraticProgram qp = TwoVariables();
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(1.0, 0.5)), 0.5);    // x₀ + x₁ = 1.5: 0.5 over
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0.25, 0.5)), 0.25);  // 0.75: 0.25 under
}

TEST(QpViolationTest, AnInequalityCountsOnlyBelowItsRightHandSide) {
  const QuadraticProgram qp = TwoVariables();
  // x = (−0.5, 1.5): x₀ − x₁ = −2 on the boundary, 2x₁ = 3 well inside: none
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(-0.5, 1.5)), 0.0);
  // x = (−0.75, 1.75): x₀ − x₁ = −2.5, 0.5 short of −2
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(-0.75, 1.75)), 0.5);
  // x = (0.875, 0.125): 2x₁ = 0.25, 0.25 short of 0.5
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0.875, 0.125)), 0.25);
}

TEST(QpViolationTest, BoundsCountByTheirDistanceAndInfinityIsNoBound) {
  QuadraticProgram qp = TwoVariables();
  qp.A_eq.resize(0, 2);
  qp.b_eq.resize(0);
  qp.A_in.resize(0, 2);
  qp.b_in.resize(0);
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(-1.5, 0)), 0.5);   // below x₀ ≥ −1
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(3.25, 0)), 0.25);  // above x₀ ≤ 3
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0, 6)), 2.0);      // above x₁ ≤ 4
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(0, -1e300)), 0.0);  // x₁ has no lower bound
}

TEST(QpViolationTest, TheLargestViolationWins) {
  const QuadraticProgram qp = TwoVariables();
  // x = (−2, 0): x₀ + x₁ = −2 is 3 under the equality, x₀ − x₁ = −2 fine,
  // 2x₁ = 0: 0.5 short, x₀ 1 below its bound: the equality's 3
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(-2, 0)), 3.0);
  // x = (3.5, −2): equality 0.5 over, x₀ − x₁ = 5.5 fine, 2x₁ = −4: 4.5 short, x₀ 0.5 over:
  // the inequality's 4.5
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(3.5, -2)), 4.5);
}

TEST(QpViolationTest, NoConstraintsNoViolation) {
  QuadraticProgram qp;
  qp.H = Eigen::Matrix2d::Identity();
  qp.g = Eigen::Vector2d::Zero();
  qp.A_eq.resize(0, 2);
  qp.b_eq.resize(0);
  qp.A_in.resize(0, 2);
  qp.b_in.resize(0);
  qp.lower = Eigen::Vector2d::Constant(-kInf);
  qp.upper = Eigen::Vector2d::Constant(kInf);
  EXPECT_EQ(qp.Violation(Eigen::Vector2d(1e6, -1e6)), 0.0);
  EXPECT_EQ(qp.RightHandSideScale(), 0.0);
}

TEST(QpTest, RightHandSideScaleIsTheLargestFiniteEntry) {
  const QuadraticProgram qp = TwoVariables();
  // |b_eq| 1, |b_in| 2 and 0.5, finite bounds 1, 3, 4: 4 (the infinite bound skipped)
  EXPECT_EQ(qp.RightHandSideScale(), 4.0);
}

TEST(QpTest, ObjectiveIsHalfXHxPlusGx) {
  QuadraticProgram qp = TwoVariables();
  qp.H << 2, 1, 1, 4;
  qp.g = Vec2(-1, 3);
  // ½(2·1 + 2·1·2 + 4·4) + (−1 + 6) = ½·22 + 5
  EXPECT_EQ(qp.Objective(Eigen::Vector2d(1, 2)), 16.0);
}

TEST(QpTest, ValidationNamesTheBadPart) {
  QuadraticProgram qp = TwoVariables();
  EXPECT_NO_THROW(ValidateQuadraticProgram(qp));
  QuadraticProgram bad = qp;
  bad.b_in.resize(3);
  EXPECT_THROW(ValidateQuadraticProgram(bad), Error);
  bad = qp;
  bad.H(0, 1) = std::nan("");
  EXPECT_THROW(ValidateQuadraticProgram(bad), Error);
  bad = qp;
  bad.lower[1] = std::nan("");
  try {
    ValidateQuadraticProgram(bad);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bound"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(QpStatusName(QpStatus::kInfeasible), "infeasible");
}

}  // namespace
}  // namespace hbal
