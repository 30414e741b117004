#include "control/balance_controller.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "allocation_count.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "qp/active_set_qp_solver.h"
#include "reduction/reduced_model.h"
#include "test_paths.h"

namespace hbal {
namespace {

TEST(LqrWeightsTest, ScalarsFillEveryModeAndListsGiveOneEach) {
  ControlParameters p;  // the paper's: Q = diag(100, 1e-3), R = 1e-2
  Eigen::MatrixXd q = LqrStateWeight(p, 3);
  Eigen::VectorXd expected(6);
  expected << 100, 100, 100, 1e-3, 1e-3, 1e-3;
  EXPECT_EQ(q, Eigen::MatrixXd(expected.asDiagonal()));
  EXPECT_EQ(LqrInputWeight(p, 3), Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 3) * 1e-2));

  p.q_weights = {1, 2, 3};
  p.r_weights = {4, 5, 6};
  expected << 1, 2, 3, 1e-3, 1e-3, 1e-3;
  EXPECT_EQ(LqrStateWeight(p, 3), Eigen::MatrixXd(expected.asDiagonal()));
  EXPECT_EQ(LqrInputWeight(p, 3), Eigen::MatrixXd(Eigen::Vector3d(4, 5, 6).asDiagonal()));
}

TEST(LqrWeightsTest, AListOfTheWrongLengthIsAnError) {
  ControlParameters p;
  p.qdot_weights = {1, 2};
  EXPECT_THROW(LqrStateWeight(p, 3), Error);
  p.qdot_weights.clear();
  p.r_weights = {1, 2, 3, 4};
  EXPECT_THROW(LqrInputWeight(p, 3), Error);
}

// the active set, or a failure on demand: a failed qp must leave the last good torques applied
class SwitchableSolver : public QpSolver {
 public:
  std::string name() const override { return "switchable"; }
  QpSolution Solve(const QuadraticProgram& qp) override {
    if (fail) return QpSolution{};  // kFailed
    return inner_.Solve(qp);
  }
  bool fail = false;

 private:
  ActiveSetQpSolver inner_;
};

// the k = 5 double-support model of the humanoid at upright, derived once for the suite
class BalanceControllerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new Robot(Robot::Load(testing::HumanoidPath()));
    DeriveOptions options;
    options.contacts = {"left_foot", "right_foot"};
    options.order = 5;
    model_ = new ReducedModel(DeriveReducedModel(*robot_, robot_->PoseQpos("upright"), options));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete robot_;
  }
  BalanceControllerTest() : data_(robot_->MakeData()) {}

  // the measured state: the nominal pose moved by δθ = Û q, at joint velocities Û q̇
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
    const mjModel* m = robot_->model();
    const Eigen::VectorXd qpos = model_->FullPose(m, q);
    const Eigen::VectorXd qvel = model_->U * qdot;
    mju_copy(data_->qpos, qpos.data(), m->nq);
    mju_copy(data_->qvel, qvel.data(), m->nv);
  }
  BalanceController MakeController(std::unique_ptr<QpSolver> solver,
                                   const ControlParameters& parameters = ControlParameters()) {
    return BalanceController(*robot_, *model_, parameters, std::move(solver));
  }
  // one step at the nominal pose at rest, with the contact-force weight W_c
  ControlStep StepAtRest(double w_c) {
    ControlParameters parameters;
    parameters.w_c = w_c;
    BalanceController controller =
        MakeController(std::make_unique<ActiveSetQpSolver>(), parameters);
    SetState(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5));
    controller.Reset(data_.get());
    return controller.Step(data_.get());
  }
  // from upright at rest, ticks as the run loop makes them: mj_step1, tick(i, d) (which sets
  // the torques), mj_step2, with 150 N at the chest from tick 50 to 150 (robot A survives it:
  // docs/results.md), so that the qp's active set changes from tick to tick
  void RunPushedTicks(int ticks, const std::function<void(int, mjData*)>& tick) {
    const mjModel* m = robot_->model();
    mjData* d = data_.get();
    mju_copy(d->qpos, robot_->PoseQpos("upright").data(), m->nq);
    mj_forward(m, d);
    const int chest = robot_->BodyId("chest");
    for (int i = 0; i < ticks; ++i) {
      mj_step1(m, d);
      tick(i, d);
      d->xfrc_applied[6 * chest] = i >= 50 && i < 150 ? 150.0 : 0.0;
      mj_step2(m, d);
    }
  }

  static Robot* robot_;
  static ReducedModel* model_;
  MjDataPtr data_;
};

Robot* BalanceControllerTest::robot_ = nullptr;
ReducedModel* BalanceControllerTest::model_ = nullptr;

