#include "reduction/linearization.h"

#include <gtest/gtest.h>

#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/robot.h"
#include "reduction/mode_selection.h"
#include "reduction/sampled_terms.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(LinearizationTest, ReducedStiffnessDoesNotMoveAcrossTwoDecadesOfStep) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  Eigen::VectorXd qpos0 = robot.PoseQpos("upright");
  std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  Eigen::VectorXd tau0 = ComputeHoldingTorque(m, robot.data(), qpos0, feet).tau;
  Eigen::MatrixXd phi0 = ComputeConstrainedDynamics(m, robot.data(), qpos0,
                                                    Eigen::VectorXd::Zero(38), feet).Phi;
  ModeBasis basis = SelectModes(phi0, 8, ModeSelection::kSmallestSigma);
  Eigen::MatrixXd reference = AnalyticG(Linearize(m, robot.data(), qpos0, tau0, feet, 1e-6),
                                        basis);
  for (double epsilon : {1e-5, 1e-7}) {
    Eigen::MatrixXd g = AnalyticG(Linearize(m, robot.data(), qpos0, tau0, feet, epsilon), basis);
    // truncation error ~ε² and round-off ~1e-16/ε stay below 1e-6 across 1e-7..1e-5
    EXPECT_LE((g - reference).norm(), 1e-6 * reference.norm()) << "epsilon " << epsilon;
  }
  // a step far too large visibly moves it: the test can tell
  Eigen::MatrixXd coarse = AnalyticG(Linearize(m, robot.data(), qpos0, tau0, feet, 1e-1), basis);
  EXPECT_GE((coarse - reference).norm(), 1e-4 * reference.norm());
}

TEST(LinearizationTest, GammaAndLambdaHaveTheModelSize) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  Eigen::VectorXd qpos0 = robot.PoseQpos("upright");
  std::vector<int> feet = robot.BodyIds({"left_foot"});
  Linearization lin = Linearize(robot.model(), robot.data(), qpos0, Eigen::VectorXd::Zero(32),
                                feet);
  EXPECT_EQ(lin.Gamma.rows(), 38);
  EXPECT_EQ(lin.Gamma.cols(), 38);
  EXPECT_TRUE(lin.Gamma.allFinite());
  // an undamped robot: φ is quadratic in θ̇, so Λ = ∂φ/∂θ̇ vanishes at θ̇ = 0
  EXPECT_LE(lin.Lambda.norm(), 1e-6);
}

}  // namespace
}  // namespace hbal
