#include "control/linear_mpc.h"

#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/balance_controller.h"
#include "control/contact_limits.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "qp/active_set_qp_solver.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the k = 5 double-support model of the humanoid at upright, its lqr (the paper's weights) and
// contact limits, derived once for the suite
class LinearMpcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new Robot(Robot::Load(testing::HumanoidPath()));
    DeriveOptions options;
    options.contacts = {"left_foot", "right_foot"};
    options.order = 5;
    model_ = new ReducedModel(DeriveReducedModel(*robot_, robot_->PoseQpos("upright"), options));
    const ControlParameters p;
    Q_ = new Eigen::MatrixXd(LqrStateWeight(p, 5));
    R_ = new Eigen::MatrixXd(LqrInputWeight(p, 5));
    lqr_ = new LinearQuadraticRegulatorResult(
        LinearQuadraticRegulator(model_->A, model_->B, *Q_, *R_));
    MjDataPtr data = robot_->MakeData();
    limits_ = new ContactLimits(
        LinearizeContactLimits(robot_->model(), data.get(), *model_, ContactLimitOptions()));
  }
  static void TearDownTestSuite() {
    delete limits_;
    delete lqr_;
    delete R_;
    delete Q_;
    delete model_;
    delete robot_;
  }
  static LinearMpc MakeMpc(const MpcParameters& p = MpcParameters()) {
    return LinearMpc(model_->A, model_->B, *lqr_, *R_, *limits_, p);
  }
  // a state the lqr's input takes out of the limits: leaning and falling forward (q₁, q̇₁)
  static Eigen::VectorXd Falling() {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
    x[0] = 0.05;
    x[5] = 0.5;
    return x;
  }

  static Robot* robot_;
  static ReducedModel* model_;
  static Eigen::MatrixXd *Q_, *R_;
  static LinearQuadraticRegulatorResult* lqr_;
  static ContactLimits* limits_;
};
Robot* LinearMpcTest::robot_ = nullptr;
ReducedModel* LinearMpcTest::model_ = nullptr;
Eigen::MatrixXd* LinearMpcTest::Q_ = nullptr;
Eigen::MatrixXd* LinearMpcTest::R_ = nullptr;
LinearQuadraticRegulatorResult* LinearMpcTest::lqr_ = nullptr;
ContactLimits* LinearMpcTest::limits_ = nullptr;