// Σ f over the step's corner forces, N
Eigen::Vector3d TotalForce(const ControlStep& step) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int c = 0; c < step.corner_forces.size() / 3; ++c) {
    total += step.corner_forces.segment<3>(3 * c);
  }
  return total;
}

TEST_F(BalanceControllerTest, AtTheNominalPoseAtRestItAppliesTheHoldingTorque) {
  const double scale = model_->tau0.lpNorm<Eigen::Infinity>();
  EXPECT_GT(scale, 10.0);  // the hips and ankles hold ~60 kg: not a vacuous comparison
  const ControlStep paper = StepAtRest(1e-3), small = StepAtRest(1e-5), free = StepAtRest(1e-7);
  ASSERT_EQ(paper.status, QpStatus::kSolved);
  ASSERT_EQ(small.status, QpStatus::kSolved);
  ASSERT_EQ(free.status, QpStatus::kSolved);
  // q = 0 and q̇ = 0: nothing for the lqr or eq. (31) to correct
  EXPECT_LE(paper.y.norm(), 1e-12);
  EXPECT_LE(paper.u_star.norm(), 1e-12);
  // with u* = 0 and θ̈* = 0 the qp's minimiser holds the pose, τ = τ₀ of eq. (8), but for
  // the force cost ½W_c|f|²: it buys smaller forces with a small θ̈ (cost ½W_a|θ̈|²), a shift
  // linear in W_c. at W_c = 1e-7 that is 1.8e-6 N·m (measured; below 1e-7 the qp's rounding,
  // ~2e-5 N·m, takes over): τ = τ₀ to 1e-6 of max |τ₀| (1.4e-5 N·m)
  auto shift = [&](const ControlStep& step) {
    return (step.tau - model_->tau0).lpNorm<Eigen::Infinity>();
  };
  EXPECT_LE(shift(free), 1e-6 * scale) << (free.tau - model_->tau0).transpose();
  EXPECT_LE(free.u_applied.norm(), 1e-6 * scale);
  // the paper's W_c = 1e-3 shifts τ by 0.018 N·m (1.2e-3 of max |τ₀|): under 1 %, and it is
  // the force cost's doing: a hundredth of W_c gives a hundredth of the shift (measured
  // 101.3; 5 % allowed for the second-order terms)
  EXPECT_LE(shift(paper), 0.01 * scale);
  EXPECT_NEAR(shift(paper) / shift(small), 100.0, 5.0);
}

TEST_F(BalanceControllerTest, AtRestTheExpectedContactForcesCarryTheWeight) {
  const double weight = robot_->TotalMass() * 9.81;
  const ControlStep free = StepAtRest(1e-7), paper = StepAtRest(1e-3);
  ASSERT_EQ(free.status, QpStatus::kSolved);
  ASSERT_EQ(free.corner_forces.size(), 2 * 4 * 3);
  // with θ̈ = 0 the base rows of eq. (4) say Σ f = m g: Σ f_z = m g and no horizontal force. at
  // W_c = 1e-7 the force cost's θ̈ (above) leaves 2.6e-5 N: 1e-6 of m g (5.9e-4 N) allowed
  const Eigen::Vector3d total = TotalForce(free);
  EXPECT_NEAR(total.z(), weight, 1e-6 * weight);
  EXPECT_NEAR(total.x(), 0, 1e-6 * weight);
  EXPECT_NEAR(total.y(), 0, 1e-6 * weight);
  // the per-foot summary says the same, and the keyframe is mirrored left-right: half each
  ASSERT_EQ(free.expected_fz.size(), 2);
  EXPECT_NEAR(free.expected_fz.sum(), weight, 1e-6 * weight);
  EXPECT_NEAR(free.expected_fz[0], 0.5 * weight, 1e-6 * weight);
  // at the paper's W_c the force cost takes a little off (the com accelerates down by
  // m g − Σ f_z over m): measured 0.26 N, 4.5e-4 of m g; 1e-3 of m g allowed
  EXPECT_NEAR(TotalForce(paper).z(), weight, 1e-3 * weight);
  EXPECT_LT(TotalForce(paper).z(), weight);  // less force, never more
  // every corner pushes (f_z ≥ 0, the qp's bound, to its tolerance) and each cop lies under its
  // own sole: the feet's centre lines are y = ±0.09 m, the soles 0.05 m half wide
  for (int c = 0; c < 8; ++c) EXPECT_GE(free.corner_forces[3 * c + 2], -1e-9);
  EXPECT_NEAR(free.expected_cop(0, 1), 0.09, 0.05);
  EXPECT_NEAR(free.expected_cop(1, 1), -0.09, 0.05);
}

