#include "scenario/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/robot.h"
#include "model/support_polygon.h"
#include "model/tip_bound.h"
#include "model/util/error.h"
#include "scenario/report.h"
#include "scenario/scenario.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// the file lives only while it is read: a Scenario holds everything RunScenario needs
Scenario MakeScenario(const std::string& name, const std::string& body) {
  const testing::ScopedTempDir folder("simulation");
  return LoadScenario(folder.Write(
      name + ".yaml", "name: " + name + "\nrobot: " + testing::HumanoidPath() + "\n" + body));
}

const char* kController = R"(initial_pose: upright
controllers:
  - {nominal_pose: upright, contacts: [left_foot, right_foot], order: 2}
)";

// the k = 2 controller for `duration` s with one push at the chest from 0.1 s to 0.2 s;
// `push` holds its force and point, `rest` any further keys
Scenario ChestPush(const std::string& name, double duration, const std::string& push,
                   const std::string& rest = "") {
  return MakeScenario(name, "duration: " + std::to_string(duration) + "\n" + kController +
                                "pushes:\n  - {body: chest, start: 0.1, end: 0.2, " + push +
                                "}\n" + rest);
}

TEST(SimulationTest, PushActsForItsIntervalWithItsForce) {
  Scenario s = ChestPush("impulse", 0.25, "force: [200, 0, 0]");
  RunResult r = RunScenario(s);
  const Trajectory& t = r.trajectory;
  const int time = t.Column("time"), push = t.Column("push_x");
  ASSERT_GE(push, 0);
  double impulse = 0, first = -1, last = -1;
  for (const auto& row : t.rows) {
    impulse += row[push] * 1e-3;
    if (row[push] != 0 && first < 0) first = row[time];
    if (row[push] != 0) last = row[time];
  }
  // 100 steps of 1 ms at 200 N: 20 N·s, rounding only
  EXPECT_NEAR(impulse, 20.0, 1e-9);
  EXPECT_NEAR(first, 0.1, 1e-9);
  EXPECT_NEAR(last, 0.199, 1e-9);
  EXPECT_EQ(static_cast<int>(t.rows.size()), 250);
  EXPECT_FALSE(r.fell);
  // the push moves the robot forward: the com has gained forward speed by 0.25 s
  const int com_x = t.Column("com_x");
  EXPECT_GT(t.rows.back()[com_x] - t.rows[0][com_x], 1e-3);
}

TEST(SimulationTest, EachPushHasTheTipBoundOfItsPointDirectionAndDuration) {
  // the bounds are computed before the first step; the pushes start within the 0.01 s run
  // (a push after the run's end is a loader error), their durations 0.1 s and 0.05 s
  Scenario s = MakeScenario("bounds", std::string("duration: 0.01\n") + kController + R"(pushes:
  - {body: chest, force: [200, 0, 0], start: 0, end: 0.1}
  - {body: chest, force: [200, 0, 0], start: 0, end: 0.1, point: [0, -0.17, 0.325]}
  - {body: chest, force: [0, 0, 100], start: 0, end: 0.1}
  - {body: chest, force: [0, -150, 0], start: 0, end: 0.05}
)");
  RunResult r = RunScenario(s);
  ASSERT_EQ(r.push_bounds.size(), 4u);
  Robot robot = Robot::Load(testing::HumanoidPath());
  const Eigen::VectorXd upright = robot.PoseQpos("upright");
  const std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  const int chest = robot.BodyId("chest");
  auto direct = [&](std::optional<Eigen::Vector3d> point, Eigen::Vector2d direction,
                    double duration) {
    return ComputeTipBound(robot.model(), robot.data(), upright, feet, chest, point, direction,
                           duration).force;
  };
  // the run's bounds are the model stage's for the same push: its point, direction, duration
  // (1e-9 relative: the bisection's tolerance)
  const double at_com = direct(std::nullopt, {1, 0}, 0.1);
  EXPECT_NEAR(*r.push_bounds[0].bound_force, at_com, 1e-9 * at_com);
  const double at_shoulder = direct(Eigen::Vector3d(0, -0.17, 0.325), {1, 0}, 0.1);
  EXPECT_NEAR(*r.push_bounds[1].bound_force, at_shoulder, 1e-9 * at_shoulder);
  EXPECT_LT(at_shoulder, at_com);  // higher up: a longer lever about the toes
  EXPECT_FALSE(r.push_bounds[2].bound_force.has_value());  // straight down: tips nothing
  EXPECT_EQ(r.push_bounds[3].force, 150);
  const double sideways = direct(std::nullopt, {0, -1}, 0.05);
  EXPECT_NEAR(*r.push_bounds[3].bound_force, sideways, 1e-9 * sideways);
  EXPECT_GT(sideways, at_com);  // half as long and over the wider sideways margin
}

