// a derivation on several threads: the same model to the bit whatever their number, the modes'
// linearisation against the whole one, and the loop that shares the work.
#include "reduction/derive_workspace.h"

#include <atomic>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/util/error.h"
#include "reduction/linearization.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;

void ExpectSameBits(const MatrixXd& a, const MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (int i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.data()[i], b.data()[i]) << what << " entry " << i;
  }
}

DeriveOptions BothFeet(int k) {
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = k;
  return options;
}

TEST(DeriveWorkspaceTest, TheModelIsTheSameToTheBitOnAnyNumberOfThreads) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const Eigen::VectorXd upright = robot.PoseQpos("upright");
  for (int k : {2, 5}) {
    const ReducedModel alone = DeriveReducedModel(robot, upright, BothFeet(k));
    for (int threads : {1, 2, 3}) {
      DeriveWorkspace workspace(robot, threads);
      ASSERT_EQ(workspace.threads(), threads);
      const ReducedModel model = DeriveReducedModel(robot, upright, BothFeet(k), &workspace);
      const std::string what = "k " + std::to_string(k) + ", " + std::to_string(threads);
      ExpectSameBits(model.tau0, alone.tau0, what + " tau0");
      ExpectSameBits(model.U, alone.U, what + " U");
      ExpectSameBits(model.G_sampled, alone.G_sampled, what + " G_sampled");
      ExpectSameBits(model.C_sampled, alone.C_sampled, what + " C_sampled");
      ExpectSameBits(model.G_analytic, alone.G_analytic, what + " G_analytic");
      ExpectSameBits(model.A, alone.A, what + " A");
      ExpectSameBits(model.B, alone.B, what + " B");
      EXPECT_EQ(model.G_fit_residual, alone.G_fit_residual) << what;
      EXPECT_EQ(model.C_fit_rms, alone.C_fit_rms) << what;
    }
  }
}

TEST(DeriveWorkspaceTest, AWorkspaceServesOnlyItsRobot) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  Robot other = Robot::Load(testing::HumanoidPath());
  DeriveWorkspace workspace(other, 2);
  EXPECT_THROW(DeriveReducedModel(robot, robot.PoseQpos("upright"), BothFeet(2), &workspace),
               Error);
}

// τ at the ~40 poses of a derivation reuses the factorisations of Sᵀ while Sᵀ is the same to the
// bit (holding_torque.cc): a robot with other gears in between must not be served the first
// one's, and the first one's τ₀ is the same to the bit before and after
TEST(DeriveWorkspaceTest, HoldingTorqueFactorsFollowSt) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  std::stringstream text;
  text << std::ifstream(testing::HumanoidPath()).rdbuf();
  std::string geared = text.str();
  int replaced = 0;
  for (size_t at = geared.find("gear=\"1\""); at != std::string::npos;
       at = geared.find("gear=\"1\"", at)) {
    geared.replace(at, 8, "gear=\"2\"");
    ++replaced;
  }
  ASSERT_GT(replaced, 0);
  Robot doubled = Robot::FromXml(geared, "humanoid_gear_2", testing::HumanoidPath());
  const Eigen::VectorXd upright = robot.PoseQpos("upright");
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const ContactTorque first = ComputeHoldingTorque(robot.model(), robot.data(), upright, feet);
  const ContactTorque other =
      ComputeHoldingTorque(doubled.model(), doubled.data(), upright, feet);
  const ContactTorque again = ComputeHoldingTorque(robot.model(), robot.data(), upright, feet);
  ExpectSameBits(again.tau, first.tau, "tau0 after another robot's");
  // twice the gear, half the torque (to round-off: 1e-9 of the largest torque)
  EXPECT_LT((2 * other.tau - first.tau).norm(), 1e-9 * first.tau.cwiseAbs().maxCoeff());
}

TEST(LinearizeAlongModesTest, AgreesWithTheWholeLinearizationAlongTheModes) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  const Eigen::VectorXd qpos0 = robot.PoseQpos("upright");
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const Eigen::VectorXd tau0 = ComputeHoldingTorque(m, robot.data(), qpos0, feet).tau;
  const MatrixXd phi0 = ComputeConstrainedDynamics(m, robot.data(), qpos0,
                                                   Eigen::VectorXd::Zero(m->nv), feet).Phi;
  const ModeBasis basis = SelectModes(phi0, 5, ModeSelection::kSmallestSigma);
  const Linearization whole = Linearize(m, robot.data(), qpos0, tau0, feet);
  DeriveWorkspace workspace(robot, 2);
  const ModeLinearization modes =
      LinearizeAlongModes(m, workspace.data(), qpos0, tau0, feet, basis.U);
  ASSERT_EQ(modes.GammaU.rows(), m->nv);
  ASSERT_EQ(modes.GammaU.cols(), 5);
  // the central differences of the two differ by their round-off: 1.6e-8 relative measured
  // (eq. 7 at θ₀ nearly cancels, so 1e-16 / ε = 1e-10 of its terms is 1e-8 of the result)
  const MatrixXd reference = whole.Gamma * basis.U;
  EXPECT_LE((modes.GammaU - reference).norm(), 1e-6 * reference.norm());
  EXPECT_LE((AnalyticG(modes, basis) - AnalyticG(whole, basis)).norm(),
            1e-6 * AnalyticG(whole, basis).norm());
  // a wrong direction would be off by order one
  EXPECT_GE((whole.Gamma * basis.U.rowwise().reverse() - reference).norm(),
            0.1 * reference.norm());
  // robot A has no joint damping: Λ is zero to round-off either way
  EXPECT_LE(modes.LambdaU.norm(), 1e-6);
}

TEST(ParallelForTest, EveryIndexOnceAndTheSmallestErrorFirst) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  DeriveWorkspace workspace(robot, 3);
  std::vector<std::atomic<int>> count(50);
  ParallelFor(50, workspace.data(), [&](int i, mjData* d) {
    EXPECT_NE(d, nullptr);
    ++count[i];
  });
  for (int i = 0; i < 50; ++i) EXPECT_EQ(count[i], 1) << i;
  try {
    ParallelFor(50, workspace.data(), [&](int i, mjData*) {
      if (i % 7 == 3) throw Error("index " + std::to_string(i));
    });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "index 3");
  }
}

}  // namespace
}  // namespace hbal
