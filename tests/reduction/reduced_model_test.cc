#include "reduction/reduced_model.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <unsupported/Eigen/MatrixFunctions>
#include <gtest/gtest.h>

#include "model/contact_surface.h"
#include "model/pose/pose_ik.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "reduction/model_io.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

DeriveOptions BothFeet(int k) {
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = k;
  return options;
}

class ReducedModelTest : public ::testing::Test {
 protected:
  ReducedModelTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    upright_ = robot_.PoseQpos("upright");
  }
  ReducedModel Derive(const DeriveOptions& options) {
    return DeriveReducedModel(robot_, upright_, options);
  }
  Robot robot_;
  VectorXd upright_;
};

TEST_F(ReducedModelTest, SampledAndAnalyticStiffnessAgree) {
  for (int k : {2, 5, 8}) {
    ReducedModel model = Derive(BothFeet(k));
    // the ± sample pairs cancel the second-order terms; what remains is third order in the
    // 0.01 sample magnitude and the ik's curvature: we ask for 1 %, and measure about 1e-4
    EXPECT_LE(model.G_relative_difference, 0.01) << "k " << k;
    EXPECT_LE(model.G_fit_residual, 0.01) << "k " << k;
  }
}

TEST_F(ReducedModelTest, DampingIsZeroForTheUndampedRobot) {
  ReducedModel model = Derive(BothFeet(5));
  // Σ̂Ĉ is the damping rate Ĉ adds to each mode, in 1/s; the modes' own rates are about
  // 3/s. coriolis and J̇θ̇ are quadratic in θ̇, so nothing linear remains but round-off
  EXPECT_LE((model.Sigma.asDiagonal() * model.C_sampled).norm(), 1e-6);
  EXPECT_LE((model.Sigma.asDiagonal() * model.C_analytic).norm(), 1e-6);
}

TEST_F(ReducedModelTest, JointDampingAppearsInCHatBothWays) {
  // the same robot with 2 N·m·s/rad of damping at every hinge: Ĉ must see it
  for (int dof = 6; dof < 38; ++dof) robot_.mutable_model()->dof_damping[dof] = 2.0;
  ReducedModel model = Derive(BothFeet(5));
  double rate = (model.Sigma.asDiagonal() * model.C_analytic).norm();
  EXPECT_GE(rate, 0.1);
  EXPECT_LE((model.C_sampled - model.C_analytic).norm(), 0.01 * model.C_analytic.norm());
}

TEST_F(ReducedModelTest, OneModeModelIsAnUnstablePendulum) {
  ReducedModel model = Derive(BothFeet(1));
  // the com height above the soles
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  Eigen::Map<VectorXd>(d->qpos, m->nq) = upright_;
  mj_kinematics(m, d);
  mj_comPos(m, d);
  double sole_z = FindContactSurface(m, d, robot_.BodyId("left_foot")).Center().z();
  double h_com = d->subtree_com[2] - sole_z;
  double pendulum = std::sqrt(9.81 / h_com);
  Eigen::EigenSolver<MatrixXd> eigen(model.A);
  double pole = eigen.eigenvalues().real().maxCoeff();
  // measured 3.13 1/s against sqrt(g/h) = 3.29 1/s (h = 0.905 m): 0.95, as distributed mass
  // makes a pendulum slower than a point mass
  EXPECT_GE(pole, 0.6 * pendulum);
  EXPECT_LE(pole, 1.0 * pendulum);
  EXPECT_LT(model.G(0, 0), 0);
}

TEST_F(ReducedModelTest, FirstModesLeanForwardThenLeft) {
  ReducedModel model = Derive(BothFeet(8));
  Eigen::Vector3d mode1 = model.com_directions.col(0).normalized();
  Eigen::Vector3d mode2 = model.com_directions.col(1).normalized();
  EXPECT_GT(std::abs(mode1.x()), 0.9) << mode1.transpose();
  EXPECT_GT(std::abs(mode2.y()), 0.9) << mode2.transpose();
}