TEST(SimulationTest, CapturePointIsTheComAheadByItsVelocityOverOmega) {
  // during and after a 100 N push the com moves; xi = c + dc/dt / omega against dc/dt from the
  // com columns' backward differences: mujoco's euler step moves qpos by dt times the new qvel,
  // so (c_n - c_n-1) / dt is the velocity at step n up to the com's curvature along the step
  // (measured 1.2e-6 m; 1e-5 m is 0.02% of the largest lead, 0.046 m: a wrong omega is more)
  Scenario s = ChestPush("capture", 0.3, "force: [100, 0, 0]");
  RunResult r = RunScenario(s);
  const Trajectory& t = r.trajectory;
  const int com_x = t.Column("com_x"), com_y = t.Column("com_y");
  const int xi_x = t.Column("xi_x"), xi_y = t.Column("xi_y");
  ASSERT_GE(xi_x, 0);
  ASSERT_GT(r.capture_omega, 0);
  double largest_lead = 0, worst = 0;
  for (size_t i = 1; i < t.rows.size(); ++i) {
    for (auto [com, xi] : {std::pair{com_x, xi_x}, std::pair{com_y, xi_y}}) {
      const double velocity = (t.rows[i][com] - t.rows[i - 1][com]) / 1e-3;
      const double lead = t.rows[i][xi] - t.rows[i][com];
      worst = std::max(worst, std::abs(lead - velocity / r.capture_omega));
      largest_lead = std::max(largest_lead, std::abs(lead));
    }
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(largest_lead, 1e-3);  // the push did move it: the check is not of zeros
  EXPECT_EQ(r.capture_outside_time, -1);  // 100 N is survived with the soles flat
}

TEST(SimulationTest, ExpectedFootForcesAreTheOnesMujocoMeasures) {
  // a 100 N push, which the robot survives: the soles stay flat, so mujoco's contacts should
  // give the forces the qp expected of its rigid flat-foot model
  Scenario s = ChestPush("expected_forces", 0.5, "force: [100, 0, 0]");
  RunResult r = RunScenario(s);
  ASSERT_FALSE(r.fell);
  const Trajectory& t = r.trajectory;
  for (const std::string foot : {"left_foot", "right_foot"}) {
    const int fz = t.Column("fz_" + foot), qp_fz = t.Column("qp_fz_" + foot);
    const int copx = t.Column("copx_" + foot), qp_copx = t.Column("qp_copx_" + foot);
    ASSERT_GE(qp_fz, 0);
    ASSERT_GE(qp_copx, 0);
    double fz_error = 0, cop_error = 0;
    // from 10 ms on: the soft contacts need a few steps to take up the first step's torques
    for (size_t i = 10; i < t.rows.size(); ++i) {
      fz_error = std::max(fz_error, std::abs(t.rows[i][fz] - t.rows[i][qp_fz]));
      cop_error = std::max(cop_error, std::abs(t.rows[i][copx] - t.rows[i][qp_copx]));
    }
    // 1% of the 589 N weight and 2 mm (measured 2.3 N, 0.7 mm): a rigid-contact qp against
    // mujoco's soft contacts; a wrong corner or sign would be off by centimetres
    EXPECT_LT(fz_error, 5.9) << foot;
    EXPECT_LT(cop_error, 2e-3) << foot;
  }
}

TEST(SimulationTest, SameScenarioSameNumbers) {
  Scenario s = MakeScenario("repeat", std::string("duration: 0.15\n") + kController +
                                          "pushes:\n  - {body: chest, force: [100, 30, 0], "
                                          "start: 0.05, end: 0.1, point: [0, -0.17, 0.3]}\n");
  RunResult a = RunScenario(s);
  RunResult b = RunScenario(s);
  ASSERT_EQ(a.trajectory.rows.size(), b.trajectory.rows.size());
  // deterministic: bit for bit, not approximately
  for (size_t i = 0; i < a.trajectory.rows.size(); ++i) {
    ASSERT_EQ(a.trajectory.rows[i], b.trajectory.rows[i]) << "row " << i;
  }
}

TEST(SimulationTest, AHardPushIsAFallAndTheRunGoesOnPassively) {
  // 600 N for 0.1 s (60 N·s) is three times what any of our controllers survives
  Scenario s = ChestPush("fall", 2.5, "force: [600, 0, 0]", "expect: {upright: false}\n");
  RunResult r = RunScenario(s);
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fall_time, 0.2);
  EXPECT_FALSE(r.fall_reason.empty());
  // the soles tip over before the robot is down: flat contact is lost after the push starts
  // and before the fall
  EXPECT_GE(r.first_tilt_time, 0.1);
  EXPECT_LT(r.first_tilt_time, r.fall_time);
  EXPECT_GT(r.tilted_time, 0);
  // the capture point leaves the support polygon after the push starts and before the fall
  EXPECT_GE(r.capture_outside_time, 0.1);
  EXPECT_LT(r.capture_outside_time, r.fall_time);
  EXPECT_LT(r.capture_margin_min, 0);
  // the record covers the whole duration; after the fall no qp is solved
  EXPECT_EQ(static_cast<int>(r.trajectory.rows.size()), 2500);
  EXPECT_LT(r.solves, 2500);
  EXPECT_EQ(r.trajectory.rows.back()[r.trajectory.Column("qp_status")], -1.0);
  // it was expected to fall: `upright: false` passes (with whatever the defaults add)
  const std::vector<ExpectationResult> e = EvaluateExpectations(s, r);
  const auto upright = std::find_if(e.begin(), e.end(), [](const ExpectationResult& x) {
    return x.name == "upright";
  });
  ASSERT_NE(upright, e.end());
  EXPECT_TRUE(upright->passed);
  EXPECT_TRUE(AllPassed(e));
}

