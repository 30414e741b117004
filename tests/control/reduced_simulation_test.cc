// the reduced model's closed loop: a scalar unstable mode under lqr and the observer, against an
// independent zero-order-hold discretisation by the matrix exponential.
#include "control/reduced_simulation.h"

#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/lqr.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// one mode, q̈ = ω² q + σ u: an inverted pendulum of ω = 3.2 1/s (the humanoid's lean mode) and
// σ = 0.02 1/(kg·m²)
struct ScalarMode {
  MatrixXd A = (MatrixXd(2, 2) << 0, 1, 3.2 * 3.2, 0).finished();
  MatrixXd B = (MatrixXd(2, 1) << 0, 0.02).finished();
  LinearQuadraticRegulatorResult lqr = LinearQuadraticRegulator(
      A, B, (MatrixXd(2, 2) << 100, 0, 0, 1e-3).finished(), MatrixXd::Constant(1, 1, 1e-2));
};

// Ad, Bd of ẋ = Ax + Bu held over dt: the exponential of [A B; 0 0] dt
void ZeroOrderHold(const MatrixXd& A, const MatrixXd& B, double dt, MatrixXd* ad, MatrixXd* bd) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  MatrixXd augmented = MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A;
  augmented.topRightCorner(n, m) = B;
  const MatrixXd flow = (augmented * dt).exp();
  *ad = flow.topLeftCorner(n, n);
  *bd = flow.topRightCorner(n, m);
}

TEST(ReducedSimulationTest, TheUncontrolledModeIsUnstableAndTheLoopIsNot) {
  const ScalarMode mode;
  Eigen::EigenSolver<MatrixXd> open(mode.A), closed(mode.A - mode.B * mode.lqr.K);
  EXPECT_NEAR(open.eigenvalues().real().maxCoeff(), 3.2, 1e-12);
  EXPECT_LT(closed.eigenvalues().real().maxCoeff(), 0);
}

TEST(ReducedSimulationTest, StartingAtRestTheLoopIsTheExactClosedLoopOfTheDiscreteModel) {
  // from (q₀, 0) the observer starts exact (Reset: x̄ = (q₀, 0)), so x̂ = x at every step and
  // x⁺ = (Ad − Bd K) x with Ad, Bd of an independent exponential
  const ScalarMode mode;
  const double dt = 1e-3;
  ReducedSimulation simulation(mode.A, mode.B, mode.lqr, dt, -40, -60);
  VectorXd x0(2);
  x0 << 0.05, 0.0;
  simulation.Reset(x0);
  MatrixXd ad, bd;
  ZeroOrderHold(mode.A, mode.B, dt, &ad, &bd);
  VectorXd x = x0;
  for (int step = 0; step < 4000; ++step) {
    const VectorXd u = -mode.lqr.K * x;
    x = ad * x + bd * u;
    const VectorXd& got = simulation.Step();
    // two products of the same exponential, 4000 times: rounding grows to ~1e-14 of |x₀|
    ASSERT_LE((got - x).norm(), 1e-12 * x0.norm()) << "step " << step;
    ASSERT_LE((simulation.input() - u).norm(), 1e-12 * (1 + u.norm())) << "step " << step;
  }
  // the closed-loop poles are −3.2 ± 0.3i 1/s: after 4 s e^−12.9 = 2.5e-6; 1e-3 of |x₀|
  // leaves a factor 400 for the transient of a non-normal loop (measured ~30 at 3 s)
  EXPECT_LE(simulation.state().norm(), 1e-3 * x0.norm());
  Eigen::EigenSolver<MatrixXd> closed(mode.A - mode.B * mode.lqr.K);
  EXPECT_LT(closed.eigenvalues().real().maxCoeff(), -3.0);
}