// eq. (1) as it is defined, M̂ q̈ + Ĉ q̇ + Ĝ q = u with M̂ = Σ̂⁻¹, integrated by rk4 on (q, q̇)
// with M̂ solved, not multiplied by Σ̂: a reference for A, B that shares no formula with them
Eigen::VectorXd Rk4SecondOrder(const ReducedModel& model, const VectorXd& x0, const VectorXd& u,
                               double duration, int steps) {
  const int k = model.k;
  const MatrixXd mass = model.Sigma.cwiseInverse().asDiagonal();
  auto f = [&](const VectorXd& x) {
    VectorXd dx(2 * k);
    dx << x.tail(k),
        mass.partialPivLu().solve(u - model.C * x.tail(k) - model.G * x.head(k));
    return dx;
  };
  const double h = duration / steps;
  VectorXd x = x0;
  for (int i = 0; i < steps; ++i) {
    const VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                   k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

// ẋ = A x + B u for constant u, exactly: the exponential of [A B; 0 0] t
Eigen::VectorXd ExactStateSpace(const ReducedModel& model, const VectorXd& x0, const VectorXd& u,
                                double duration) {
  const int n = static_cast<int>(model.A.rows()), m = static_cast<int>(model.B.cols());
  MatrixXd augmented = MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = model.A;
  augmented.topRightCorner(n, m) = model.B;
  const MatrixXd flow = (augmented * duration).exp();
  return flow.topLeftCorner(n, n) * x0 + flow.topRightCorner(n, m) * u;
}

TEST_F(ReducedModelTest, StateSpaceMatchesEquationOneUnderAStepInput) {
  // damped hinges make Ĉ non-zero, so every block of A and B is exercised
  for (int dof = 6; dof < 38; ++dof) robot_.mutable_model()->dof_damping[dof] = 2.0;
  ReducedModel model = Derive(BothFeet(3));
  ASSERT_GE((model.Sigma.asDiagonal() * model.C).norm(), 0.1);
  VectorXd x0(6), u(3);
  x0 << 0.01, -0.02, 0.005, 0.1, 0.0, -0.05;
  u << 1.0, -2.0, 0.5;
  // 0.5 s: 1.5 time constants of the ~3/s lean mode, the state grows several-fold
  const VectorXd exact = ExactStateSpace(model, x0, u, 0.5);
  const VectorXd rk4 = Rk4SecondOrder(model, x0, u, 0.5, 5000);
  ASSERT_GT(exact.norm(), 2 * x0.norm());
  // rk4's local error at h = 1e-4 s is ~(λh)⁵ with |λ| ≤ 7/s here, the exponential's is
  // rounding: measured 1e-15 relative, 1e-10 asked. (A with ĜΣ̂ in place of Σ̂Ĝ is 0.15 off)
  EXPECT_LE((exact - rk4).norm(), 1e-10 * exact.norm())
      << exact.transpose() << "\n" << rk4.transpose();
  // and the input enters: from rest, u alone moves the state, in the direction M̂⁻¹u at first
  const VectorXd rest = VectorXd::Zero(6);
  const VectorXd early = ExactStateSpace(model, rest, u, 1e-4);
  const VectorXd acceleration = model.Sigma.cwiseProduct(u);  // q̈(0) = M̂⁻¹u
  EXPECT_LE((early.tail(3) / 1e-4 - acceleration).norm(), 1e-3 * acceleration.norm());
}

TEST_F(ReducedModelTest, EigenvaluesOfASolveTheModesCharacteristicEquation) {
  // undamped: each eigenvalue λ of A makes Ĝ + λ²M̂ singular (eq. 1 with q = e^{λt} v), so the
  // poles come in ± pairs; the smallest singular value of Ĝ + λ²M̂ over its largest is the
  // eigenvalues' rounding: measured ≤ 5e-15, 1e-10 asked
  ReducedModel model = Derive(BothFeet(5));
  const MatrixXd mass = model.Sigma.cwiseInverse().asDiagonal();
  Eigen::EigenSolver<MatrixXd> eigen(model.A);
  int real_positive = 0;
  for (int i = 0; i < 10; ++i) {
    const std::complex<double> lambda = eigen.eigenvalues()[i];
    const Eigen::MatrixXcd pencil = model.G.cast<std::complex<double>>() +
                                    lambda * lambda * mass.cast<std::complex<double>>();
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pencil);
    const Eigen::VectorXd sv = svd.singularValues();
    EXPECT_LE(sv[sv.size() - 1], 1e-10 * sv[0]) << "lambda " << lambda;
    if (lambda.real() > 1e-6) ++real_positive;
    // its mirror −λ is an eigenvalue too
    double nearest = 1e300;
    for (int j = 0; j < 10; ++j) nearest = std::min(nearest, std::abs(eigen.eigenvalues()[j] + lambda));
    EXPECT_LE(nearest, 1e-6 * (1 + std::abs(lambda))) << "lambda " << lambda;
  }
  // standing on two feet is unstable: the lean modes have a real pole > 0 (measured: four of
  // the five modes, 3.1 to 6.6 1/s; the fifth oscillates at 1.6 rad/s)
  EXPECT_GE(real_positive, 2);
}

TEST_F(ReducedModelTest, MappingsBetweenFullAndReducedModels) {
  ReducedModel model = Derive(BothFeet(5));
  const mjModel* m = robot_.model();
  VectorXd q(5);
  q << 0.02, -0.01, 0.03, 0.005, -0.02;
  // eq. (16) after eq. (15) is the identity because ÛᵀÛ = 1
  VectorXd back = model.ReducedCoordinates(m, model.FullPose(m, q));
  EXPECT_LE((back - q).norm(), 1e-12);
  // eq. (18): u = Ûᵀ Sᵀ δτ, with Sᵀ = [0; 1] for this robot's motors
  VectorXd delta_tau = VectorXd::LinSpaced(32, -1.0, 1.0);
  VectorXd expected = model.U.bottomRows(32).transpose() * delta_tau;
  EXPECT_LE((model.ReducedInput(delta_tau) - expected).norm(), 1e-12);
}

TEST_F(ReducedModelTest, SameSeedSameModelOtherSeedCloseModel) {
  ReducedModel a = Derive(BothFeet(5));
  ReducedModel b = Derive(BothFeet(5));
  EXPECT_EQ((a.G - b.G).norm(), 0.0);
  EXPECT_EQ((a.A - b.A).norm(), 0.0);
  DeriveOptions other = BothFeet(5);
  other.sampling.seed = 99;
  ReducedModel c = Derive(other);
  EXPECT_GT((a.G - c.G).norm(), 0.0);
  EXPECT_LE((a.G - c.G).norm(), 0.01 * a.G.norm());
}

TEST_F(ReducedModelTest, OneFootModelHasRankThirtyTwo) {
  DeriveOptions options;
  options.contacts = {"left_foot"};
  options.order = 5;
  ReducedModel model = Derive(options);
  EXPECT_EQ(model.rank, 32);
  EXPECT_EQ(model.singular_values.size(), 38);
}

TEST_F(ReducedModelTest, JsonRoundTripKeepsEveryField) {
  ReducedModel model = Derive(BothFeet(5));
  const testing::ScopedTempDir folder("reduced_model");
  const std::string path = folder.File("MODEL.json");
  SaveReducedModel(model, path);
  ReducedModel loaded = LoadReducedModel(path);
  EXPECT_EQ(loaded.mjcf, model.mjcf);
  EXPECT_EQ(loaded.contacts, model.contacts);
  EXPECT_EQ(loaded.k, 5);
  EXPECT_EQ(loaded.nv, model.nv);
  EXPECT_EQ(loaded.rank, 26);
  EXPECT_EQ(loaded.method, model.method);
  EXPECT_EQ(loaded.selection, model.selection);
  EXPECT_EQ(loaded.dof_names, model.dof_names);
  EXPECT_EQ(loaded.tau0_floor_can_hold, model.tau0_floor_can_hold);
  EXPECT_EQ(loaded.sampling.seed, model.sampling.seed);
  EXPECT_EQ(loaded.sampling.samples, model.sampling.samples);
  EXPECT_EQ(loaded.sampling.magnitude, model.sampling.magnitude);
  // nlohmann writes doubles with round-trip precision: every number back bit for bit. each
  // map the controller uses (θ₀, τ₀, Û, Σ̂, A, B, ÛᵀSᵀ) and each stored check
  auto same = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* name) {
    ASSERT_EQ(a.rows(), b.rows()) << name;
    ASSERT_EQ(a.cols(), b.cols()) << name;
    EXPECT_TRUE(a == b) << name;
  };
  same(loaded.qpos0, model.qpos0, "qpos0");
  same(loaded.tau0, model.tau0, "tau0");
  same(loaded.singular_values, model.singular_values, "singular_values");
  same(loaded.Sigma, model.Sigma, "Sigma");
  same(loaded.U, model.U, "U");
  same(loaded.G, model.G, "G");
  same(loaded.C, model.C, "C");
  same(loaded.A, model.A, "A");
  same(loaded.B, model.B, "B");
  same(loaded.input_map, model.input_map, "input_map");
  same(loaded.G_analytic, model.G_analytic, "G_analytic");
  same(loaded.C_analytic, model.C_analytic, "C_analytic");
  same(loaded.G_sampled, model.G_sampled, "G_sampled");
  same(loaded.C_sampled, model.C_sampled, "C_sampled");
  same(loaded.com_directions, model.com_directions, "com_directions");
  EXPECT_EQ(loaded.G_relative_difference, model.G_relative_difference);
  EXPECT_EQ(loaded.G_fit_residual, model.G_fit_residual);
  EXPECT_EQ(loaded.C_fit_rms, model.C_fit_rms);
  EXPECT_EQ(loaded.epsilon, model.epsilon);
  // and the loaded maps work: eqs. (15), (16), (18) give the same numbers on both
  const mjModel* m = robot_.model();
  VectorXd q(5);
  q << 0.02, -0.01, 0.03, 0.005, -0.02;
  EXPECT_EQ(loaded.FullPose(m, q), model.FullPose(m, q));
  EXPECT_EQ(loaded.ReducedCoordinates(m, model.FullPose(m, q)),
            model.ReducedCoordinates(m, model.FullPose(m, q)));
  const VectorXd delta_tau = VectorXd::LinSpaced(32, -1.0, 1.0);
  EXPECT_EQ(loaded.ReducedInput(delta_tau), model.ReducedInput(delta_tau));
}