TEST(SimulationTest, JointLimitsAreTheStepsWhereAJointIsOutsideItsRange) {
  // the paper's shoulder push: by 0.26 s it twists the waist to its 0.8 rad yaw limit. the
  // record of mujoco's joint-limit constraints and the theta_ columns are independent paths
  Scenario s = ChestPush("limits", 0.4, "force: [200, 0, 0], point: [0, -0.17, 0.325]");
  RunResult r = RunScenario(s);
  ASSERT_FALSE(r.fell);
  ASSERT_FALSE(r.joint_limits.empty());
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  const Trajectory& t = r.trajectory;
  const double dt = m->opt.timestep;
  for (const JointLimitEvent& e : r.joint_limits) {
    const int j = mj_name2id(m, mjOBJ_JOINT, e.joint.c_str());
    ASSERT_GE(j, 0) << e.joint;
    const int column = t.Column("theta_" + e.joint);
    ASSERT_GE(column, 0) << e.joint;
    const double low = m->jnt_range[2 * j], high = m->jnt_range[2 * j + 1];
    // mujoco adds a limit row when the joint is past an end (margin 0): exactly the rows where
    // theta is outside [low, high], no tolerance
    double first = -1, seconds = 0;
    for (const auto& row : t.rows) {
      if (row[column] < low || row[column] > high) {
        if (first < 0) first = row[t.Column("time")];
        seconds += dt;
      }
    }
    EXPECT_NEAR(e.first_time, first, 1e-9) << e.joint;
    EXPECT_NEAR(e.seconds, seconds, 1e-9) << e.joint;
    EXPECT_GT(e.max_torque, 0) << e.joint;
  }
  // and no joint outside its range is missing from the record
  for (int j = 1; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;  // no range to leave
    const int column = t.Column(std::string("theta_") + mj_id2name(m, mjOBJ_JOINT, j));
    ASSERT_GE(column, 0);
    const double low = m->jnt_range[2 * j], high = m->jnt_range[2 * j + 1];
    bool outside = false;
    for (const auto& row : t.rows) outside = outside || row[column] < low || row[column] > high;
    bool recorded = false;
    for (const JointLimitEvent& e : r.joint_limits) {
      recorded = recorded || e.joint == mj_id2name(m, mjOBJ_JOINT, j);
    }
    EXPECT_EQ(outside, recorded) << mj_id2name(m, mjOBJ_JOINT, j);
  }
  // the push twists the upper body: the waist reaches its yaw limit while the push acts or
  // just after (measured 0.252 s with k = 2, 0.259 s with k = 5)
  EXPECT_EQ(r.joint_limits[0].joint, "waist_yaw");
  EXPECT_GT(r.joint_limits[0].first_time, 0.2);
  EXPECT_LT(r.joint_limits[0].first_time, 0.3);
  // the first row's angles are the starting pose's
  const int key = mj_name2id(m, mjOBJ_KEY, "upright");
  const int knee = mj_name2id(m, mjOBJ_JOINT, "left_knee");
  EXPECT_EQ(t.rows[0][t.Column("theta_left_knee")],
            m->key_qpos[key * m->nq + m->jnt_qposadr[knee]]);
}

