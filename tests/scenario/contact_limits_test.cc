// the reduced model's contact limits (control/contact_limits.h) against the torque qp of the
// first 0.3 s of the paper's shoulder push (scenarios/push_shoulder_k5.yaml): the qps are
// recorded with the controller's log (BalanceController::set_qp_log) while the controller is
// replayed on the run's states, as bench/shoulder_push.cc does. (here, not in tests/control:
// loading and running a scenario needs hbal_scenario.)
#include "control/contact_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "control/balance_controller.h"
#include "model/robot.h"
#include "reduction/reduced_model.h"
#include "model/support_polygon.h"
#include "scenario/run_setup.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"
#include "test_paths.h"

namespace hbal {
namespace {

struct ReplayedStep {
  Eigen::VectorXd x_hat, u_applied, u_star;
  Eigen::VectorXd qp_wrench;  // of the qp's corner forces, about the limits' origin
  std::vector<ContactSurface> soles;  // where the qp put its corner forces
  Eigen::VectorXd corner_forces;
  Eigen::VectorXd base_wrench;  // the base rows of eq. (4) at the state and the qp's θ̈
};

struct Replay {
  double weight = 0;                            // m g, N
  Eigen::Vector3d com0 = Eigen::Vector3d::Zero();  // the com at the nominal pose
  ReducedModel model;
  LinearQuadraticRegulatorResult lqr;
  Eigen::MatrixXd R;
  ContactLimits limits;
  std::vector<ReplayedStep> steps;
  std::vector<LoggedQp> qps;
};

Replay* Record(const std::string& path, double duration,
               const std::vector<std::string>& overrides = {}) {
    auto* out = new Replay;
    Scenario scenario = LoadScenario(path, overrides);
    scenario.duration = duration;
    scenario.solver_check = 0;
    std::vector<Eigen::VectorXd> qpos, qvel;
    RunCallbacks callbacks;
    callbacks.keep_trajectory = false;
    callbacks.on_step = [&](double, const mjModel* m, const mjData* d,
                            const std::vector<PushArrow>&) {
      qpos.push_back(Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
      qvel.push_back(Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv));
    };
    RunScenario(scenario, callbacks);

    RunSetup setup = BuildRunSetup(scenario);
    const mjModel* m = setup.robot.model();
    MjDataPtr data = setup.robot.MakeData();
    BalanceController& controller = setup.controllers[0];
    ContactLimitOptions options;
    options.friction = scenario.controllers[0].parameters.friction;
    out->limits = LinearizeContactLimits(m, data.get(), controller.model(), options);
    out->model = controller.model();
    out->weight = mj_getTotalmass(m) * -m->opt.gravity[2];
    mju_copy(data->qpos, out->model.qpos0.data(), m->nq);
    mj_forward(m, data.get());
    out->com0 = Eigen::Map<const Eigen::Vector3d>(data->subtree_com);
    out->lqr = controller.lqr();
    out->R = LqrInputWeight(scenario.controllers[0].parameters, controller.model().k);
    controller.set_qp_log(&out->qps);
    mju_copy(data->qpos, qpos[0].data(), m->nq);
    mju_copy(data->qvel, qvel[0].data(), m->nv);
    controller.Reset(data.get());
    for (size_t i = 0; i < qpos.size(); ++i) {
      mju_copy(data->qpos, qpos[i].data(), m->nq);
      mju_copy(data->qvel, qvel[i].data(), m->nv);
      ControlStep step = controller.Step(data.get());
      ReplayedStep r;
      r.x_hat = step.x_hat;
      r.u_applied = step.u_applied;
      r.u_star = step.u_star;
      MjDataPtr scratch = setup.robot.MakeData();
      r.soles = controller.surfaces();
      r.corner_forces = step.corner_forces;
      if (step.status == QpStatus::kSolved) {
        r.qp_wrench = CornerWrench(r.soles, step.corner_forces, out->limits.origin);
      }
      if (step.status == QpStatus::kSolved) {
        const Eigen::VectorXd qacc = out->qps.back().solution.x.head(m->nv);
        r.base_wrench = BaseWrench(m, scratch.get(), qpos[i], qvel[i], qacc, out->limits.origin);
      }
      out->steps.push_back(r);
    }
    return out;
}

const Replay& ShoulderPushReplay() {
  static const Replay* replay =
      Record(testing::RepoPath("scenarios/push_shoulder_k5.yaml"), 0.3);
  return *replay;
}

// the cop edges (rows of limits) on which the qp put all its load: every corner off that edge's
// line carries no vertical force (its f_z ≥ 0 bound active)
std::vector<int> QpActiveEdges(const ContactLimits& limits, const ReplayedStep& r) {
  std::vector<int> active;
  const int n = static_cast<int>(limits.polygon.size());
  double fz_total = 0;
  for (int c = 0; c < r.corner_forces.size() / 3; ++c) fz_total += r.corner_forces[3 * c + 2];
  for (int e = 0; e < n; ++e) {
    const Eigen::Vector2d v = limits.polygon[e], w = limits.polygon[(e + 1) % n];
    const Eigen::Vector2d normal = Eigen::Vector2d(w.y() - v.y(), v.x() - w.x()).normalized();
    double off_edge = 0;
    int c = 0;
    for (const ContactSurface& sole : r.soles) {
      for (const Eigen::Vector3d& point : sole.points) {
        const double distance = normal.dot(point.head<2>() - v);
        if (distance < -0.01) off_edge += r.corner_forces[3 * c + 2];
        ++c;
      }
    }
    if (off_edge <= 1e-6 * fz_total) active.push_back(e);
  }
  return active;
}

// agreement of the reduced limits with the qp over the recorded steps
struct Agreement {
  int steps = 0;
  int agree = 0;             // steps where the reduced model and the qp have the same active set
  int qp_active = 0;         // steps where the qp has a cop edge active
  int predicted_active = 0;  // steps where the reduced model has one within the tolerance
  int both_active = 0;       // steps where both have an active edge
  double cop_x_max = 0, cop_y_max = 0, cop_x_rms = 0, cop_y_rms = 0;  // m
  double fz_max = 0;  // relative
};

Agreement Measure(const Replay& replay, double tolerance) {
  const ContactLimits& limits = replay.limits;
  Agreement a;
  for (const ReplayedStep& s : replay.steps) {
    if (s.qp_wrench.size() == 0) continue;
    ++a.steps;
    const Eigen::VectorXd w = limits.Wrench(s.x_hat, s.u_applied);
    const Eigen::Vector2d error = CentreOfPressure(w, limits.origin) -
                                  CentreOfPressure(s.qp_wrench, limits.origin);
    a.cop_x_max = std::max(a.cop_x_max, std::abs(error.x()));
    a.cop_y_max = std::max(a.cop_y_max, std::abs(error.y()));
    a.cop_x_rms += error.x() * error.x();
    a.cop_y_rms += error.y() * error.y();
    a.fz_max = std::max(a.fz_max, std::abs(w[2] - s.qp_wrench[2]) / s.qp_wrench[2]);
    // the edges within the tolerance of the reduced cop against those the qp loads alone
    std::vector<int> predicted;
    const Eigen::VectorXd slack = limits.WrenchSlack(w) / w[2];
    int edge = 0;
    for (int r = 0; r < limits.wrench_rows(); ++r) {
      if (limits.kinds[r] != ContactLimitKind::kCop) continue;
      if (slack[r] <= tolerance) predicted.push_back(edge);
      ++edge;
    }
    const std::vector<int> actual = QpActiveEdges(limits, s);
    a.agree += predicted == actual;
    a.qp_active += !actual.empty();
    a.predicted_active += !predicted.empty();
    a.both_active += !actual.empty() && !predicted.empty();
  }
  a.cop_x_rms = std::sqrt(a.cop_x_rms / a.steps);
  a.cop_y_rms = std::sqrt(a.cop_y_rms / a.steps);
  return a;
}

TEST(ContactLimitsTest, TheNominalWrenchIsTheWeightUnderTheCom) {
  const Replay& replay = ShoulderPushReplay();
  const ContactLimits& limits = replay.limits;
  // at rest the base rows of eq. (4) are gravity alone: F = (0, 0, m g), the cop under the com
  // (rounding in m g ≈ 589 N and the finite sums: 1e-9 relative)
  EXPECT_NEAR(limits.w0[0], 0, 1e-9 * replay.weight);
  EXPECT_NEAR(limits.w0[1], 0, 1e-9 * replay.weight);
  EXPECT_NEAR(limits.w0[2], replay.weight, 1e-9 * replay.weight);
  EXPECT_NEAR(limits.w0[5], 0, 1e-9 * replay.weight);
  const Eigen::Vector2d cop = CentreOfPressure(limits.w0, limits.origin);
  EXPECT_NEAR(cop.x(), replay.com0.x(), 1e-9);
  EXPECT_NEAR(cop.y(), replay.com0.y(), 1e-9);
  // the nominal state meets every limit: the soles' rectangle [-0.11, 0.11] x [-0.14, 0.14]
  ASSERT_EQ(limits.polygon.size(), 4u);
  EXPECT_GT(limits.h.minCoeff(), 0);
  EXPECT_EQ(limits.rows(), 1 + 4 + 4 + 2);
}

TEST(ContactLimitsTest, TheBaseRowsOfTheQpGiveItsCornerWrench) {
  // the qp's equation of motion is an equality: at its θ̈ the base rows of eq. (4) must give the
  // wrench of its corner forces, to its feasibility tolerance (1e-9 of the largest right-hand
  // side, ~600 N: 1e-6 N); a wrong frame for the rotational rows gives errors of ~50 N·m
  const Replay& replay = ShoulderPushReplay();
  double largest = 0;
  for (const ReplayedStep& s : replay.steps) {
    ASSERT_EQ(s.qp_wrench.size(), 6);
    largest = std::max(largest, (s.base_wrench - s.qp_wrench).cwiseAbs().maxCoeff());
  }
  std::printf("base rows against corner wrench: %.3g\n", largest);
  EXPECT_LT(largest, 1e-5);
}

TEST(ContactLimitsTest, TheReducedLimitsPredictTheQpsCopAndActiveEdges) {
  // the 300 qps of the first 0.3 s of the shoulder push (the push from 0.1 s to 0.2 s); the
  // reduced wrench at the observer's x̂ and the u of the applied torques against the wrench of
  // the qp's corner forces. what the reduced model leaves out (θ̈ outside the span of Û, which
  // θ̈* of eq. 31 asks for, and what is not linear in q) makes the difference
  const Replay& replay = ShoulderPushReplay();
  const double tolerance = 0.005;  // m: a cop edge counts as active within this of it
  const Agreement a = Measure(replay, tolerance);
  std::printf("steps %d, same active cop edges %d; qp active %d, predicted %d, both %d\n",
              a.steps, a.agree, a.qp_active, a.predicted_active, a.both_active);
  std::printf("cop error: x max %.4f rms %.4f m, y max %.4f rms %.4f m; fz %.4f relative\n",
              a.cop_x_max, a.cop_x_rms, a.cop_y_max, a.cop_y_rms, a.fz_max);
  ASSERT_EQ(a.steps, 300);
  // measured: the qp loads the toe edge alone on 72 steps (0.19 s - 0.26 s), the reduced cop is
  // within 5 mm of it on 96, 58 of those 72 among them; the same active set on 217 of 300 steps;
  // cop error x 6.0 mm max, 2.3 mm rms, y 43.5 mm max, 22.2 mm rms; f_z 3.9 %. the bounds are
  // these rounded up: a sign or frame error moves the cop by its own size (0.1 m)
  EXPECT_GE(a.qp_active, 60);
  EXPECT_GE(a.both_active, 0.75 * a.qp_active);
  EXPECT_GE(a.agree, 0.7 * a.steps);
  EXPECT_LT(a.cop_x_max, 0.01);
  EXPECT_LT(a.cop_x_rms, 0.004);
  EXPECT_LT(a.cop_y_max, 0.06);
  EXPECT_LT(a.cop_y_rms, 0.03);
  EXPECT_LT(a.fz_max, 0.05);
}

}  // namespace
}  // namespace hbal