TEST_F(ReducedModelTest, LoaderNamesTheMissingKey) {
  const testing::ScopedTempDir folder("reduced_model");
  const std::string path =
      folder.Write("model_missing.json", "{\"mjcf\": \"x.xml\", \"contacts\": []}");
  try {
    LoadReducedModel(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("qpos0"), std::string::npos) << e.what();
  }
}

TEST_F(ReducedModelTest, BadQposIsAnError) {
  EXPECT_THROW(DeriveReducedModel(robot_, VectorXd::Zero(38), BothFeet(2)), Error);
  VectorXd nan_pose = upright_;
  nan_pose[10] = std::nan("");
  EXPECT_THROW(DeriveReducedModel(robot_, nan_pose, BothFeet(2)), Error);
}

// any humanoid: a small biped written here, with other names and no arms
TEST(ReducedModelOtherRobotTest, DerivesForAnotherBiped) {
  const testing::ScopedTempDir folder("reduced_model");
  const std::string path = folder.File("small_biped.xml");
  std::ofstream(path) << R"(<mujoco>
  <option timestep="0.001"/>
  <worldbody>
    <geom name="ground" type="plane" size="5 5 .1"/>
    <body name="torso" pos="0 0 0.72">
      <freejoint name="base"/>
      <geom type="box" size=".1 .15 .2" pos="0 0 .2" mass="20"/>
      <body name="lleg" pos="0 .1 0">
        <joint name="lhip_y" axis="0 0 1"/><joint name="lhip_r" axis="1 0 0"/>
        <joint name="lhip_p" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -.35" size=".04" mass="3"/>
        <body name="lshank" pos="0 0 -.35">
          <joint name="lknee" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -.3" size=".03" mass="2"/>
          <body name="lsole" pos="0 0 -.35">
            <joint name="lank_p" axis="0 1 0"/><joint name="lank_r" axis="1 0 0"/>
            <geom type="box" size=".1 .05 .02" pos=".03 0 0" mass="1"/>
          </body>
        </body>
      </body>
      <body name="rleg" pos="0 -.1 0">
        <joint name="rhip_y" axis="0 0 1"/><joint name="rhip_r" axis="1 0 0"/>
        <joint name="rhip_p" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -.35" size=".04" mass="3"/>
        <body name="rshank" pos="0 0 -.35">
          <joint name="rknee" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -.3" size=".03" mass="2"/>
          <body name="rsole" pos="0 0 -.35">
            <joint name="rank_p" axis="0 1 0"/><joint name="rank_r" axis="1 0 0"/>
            <geom type="box" size=".1 .05 .02" pos=".03 0 0" mass="1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="lhip_y"/><motor joint="lhip_r"/><motor joint="lhip_p"/><motor joint="lknee"/>
    <motor joint="lank_p"/><motor joint="lank_r"/>
    <motor joint="rhip_y"/><motor joint="rhip_r"/><motor joint="rhip_p"/><motor joint="rknee"/>
    <motor joint="rank_p"/><motor joint="rank_r"/>
  </actuator>
  <keyframe>
    <!-- knees bent: with straight knees each leg's jacobian is singular -->
    <key name="bent" qpos="0 0 0.7 1 0 0 0  0 0 -0.2 0.4 -0.2 0  0 0 -0.2 0.4 -0.2 0"/>
  </keyframe>
</mujoco>)";
  Robot robot = Robot::Load(path);
  DeriveOptions options;
  options.contacts = {"lsole", "rsole"};
  options.order = 2;
  ReducedModel model = DeriveReducedModel(robot, robot.PoseQpos("bent"), options);
  // n = 18, two feet: 12 constraints, l = 6
  EXPECT_EQ(model.nv, 18);
  EXPECT_EQ(model.rank, 6);
  EXPECT_LE(model.G_relative_difference, 0.01);
  EXPECT_GT(std::abs(model.com_directions.col(0).normalized().x()), 0.9);
}

}  // namespace
}  // namespace hbal