// the dynamics read from a measured mjData whose stages are done at its state (mj_step1 before the
// control is set, as a loop sharing its kinematics would call it) give the torques of the
// dynamics redone on the controller's own data, step after step of a simulation: to the bit
// where mj_step1 leaves qpos as it was, else to round-off (mj_fwdPosition renormalises the base
// quaternion in qpos after its kinematics, so redoing them from that qpos moves them by an ulp:
// 1e-9 of the largest torque allowed, 1.5e-12 measured)
TEST_F(BalanceControllerTest, ForwardedMeasurementsGiveTheSameTorques) {
  const mjModel* m = robot_->model();
  BalanceController redone = MakeController(std::make_unique<ActiveSetQpSolver>());
  BalanceController shared = MakeController(std::make_unique<ActiveSetQpSolver>());
  Eigen::VectorXd q(5), qdot(5);
  q << 0.02, -0.01, 0.005, 0.0, 0.003;
  qdot << 0.05, 0.02, 0.0, -0.01, 0.0;
  SetState(q, qdot);
  MjDataPtr copy = robot_->MakeData();
  redone.Reset(data_.get());
  shared.Reset(data_.get());
  int same = 0;
  double worst = 0;
  for (int i = 0; i < 50; ++i) {
    std::vector<double> before(data_->qpos, data_->qpos + m->nq);
    mj_step1(m, data_.get());
    const bool unchanged = std::equal(before.begin(), before.end(), data_->qpos);
    // the same state in a second mjData, with only qpos and qvel set
    mju_copy(copy->qpos, data_->qpos, m->nq);
    mju_copy(copy->qvel, data_->qvel, m->nv);
    const ControlStep a = redone.Step(copy.get());
    const ControlStep b = shared.Step(data_.get(), true);
    ASSERT_EQ(a.status, QpStatus::kSolved);
    ASSERT_EQ(b.status, QpStatus::kSolved);
    const double difference = (a.tau - b.tau).cwiseAbs().maxCoeff();
    worst = std::max(worst, difference / a.tau.cwiseAbs().maxCoeff());
    if (unchanged && i == 0) {
      EXPECT_EQ(difference, 0.0);
      EXPECT_TRUE(a.corner_forces == b.corner_forces);
    }
    same += difference == 0;
    mju_copy(data_->ctrl, b.tau.data(), m->nu);
    mj_step2(m, data_.get());
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(same, 0);
}

TEST_F(BalanceControllerTest, APerturbedStateGivesTheLqrInputOfTheMeasuredState) {
  BalanceController controller = MakeController(std::make_unique<ActiveSetQpSolver>());
  Eigen::VectorXd q(5), qdot(5);
  q << 0.02, -0.01, 0.005, 0.0, 0.003;
  qdot << 0.05, 0.02, 0.0, -0.01, 0.0;
  SetState(q, qdot);
  controller.Reset(data_.get());
  const ControlStep step = controller.Step(data_.get());
  ASSERT_EQ(step.status, QpStatus::kSolved);
  // eq. (16) recovers q (ÛᵀÛ = 1; the pose is exactly θ₀ ⊕ Ûq): round-off
  EXPECT_LE((step.y - q).norm(), 1e-12);
  // the observer starts at the measured (q, Ûᵀθ̇); its first correction sees zero innovation,
  // so x̂ = (q, q̇) and u* = −K (q, q̇) with K of an lqr solved here, independently of the
  // controller's (the same care, solved again: its 1e-9 residual bounds the difference)
  Eigen::VectorXd x(10);
  x << q, qdot;
  const LinearQuadraticRegulatorResult lqr = LinearQuadraticRegulator(
      model_->A, model_->B, LqrStateWeight(ControlParameters(), 5),
      LqrInputWeight(ControlParameters(), 5));
  EXPECT_LE((step.x_hat - x).norm(), 1e-12);
  const Eigen::VectorXd expected = -lqr.K * x;
  EXPECT_GT(expected.norm(), 1.0);  // a real correction, N·m-sized
  EXPECT_LE((step.u_star - expected).norm(), 1e-6 * expected.norm());
  // it pushes back: the lqr's input opposes the displacement of the unstable lean mode
  EXPECT_LT(step.u_star[0] * q[0], 0);
  // and the qp delivers it: the applied u = ÛᵀSᵀ(τ − τ₀) tracks u* (W_u = 1 against W_a = 1
  // on eq. (31)'s θ̈*, which pulls elsewhere): measured 3.5 % of |u*| off, 10 % allowed
  EXPECT_LE((step.u_applied - step.u_star).norm(), 0.1 * step.u_star.norm())
      << step.u_applied.transpose() << " vs " << step.u_star.transpose();
  EXPECT_LE((step.u_applied - model_->ReducedInput(step.tau - model_->tau0)).norm(), 1e-12);
}

TEST_F(BalanceControllerTest, AFailedSolveKeepsTheLastGoodTorques) {
  auto solver = std::make_unique<SwitchableSolver>();
  SwitchableSolver* switchable = solver.get();
  BalanceController controller = MakeController(std::move(solver));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q[0] = 0.01;
  SetState(q, Eigen::VectorXd::Zero(5));
  controller.Reset(data_.get());
  const ControlStep good = controller.Step(data_.get());
  ASSERT_EQ(good.status, QpStatus::kSolved);
  EXPECT_EQ(controller.failed_solves(), 0);

  // another state, where a solved qp would give other torques, and the solver fails
  q[0] = -0.02;
  q[1] = 0.01;
  SetState(q, Eigen::VectorXd::Zero(5));
  switchable->fail = true;
  const ControlStep failed = controller.Step(data_.get());
  EXPECT_EQ(failed.status, QpStatus::kFailed);
  EXPECT_EQ(controller.failed_solves(), 1);
  // exactly the torques of the last solved step, and no expected forces
  EXPECT_EQ(failed.tau, good.tau);
  EXPECT_EQ(failed.corner_forces.size(), 0);
  ASSERT_EQ(failed.expected_fz.size(), 2);
  EXPECT_TRUE(std::isnan(failed.expected_fz[0]) && std::isnan(failed.expected_fz[1]));
  EXPECT_TRUE(failed.expected_cop.array().isNaN().all());
  // the lqr still ran on the new state, and the observer is told the torque actually applied
  EXPECT_GT((failed.u_star - good.u_star).norm(), 0.1);
  EXPECT_LE((failed.u_applied - model_->ReducedInput(good.tau - model_->tau0)).norm(), 1e-12);

  // a second failure still holds them; the next success replaces them
  const ControlStep again = controller.Step(data_.get());
  EXPECT_EQ(again.tau, good.tau);
  EXPECT_EQ(controller.failed_solves(), 2);
  switchable->fail = false;
  const ControlStep recovered = controller.Step(data_.get());
  ASSERT_EQ(recovered.status, QpStatus::kSolved);
  EXPECT_GT((recovered.tau - good.tau).lpNorm<Eigen::Infinity>(), 0.1);
  EXPECT_EQ(controller.failed_solves(), 2);
}

TEST_F(BalanceControllerTest, AFailureOnTheFirstStepAppliesTheHoldingTorque) {
  auto solver = std::make_unique<SwitchableSolver>();
  solver->fail = true;
  BalanceController controller = MakeController(std::move(solver));
  SetState(Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5));
  controller.Reset(data_.get());
  // no good torques yet: the holding torque τ₀ of the model, not zeros
  const ControlStep step = controller.Step(data_.get());
  EXPECT_EQ(step.status, QpStatus::kFailed);
  EXPECT_EQ(step.tau, model_->tau0);
}