namespace hbal {
namespace {

TEST(ContactLimitsTest, TorqueBoundsAreRowsOnTheLeastNormTorqueOfU) {
  // two bounded actuators (the upper side of the left ankle pitch, both of the knee): their
  // rows read lo ≤ τ₀ᵢ + Pᵢu ≤ hi with P = (ÛᵀSᵀ)⁺, whose τ gives u back (ÛᵀSᵀP = I, to 1e-12)
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  DeriveOptions derive;
  derive.contacts = {"left_foot", "right_foot"};
  derive.order = 5;
  const ReducedModel model = DeriveReducedModel(robot, robot.PoseQpos("upright"), derive);
  ContactLimitOptions options;
  const double inf = std::numeric_limits<double>::infinity();
  options.tau_lower = Eigen::VectorXd::Constant(m->nu, -inf);
  options.tau_upper = Eigen::VectorXd::Constant(m->nu, inf);
  const int ankle = mj_name2id(m, mjOBJ_ACTUATOR, "left_ankle_pitch");
  const int knee = mj_name2id(m, mjOBJ_ACTUATOR, "left_knee");
  options.tau_upper[ankle] = 30;
  options.tau_lower[knee] = -20;
  options.tau_upper[knee] = 50;
  MjDataPtr data = robot.MakeData();
  const ContactLimits plain = LinearizeContactLimits(m, data.get(), model, ContactLimitOptions());
  const ContactLimits limits = LinearizeContactLimits(m, data.get(), model, options);
  ASSERT_EQ(limits.rows(), plain.rows() + 3);
  const Eigen::MatrixXd p = model.input_map.completeOrthogonalDecomposition().pseudoInverse();
  EXPECT_LT((model.input_map * p - Eigen::MatrixXd::Identity(5, 5)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(5, -3, 4);
  const Eigen::VectorXd tau = model.tau0 + p * u;
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(10);
  const Eigen::VectorXd slack = limits.h - limits.Gx * x - limits.Gu * u;  // ≥ 0: within
  // in actuator order (the knee before the ankle), upper bound first
  ASSERT_LT(knee, ankle);
  const double expected[3] = {50 - tau[knee], tau[knee] + 20, 30 - tau[ankle]};
  const int actuator[3] = {knee, knee, ankle};
  int row = plain.rows();
  for (int i = 0; i < 3; ++i, ++row) {
    EXPECT_EQ(limits.kinds[row], ContactLimitKind::kTorque);
    EXPECT_EQ(limits.joints[row], actuator[i]);
    EXPECT_NEAR(slack[row], expected[i], 1e-9);
  }
}

}  // namespace
}  // namespace hbal