namespace hbal {
namespace {

// the vertical com mode and its rank (paper IV-C-2: sixth with bent knees, not among the first
// eight with straight knees): the mode with the largest vertical com shift per unit q
int VerticalModeRank(const ReducedModel& model) {
  int best = 0;
  for (int i = 1; i < model.k; ++i) {
    if (std::abs(model.com_directions(2, i)) > std::abs(model.com_directions(2, best))) best = i;
  }
  return best + 1;
}

TEST(BentKneeModelTest, BendingTheKneesBringsTheVerticalModeUp) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = 12;
  options.sampling.samples = 24;
  ReducedModel upright = DeriveReducedModel(robot, robot.PoseQpos("upright"), options);
  PoseSpec bent;
  bent.knee_bend = 0.3;  // knees 0.6 rad
  ReducedModel bent_model = DeriveReducedModel(robot, SolvePoseIk(robot, bent).qpos, options);
  // measured: tenth at upright (knees 0.3 rad), sixth with knees 0.6 rad
  EXPECT_GT(VerticalModeRank(upright), 8);
  EXPECT_EQ(VerticalModeRank(bent_model), 6);
  // and it is a vertical mode: over 90% of its com shift is along z
  const Eigen::Vector3d com = bent_model.com_directions.col(5);
  EXPECT_GT(std::abs(com.z()), 0.9 * com.norm());
}

}  // namespace
}  // namespace hbal