TEST(ReducedSimulationTest, AVelocityTheObserverDoesNotSeeIsCorrectedWithinItsPoles) {
  // from (q₀, q̇₀) the observer starts at (q₀, 0), as on the robot: the first input misses
  // exactly the lqr's velocity term K (0, q̇₀); the estimate's error then decays with the
  // observer poles −40, −60 1/s, so after 0.3 s (e^−12 = 6e-6) u = −K x to 1e-4 of that miss
  const ScalarMode mode;
  ReducedSimulation simulation(mode.A, mode.B, mode.lqr, 1e-3, -40, -60);
  VectorXd x0(2);
  x0 << 0.02, 0.1;
  simulation.Reset(x0);
  const VectorXd miss = mode.lqr.K * (VectorXd(2) << 0, 0.1).finished();
  VectorXd before = simulation.state();
  simulation.Step();
  EXPECT_LE((simulation.input() - (-mode.lqr.K * before + miss)).norm(), 1e-12 * miss.norm());
  for (int step = 1; step < 300; ++step) {
    before = simulation.state();
    simulation.Step();
  }
  EXPECT_LE((simulation.input() + mode.lqr.K * before).norm(), 1e-4 * miss.norm());
  // and the loop still converges (poles −3.2 1/s, 4 s in all, as above)
  for (int step = 300; step < 4000; ++step) simulation.Step();
  EXPECT_LE(simulation.state().norm(), 1e-3 * x0.norm());
}

TEST(ReducedSimulationTest, TheDiscreteLoopFollowsTheContinuousOneToOrderDt) {
  // ẋ = (A − BK) x exactly against the zero-order hold of 1 ms: the hold delays the input by
  // dt/2 on average, so the two differ by ~|A − BK| dt/2 ~ 1e-2 of |x|; 5 % of |x₀| asked at
  // 0.2 s, and a tenth of that difference at dt = 0.1 ms
  const ScalarMode mode;
  VectorXd x0(2);
  x0 << 0.05, 0.0;
  const VectorXd continuous = ((mode.A - mode.B * mode.lqr.K) * 0.2).exp() * x0;
  double previous_error = 0;
  for (double dt : {1e-3, 1e-4}) {
    ReducedSimulation simulation(mode.A, mode.B, mode.lqr, dt, -40, -60);
    simulation.Reset(x0);
    const int steps = static_cast<int>(std::lround(0.2 / dt));
    for (int step = 0; step < steps; ++step) simulation.Step();
    const double error = (simulation.state() - continuous).norm();
    EXPECT_LE(error, 0.05 * x0.norm()) << "dt " << dt;
    if (previous_error > 0) {
      EXPECT_NEAR(error / previous_error, 0.1, 0.03);
    }
    previous_error = error;
  }
}

TEST(ReducedSimulationTest, ADisturbanceActsThroughBAndTheObserverDoesNotSeeIt) {
  // from the same state, one period with w and one without: the states part by Bd·w exactly
  // (the same u, since the observer knows only u), to round-off of 1e-15
  const ScalarMode mode;
  const double dt = 1e-3;
  ReducedSimulation pushed(mode.A, mode.B, mode.lqr, dt, -40, -60);
  ReducedSimulation plain(mode.A, mode.B, mode.lqr, dt, -40, -60);
  VectorXd x0(2);
  x0 << 0.05, 0.0;
  pushed.Reset(x0);
  plain.Reset(x0);
  const VectorXd w = VectorXd::Constant(1, 30.0);  // a 30 N·m-like generalised force
  pushed.Step(w);
  plain.Step();
  MatrixXd ad, bd;
  ZeroOrderHold(mode.A, mode.B, dt, &ad, &bd);
  EXPECT_EQ(pushed.input(), plain.input());
  EXPECT_LE((pushed.state() - plain.state() - bd * w).cwiseAbs().maxCoeff(), 1e-15);
  // a zero disturbance is no disturbance, to the bit
  ReducedSimulation zero(mode.A, mode.B, mode.lqr, dt, -40, -60);
  zero.Reset(x0);
  zero.Step(VectorXd::Zero(1));
  ReducedSimulation again(mode.A, mode.B, mode.lqr, dt, -40, -60);
  again.Reset(x0);
  again.Step();
  EXPECT_EQ(zero.state(), again.state());
}

}  // namespace
}  // namespace hbal