TEST_F(LinearMpcTest, WithNoLimitActiveTheFirstInputIsTheLqrs) {
  // small states, each limit far away: c = 0 is the minimiser, so u = −Kx to rounding (|K x| is
  // ~1e-1 here; 1e-12 absolute is far below any correction the qp would make)
  LinearMpc mpc = MakeMpc();
  std::mt19937 random(7);
  std::normal_distribution<double> normal(0, 1e-3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(10);
    for (int i = 0; i < 10; ++i) x[i] = normal(random);
    const MpcStep step = mpc.Solve(x);
    ASSERT_EQ(step.status, QpStatus::kSolved);
    EXPECT_FALSE(step.fallback);
    EXPECT_EQ(step.active, 0);
    EXPECT_LT((step.u + lqr_->K * x).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_EQ(mpc.fallbacks(), 0);
  EXPECT_EQ(mpc.solves(), 20);
  EXPECT_EQ(mpc.constrained(), 0);
}

TEST_F(LinearMpcTest, ItsCostIsTheLqrCostOfTheWholePlan) {
  // the premise of the condensed qp: with u = −Kx + c, the lqr's cost over the horizon plus
  // x(T)ᵀP x(T) is x₀ᵀP x₀ + ∫cᵀRc. the cost integrated exactly (van loan: ∫ exp(Fᵀs) W
  // exp(Fs) ds from one matrix exponential) for random corrections; 1e-9 relative is rounding
  // in the exponentials of a 15 x 15 system, a wrong P or K is off by order one
  MpcParameters p;
  p.horizon = 0.4;
  p.dt = 0.02;
  p.moves = 5;
  LinearMpc mpc = MakeMpc(p);
  const int n = 10, k = 5;
  const Eigen::MatrixXd& K = lqr_->K;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n + k, n + k);
  F.topLeftCorner(n, n) = model_->A - model_->B * K;
  F.topRightCorner(n, k) = model_->B;
  Eigen::MatrixXd W(n + k, n + k);
  W << *Q_ + K.transpose() * *R_ * K, -K.transpose() * *R_, -*R_ * K, *R_;
  Eigen::MatrixXd loan = Eigen::MatrixXd::Zero(2 * (n + k), 2 * (n + k));
  loan.topLeftCorner(n + k, n + k) = -F.transpose() * p.dt;
  loan.topRightCorner(n + k, n + k) = W * p.dt;
  loan.bottomRightCorner(n + k, n + k) = F * p.dt;
  const Eigen::MatrixXd e = loan.exp();
  const Eigen::MatrixXd stage =
      e.bottomRightCorner(n + k, n + k).transpose() * e.topRightCorner(n + k, n + k);

  std::mt19937 random(3);
  std::normal_distribution<double> normal(0, 1);
  Eigen::VectorXd x0(n), c(k * p.moves);
  for (int i = 0; i < n; ++i) x0[i] = 0.01 * normal(random);
  for (int i = 0; i < c.size(); ++i) c[i] = 5 * normal(random);
  const Eigen::MatrixXd states = mpc.Predict(x0, c);
  double integrated = 0, corrections = 0;
  for (int j = 0; j < mpc.stages(); ++j) {
    Eigen::VectorXd z(n + k);
    z << states.col(j), c.segment(k * mpc.Block(j), k);
    integrated += z.dot(stage * z);
    corrections += p.dt * c.segment(k * mpc.Block(j), k).dot(*R_ * c.segment(k * mpc.Block(j), k));
  }
  const Eigen::VectorXd end = states.col(mpc.stages());
  integrated += end.dot(lqr_->S * end);
  const double identity = x0.dot(lqr_->S * x0) + corrections;
  EXPECT_NEAR(integrated, identity, 1e-9 * identity);
  // and the qp's objective is that ∫cᵀRc (½cᵀHc with H = 2 dt R per stage)
  EXPECT_NEAR(mpc.qp().Objective(c), corrections, 1e-12 * corrections);
}

TEST_F(LinearMpcTest, WithLimitsActiveThePlanMeetsThemAtEveryStage) {
  LinearMpc mpc = MakeMpc();
  const Eigen::VectorXd x = Falling();
  const Eigen::VectorXd u_lqr = -lqr_->K * x;
  // the lqr's own input breaks a limit here (the cop past the toes)
  const Eigen::VectorXd lqr_slack = limits_->h - limits_->Gx * x - limits_->Gu * u_lqr;
  ASSERT_LT(lqr_slack.minCoeff(), -1.0);
  const MpcStep step = mpc.Solve(x);
  ASSERT_EQ(step.status, QpStatus::kSolved);
  EXPECT_GT(step.active, 0);
  EXPECT_EQ(mpc.constrained(), 1);
  EXPECT_GT((step.u - u_lqr).norm(), 1.0);
  // every stage's state and input within every limit, to the qp's tolerance (1e-9 of the
  // largest right-hand side, ~600 N: 1e-6; the rows are in N and N·m)
  const Eigen::MatrixXd states = mpc.Predict(x, step.c);
  for (int j = 0; j < mpc.stages(); ++j) {
    const Eigen::VectorXd xj = states.col(j);
    const Eigen::VectorXd uj = -lqr_->K * xj + step.c.segment(5 * mpc.Block(j), 5);
    const Eigen::VectorXd slack = limits_->h - limits_->Gx * xj - limits_->Gu * uj;
    EXPECT_GT(slack.minCoeff(), -1e-6) << "stage " << j;
  }
  // stage 0 is the input applied now
  EXPECT_LT((step.u - (u_lqr + step.c.head(5))).norm(), 1e-12);
}

TEST_F(LinearMpcTest, AWarmStartFromTheSameStateTakesNoDualStep) {
  LinearMpc mpc = MakeMpc();
  const MpcStep cold = mpc.Solve(Falling());
  const MpcStep warm = mpc.Solve(Falling());
  ASSERT_EQ(warm.status, QpStatus::kSolved);
  EXPECT_GT(cold.iterations, 0);
  EXPECT_EQ(warm.iterations, 0);
  // the same unique minimiser either way (1e-9: rounding of a different factorisation order)
  EXPECT_LT((warm.u - cold.u).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(LinearMpcTest, AnInfeasiblePlanFallsBackToTheLqrAndIsCounted) {
  // a normal force above the robot's weight is no plan at all: u = −Kx and one fallback
  ContactLimitOptions options;
  options.min_normal_force = 2e3;
  MjDataPtr data = robot_->MakeData();
  LinearMpc mpc(model_->A, model_->B, *lqr_, *R_,
                LinearizeContactLimits(robot_->model(), data.get(), *model_, options),
                MpcParameters());
  const Eigen::VectorXd x = Falling();
  const MpcStep step = mpc.Solve(x);
  EXPECT_NE(step.status, QpStatus::kSolved);
  EXPECT_TRUE(step.fallback);
  EXPECT_EQ(step.u, Eigen::VectorXd(-lqr_->K * x));
  EXPECT_EQ(mpc.fallbacks(), 1);
}

TEST_F(LinearMpcTest, BadParametersAreErrors) {
  MpcParameters p;
  p.moves = 26;  // 25 stages
  EXPECT_THROW(MakeMpc(p), Error);
  p = MpcParameters();
  p.dt = 0;
  EXPECT_THROW(MakeMpc(p), Error);
  p = MpcParameters();
  p.horizon = 0.001;
  EXPECT_THROW(MakeMpc(p), Error);
}

TEST_F(LinearMpcTest, TheBalanceControllerAtRestGivesTheLqrsInput) {
  // controller: mpc at the nominal pose at rest: u* = −K x̂ to rounding, no fallback
  ControlParameters parameters;
  parameters.controller = "mpc";
  BalanceController controller(*robot_, *model_, parameters,
                               std::make_unique<ActiveSetQpSolver>());
  ASSERT_NE(controller.mpc(), nullptr);
  MjDataPtr data = robot_->MakeData();
  const Eigen::VectorXd qpos = model_->qpos0;
  mju_copy(data->qpos, qpos.data(), robot_->model()->nq);
  controller.Reset(data.get());
  const ControlStep step = controller.Step(data.get());
  EXPECT_FALSE(step.mpc_fallback);
  EXPECT_LT((step.u_star + lqr_->K * step.x_hat).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(controller.mpc_fallbacks(), 0);
  parameters.controller = "pid";
  EXPECT_THROW(BalanceController(*robot_, *model_, parameters,
                                 std::make_unique<ActiveSetQpSolver>()),
               Error);
}

}  // namespace
}  // namespace hbal
