#include "reduction/mode_selection.h"

#include <algorithm>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

class ModeSelectionTest : public ::testing::Test {
 protected:
  ModeSelectionTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    phi0_ = ComputeConstrainedDynamics(robot_.model(), robot_.data(), robot_.PoseQpos("upright"),
                                       Eigen::VectorXd::Zero(38),
                                       robot_.BodyIds({"left_foot", "right_foot"}),
                                       DynamicsTerms::kPhiOnly)
                .Phi;
  }
  Robot robot_;
  Eigen::MatrixXd phi0_;
};

TEST_F(ModeSelectionTest, KeepsTheSmallestNonZeroSingularValues) {
  // an independent svd of Φ₀ (eq. 11)
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(phi0_);
  Eigen::VectorXd sigma = svd.singularValues();  // descending
  for (int k : {1, 2, 5, 8, 26}) {
    ModeBasis basis = SelectModes(phi0_, k, ModeSelection::kSmallestSigma);
    ASSERT_EQ(basis.rank, 26);
    for (int i = 0; i < k; ++i) {
      // σ_l, σ_{l-1}, ...: relative 1e-10 is the two decompositions' round-off
      EXPECT_NEAR(basis.Sigma[i], sigma[25 - i], 1e-10 * sigma[0]) << "k " << k << " i " << i;
      EXPECT_GT(basis.Sigma[i], 1e-9 * sigma[0]);
    }
    // ÛᵀÛ = 1
    EXPECT_LE((basis.U.transpose() * basis.U - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-12);
    // Φ₀ Û = Û Σ̂: the columns are its singular vectors
    EXPECT_LE((phi0_ * basis.U - basis.U * basis.Sigma.asDiagonal()).norm(), 1e-10 * sigma[0]);
  }
}

TEST_F(ModeSelectionTest, LargestOptionKeepsTheLargestSingularValues) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(phi0_);
  ModeBasis basis = SelectModes(phi0_, 3, ModeSelection::kLargestSigma);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(basis.Sigma[i], svd.singularValues()[i], 1e-10 * svd.singularValues()[0]);
  }
}

TEST_F(ModeSelectionTest, SingularValuesAreDescendingWithTwelveZeros) {
  ModeBasis basis = SelectModes(phi0_, 1, ModeSelection::kSmallestSigma);
  ASSERT_EQ(basis.singular_values.size(), 38);
  for (int i = 1; i < 38; ++i) EXPECT_LE(basis.singular_values[i], basis.singular_values[i - 1]);
  EXPECT_LE(basis.singular_values[26], 1e-9 * basis.singular_values[0]);
}

TEST_F(ModeSelectionTest, OrderOutOfRangeIsAnError) {
  for (int k : {0, -1, 27, 38}) {
    try {
      SelectModes(phi0_, k, ModeSelection::kSmallestSigma);
      FAIL() << "no error for k = " << k;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("1..26"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hbal