// the tick into a kept ControlStep makes no heap allocation once its buffers are sized (issue
// 21; this binary counts its allocations: tests/allocation_count.cc): the first 50 ticks (before
// the push) size them, the 350 through the push and after are counted: exactly none, the claim
TEST_F(BalanceControllerTest, AKeptStepAllocatesNothingThroughAPush) {
  BalanceController controller = MakeController(std::make_unique<ActiveSetQpSolver>());
  ControlStep step;
  long counted = 0;
  int solved = 0;
  RunPushedTicks(400, [&](int i, mjData* d) {
    if (i == 0) controller.Reset(d);
    const long before = AllocationCount();
    controller.Step(d, /*forwarded=*/true, &step);
    if (i >= 50) counted += AllocationCount() - before;
    solved += step.status == QpStatus::kSolved;
    mju_copy(d->ctrl, step.tau.data(), robot_->model()->nu);
  });
  EXPECT_EQ(counted, 0);
  EXPECT_EQ(solved, 400);
}

// one controller steps into a kept ControlStep, its twin returns a fresh one each tick: the
// buffers carried from tick to tick change no number, to the bit
TEST_F(BalanceControllerTest, AKeptStepGivesTheNumbersOfAFreshOne) {
  BalanceController kept = MakeController(std::make_unique<ActiveSetQpSolver>());
  BalanceController fresh = MakeController(std::make_unique<ActiveSetQpSolver>());
  ControlStep step;
  int differing = 0;
  RunPushedTicks(300, [&](int i, mjData* d) {
    if (i == 0) {
      kept.Reset(d);
      fresh.Reset(d);
    }
    kept.Step(d, /*forwarded=*/true, &step);
    const ControlStep other = fresh.Step(d, /*forwarded=*/true);
    differing += !(step.tau == other.tau && step.corner_forces == other.corner_forces &&
                   step.x_hat == other.x_hat && step.u_applied == other.u_applied &&
                   step.expected_fz == other.expected_fz && step.status == other.status);
    mju_copy(d->ctrl, step.tau.data(), robot_->model()->nu);
  });
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace hbal