TEST(SimulationTest, LargestTorqueStandingIsTheHoldingTorques) {
  Scenario s = MakeScenario("torque", std::string("duration: 0.3\n") + kController);
  RunResult r = RunScenario(s);
  ASSERT_FALSE(r.fell);
  // standing the soles stay flat (tilt 7e-6 rad against the 0.02 threshold)
  EXPECT_EQ(r.first_tilt_time, -1);
  EXPECT_EQ(r.tilted_time, 0);
  // and the capture point stays on the com, as far from the toe and heel edges as the com is
  // (1 mm: the com moves by under 0.1 mm standing; the margins are 0.11 m ahead and behind)
  EXPECT_EQ(r.capture_outside_time, -1);
  Robot standing = Robot::Load(testing::HumanoidPath());
  SupportMargins margins = ComputeSupportMargins(
      standing.model(), standing.data(), standing.PoseQpos("upright"),
      standing.BodyIds({"left_foot", "right_foot"}));
  EXPECT_NEAR(r.capture_margin_min, std::min(margins.forward, margins.backward), 1e-3);
  const Eigen::VectorXd& tau0 = r.models[0].tau0;
  const double tau0_max = tau0.cwiseAbs().maxCoeff();
  // standing, the qp's torques stay within 0.2% of τ₀ (torque_optimization_test); 1% here
  EXPECT_NEAR(r.torque_max, tau0_max, 0.01 * tau0_max);
  // on an actuator whose τ₀ is the largest (left and right are mirror images: either ankle)
  Robot robot = Robot::Load(testing::HumanoidPath());
  const int actuator = mj_name2id(robot.model(), mjOBJ_ACTUATOR, r.torque_max_actuator.c_str());
  ASSERT_GE(actuator, 0);
  EXPECT_NEAR(std::abs(tau0[actuator]), tau0_max, 1e-6 * tau0_max);
  // the same number as the largest entry of the trajectory's tau_ columns, at its time
  const Trajectory& t = r.trajectory;
  const int column = t.Column("tau_" + r.torque_max_actuator);
  ASSERT_GE(column, 0);
  double from_rows = 0, at = -1;
  for (const auto& row : t.rows) {
    if (std::abs(row[column]) > from_rows) {
      from_rows = std::abs(row[column]);
      at = row[t.Column("time")];
    }
  }
  EXPECT_EQ(r.torque_max, from_rows);
  EXPECT_EQ(r.torque_max_time, at);
}

