// robot A's terms at its upright pose, both feet, against those made under mujoco 2.2.2
// (tests/control/data/upright_terms.json): Φ (eq. 7), τ₀ (eq. 8) and the k = 5 lqr gain of the
// default weights. under 2.2.2 the same to round-off; under mujoco 3 they must agree to 1e-9
// (docs/results.md#mujoco-22-and-35-side-by-side): the two read M's factor and the actuator
// moments from different layouts (src/model/mujoco_compat.h), the numbers are the model's.
// HBAL_WRITE_UPRIGHT_TERMS=FILE writes the terms of this build to FILE instead.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "control/balance_controller.h"
#include "control/control_defaults.h"
#include "control/lqr.h"
#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/robot.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

nlohmann::json ToJson(const Eigen::MatrixXd& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    std::vector<double> row(matrix.cols());
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) row[j] = matrix(i, j);
    rows.push_back(row);
  }
  return rows;
}

Eigen::MatrixXd FromJson(const nlohmann::json& rows) {
  Eigen::MatrixXd matrix(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) matrix(i, j) = rows[i][j].get<double>();
  }
  return matrix;
}

// max |a − b| over max |b|: the difference relative to the term's scale
double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(MujocoVersionsTest, UprightTermsAreThoseOfMujoco222) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  const Eigen::VectorXd qpos = robot.PoseQpos("upright");
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const ConstrainedDynamics dyn = ComputeConstrainedDynamics(
      m, robot.data(), qpos, Eigen::VectorXd::Zero(m->nv), feet, DynamicsTerms::kAll);
  const Eigen::VectorXd tau0 = ComputeHoldingTorque(m, robot.data(), qpos, feet).tau;
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = 5;
  const ReducedModel model = DeriveReducedModel(robot, qpos, options);
  const ControlParameters parameters;
  const Eigen::MatrixXd k =
      LinearQuadraticRegulator(model.A, model.B, LqrStateWeight(parameters, model.k),
                               LqrInputWeight(parameters, model.k)).K;
  if (const char* out = std::getenv("HBAL_WRITE_UPRIGHT_TERMS")) {
    nlohmann::json json = {{"mujoco_version", mj_versionString()}, {"Phi", ToJson(dyn.Phi)},
                           {"tau0", ToJson(tau0)}, {"K", ToJson(k)}};
    std::ofstream(out) << json.dump(1) << "\n";
    GTEST_SKIP() << "wrote " << out;
  }
  std::ifstream file(testing::RepoPath("tests/control/data/upright_terms.json"));
  ASSERT_TRUE(file.good());
  const nlohmann::json reference = nlohmann::json::parse(file);
  ASSERT_EQ(reference.at("mujoco_version"), "2.2.2");
  const Eigen::MatrixXd phi = FromJson(reference.at("Phi")), tau = FromJson(reference.at("tau0")),
                        gain = FromJson(reference.at("K"));
  ASSERT_EQ(phi.rows(), dyn.Phi.rows());
  ASSERT_EQ(tau.rows(), tau0.rows());
  ASSERT_EQ(gain.rows(), k.rows());
  ASSERT_EQ(gain.cols(), k.cols());
  const double phi_difference = RelativeDifference(dyn.Phi, phi);
  const double tau_difference = RelativeDifference(tau0, tau);
  const double gain_difference = RelativeDifference(k, gain);
  std::printf("mujoco %s against 2.2.2, max |difference| / max |term|: Phi %.3g, tau0 %.3g, "
              "K %.3g\n", mj_versionString(), phi_difference, tau_difference, gain_difference);
  EXPECT_LE(phi_difference, 1e-9);
  EXPECT_LE(tau_difference, 1e-9);
  EXPECT_LE(gain_difference, 1e-9);
}

}  // namespace
}  // namespace hbal