TEST(SimulationTest, ControllersSwitchInOrderAndTheNextStartsFromTheMeasuredState) {
  Scenario s = MakeScenario("two", R"(duration: 0.05
initial_pose: upright
controllers:
  - {name: first, nominal_pose: upright, order: 2}
  - {name: second, nominal_pose: {from: first, com_shift: [0, 0.02, 0]}, order: 2}
)");
  RunResult r = RunScenario(s);
  // the robot starts at the first pose: its joint error (0) is under 0.05 at the first step
  ASSERT_EQ(r.switches.size(), 1u);
  EXPECT_EQ(r.switches[0].time, 0.0);
  EXPECT_EQ(r.switches[0].kind, SwitchKind::kPose);
  const Trajectory& t = r.trajectory;
  EXPECT_EQ(t.rows[0][t.Column("controller")], 0);
  EXPECT_EQ(t.rows[1][t.Column("controller")], 1);
  // the second observer starts at the measured q of its own model: x̂ = y at its first step
  // up to round-off (the correction of a zero innovation)
  for (int i = 1; i <= 2; ++i) {
    const std::string n = std::to_string(i);
    EXPECT_NEAR(t.rows[1][t.Column("qhat" + n)], t.rows[1][t.Column("q" + n)], 1e-12);
  }
  // summary.json: the second controller runs from the step after the switch to the end
  const testing::ScopedTempDir folder("simulation");
  const std::string summary = folder.File("summary.json");
  WriteSummary(s, r, EvaluateExpectations(s, r), summary);
  nlohmann::json json = nlohmann::json::parse(std::ifstream(summary));
  ASSERT_EQ(json["phases"].size(), 2u);
  EXPECT_EQ(json["phases"][0]["end"], 0.001);
  EXPECT_EQ(json["phases"][1]["start"], 0.001);
  EXPECT_EQ(json["phases"][1]["end"], 0.05);
  EXPECT_EQ(json["switches"][0]["kind"], "pose");
  // the second pose starts from the first one: its com is 2 cm to the left (ik meets 1e-8)
  ASSERT_EQ(r.models.size(), 2u);
  auto com = [](Robot& robot, const Eigen::VectorXd& qpos) {
    mjData* d = robot.data();
    Eigen::Map<Eigen::VectorXd>(d->qpos, robot.model()->nq) = qpos;
    mj_kinematics(robot.model(), d);
    mj_comPos(robot.model(), d);
    return Eigen::Vector3d(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
  };
  Robot robot = Robot::Load(testing::HumanoidPath());
  const Eigen::Vector3d shift = com(robot, r.models[1].qpos0) - com(robot, r.models[0].qpos0);
  EXPECT_LE((shift - Eigen::Vector3d(0, 0.02, 0)).norm(), 1e-6);
}

// a push no robot survives and no integrator follows: 1e12 N on the 19 kg chest for one step
// is an acceleration of ~5e10, past mujoco's 1e10 limit, so mj_step2 flags mjWARN_BADQACC and
// resets mjData. the run must end there as a divergence, not carry on from the reset state
TEST(SimulationTest, ARunThatDivergesEndsAtTheStepItDivergedAsAFall) {
  Scenario s = MakeScenario("diverge", std::string("duration: 0.3\n") + kController +
                                           "pushes:\n  - {body: chest, start: 0.1, end: 0.101, "
                                           "force: [1e12, 0, 0]}\n");
  const RunResult r = RunScenario(s);
  EXPECT_TRUE(r.fell);
  EXPECT_EQ(r.fall_reason, "the simulation diverged");
  // the push starts at step 100 (t = 0.1 s); the run stops there, 0.2 s early
  EXPECT_NEAR(r.fall_time, 0.1, 1e-9);
  EXPECT_NEAR(r.simulated, 0.1, 1e-9);
  // the diverged step leaves no row: the last is t = 0.099 s, and every recorded base
  // position is finite and near the start (no reset state, no blown-up numbers)
  const Trajectory& t = r.trajectory;
  ASSERT_EQ(t.rows.size(), 100u);
  EXPECT_NEAR(t.rows.back()[t.Column("time")], 0.099, 1e-9);
  for (const auto& row : t.rows) {
    ASSERT_TRUE(std::isfinite(row[t.Column("base_z")]));
    EXPECT_NEAR(row[t.Column("base_z")], t.rows[0][t.Column("base_z")], 0.01);
  }
  // and the verdict is a fall: upright (expected by default) fails
  bool upright_checked = false;
  for (const ExpectationResult& e : EvaluateExpectations(s, r)) {
    if (e.name == "upright") {
      upright_checked = true;
      EXPECT_FALSE(e.passed);
    }
  }
  EXPECT_TRUE(upright_checked);
}

// a finite but enormous impulse (1e6 N for 1 ms, 1000 N·s): the accelerations stay under
// mujoco's limit during the push and blow up later, passively (measured at 0.134 s): still
// reported as a divergence, at the step mujoco gave up, after the push
TEST(SimulationTest, ADivergenceAfterThePushIsReportedWhenItHappens) {
  Scenario s = MakeScenario("diverge_later", std::string("duration: 0.3\n") + kController +
                                                 "pushes:\n  - {body: chest, start: 0.1, "
                                                 "end: 0.101, force: [1e8, 0, 0]}\n");
  const RunResult r = RunScenario(s);
  EXPECT_TRUE(r.fell);
  EXPECT_EQ(r.fall_reason, "the simulation diverged");
  // measured 0.102 s; between the push's end and the run's end. (1e6 N, used before, tumbles
  // for 35 ms first: Φ's round-off decides whether the pelvis touches the floor 1 ms before
  // the divergence or not. 1e8 N diverges the step after the push, before anything touches)
  EXPECT_GT(r.fall_time, 0.101);
  EXPECT_LT(r.fall_time, 0.3);
  EXPECT_NEAR(r.simulated, r.fall_time, 1e-9);
  EXPECT_EQ(r.trajectory.rows.size(), static_cast<size_t>(std::lround(r.fall_time / 1e-3)));
}

}  // namespace
}  // namespace hbal
