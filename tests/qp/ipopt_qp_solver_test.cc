#include "qp/ipopt_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "model/util/error.h"
#include "qp/qp.h"
#include "qp_test_util.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using testing::RandomMatrix;
using testing::RelativeError;

constexpr double kInf = std::numeric_limits<double>::infinity();

// min ½xᵀHx + gᵀx s.t. A x = b with H = LLᵀ + I: strictly convex, no bounds
QuadraticProgram EqualityProblem(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  QuadraticProgram qp;
  const MatrixXd L = RandomMatrix(n, n, rng);
  qp.H = L * L.transpose() + MatrixXd::Identity(n, n);
  qp.g = RandomMatrix(n, 1, rng);
  qp.A_eq = RandomMatrix(m, n, rng);
  qp.b_eq = RandomMatrix(m, 1, rng);
  qp.A_in = MatrixXd::Zero(0, n);
  qp.b_in = VectorXd::Zero(0);
  qp.lower = VectorXd::Constant(n, -kInf);
  qp.upper = VectorXd::Constant(n, kInf);
  return qp;
}

// x of [H Aᵀ; A 0] [x; ν] = [−g; b], solved with eigen
VectorXd KktSolution(const QuadraticProgram& qp) {
  const int n = qp.variables();
  const int m = static_cast<int>(qp.A_eq.rows());
  MatrixXd kkt = MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = qp.H;
  kkt.topRightCorner(n, m) = qp.A_eq.transpose();
  kkt.bottomLeftCorner(m, n) = qp.A_eq;
  VectorXd rhs(n + m);
  rhs << -qp.g, qp.b_eq;
  return kkt.partialPivLu().solve(rhs).head(n);
}

// a random qp with equalities, inequalities (some active at x0) and bounds (some infinite), all
// built around x0, which is therefore feasible
struct FeasibleProblem {
  QuadraticProgram qp;
  VectorXd x0;
};

FeasibleProblem RandomFeasibleProblem(int n, int m_eq, int m_in, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  FeasibleProblem p;
  QuadraticProgram& qp = p.qp;
  const MatrixXd L = RandomMatrix(n, n, rng);
  qp.H = L * L.transpose() + 1e-3 * MatrixXd::Identity(n, n);
  qp.g = 10 * RandomMatrix(n, 1, rng);
  p.x0 = RandomMatrix(n, 1, rng);
  qp.A_eq = RandomMatrix(m_eq, n, rng);
  qp.b_eq = qp.A_eq * p.x0;
  qp.A_in = RandomMatrix(m_in, n, rng);
  qp.b_in = qp.A_in * p.x0;
  for (int i = 0; i < m_in; ++i) qp.b_in[i] -= uniform(rng) < 0.3 ? 0.0 : uniform(rng);
  qp.lower = p.x0;
  qp.upper = p.x0;
  for (int i = 0; i < n; ++i) {
    qp.lower[i] -= uniform(rng) < 0.2 ? kInf : uniform(rng);
    qp.upper[i] += uniform(rng) < 0.2 ? kInf : uniform(rng);
  }
  return p;
}

// largest violation of the kkt conditions at x: the multipliers of the equalities and of the
// constraints active at x (residual below active_tol) are fitted by least squares to
// ∇f = Hx + g; returns the stationarity residual and, through min_multiplier, the most negative
// multiplier of an inequality or bound (both ≥ 0 at a kkt point in this sign convention)
double KktResidual(const QuadraticProgram& qp, const VectorXd& x, double active_tol,
                   double* min_multiplier) {
  const int n = qp.variables();
  std::vector<VectorXd> columns;  // gradients of the constraints, as "≥" or "="
  std::vector<bool> signed_column;
  for (int i = 0; i < qp.A_eq.rows(); ++i) {
    columns.push_back(qp.A_eq.row(i).transpose());
    signed_column.push_back(false);
  }
  const VectorXd in_residual = qp.A_in * x - qp.b_in;
  for (int i = 0; i < qp.A_in.rows(); ++i) {
    if (in_residual[i] > active_tol) continue;
    columns.push_back(qp.A_in.row(i).transpose());
    signed_column.push_back(true);
  }
  for (int i = 0; i < n; ++i) {
    if (x[i] - qp.lower[i] <= active_tol) {
      columns.push_back(VectorXd::Unit(n, i));
      signed_column.push_back(true);
    }
    if (qp.upper[i] - x[i] <= active_tol) {
      columns.push_back(-VectorXd::Unit(n, i));
      signed_column.push_back(true);
    }
  }
  const VectorXd gradient = qp.H * x + qp.g;
  MatrixXd G(n, static_cast<int>(columns.size()));
  for (int j = 0; j < G.cols(); ++j) G.col(j) = columns[j];
  const VectorXd y = G.colPivHouseholderQr().solve(gradient);
  *min_multiplier = 0;
  for (int j = 0; j < G.cols(); ++j) {
    if (signed_column[j]) *min_multiplier = std::min(*min_multiplier, y[j]);
  }
  return (G * y - gradient).lpNorm<Eigen::Infinity>();
}

TEST(IpoptQpSolverTest, NameIsIpopt) {
  IpoptQpSolver solver;
  EXPECT_EQ(solver.name(), "ipopt");
}

TEST(IpoptQpSolverTest, EqualityConstrainedMatchesKktSolution) {
  const QuadraticProgram qp = EqualityProblem(30, 12, 11);
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  const VectorXd reference = KktSolution(qp);
  // ipopt stops at a scaled kkt error of 1e-9; the kkt matrix's condition is ~1e3
  EXPECT_LT(RelativeError(solution.x, reference), 1e-6);
  // same argument, on a quantity of order |x|²·|H|
  EXPECT_NEAR(solution.objective, qp.Objective(reference),
              1e-6 * (1 + std::abs(qp.Objective(reference))));
  // x must satisfy A x = b as well as the qp's feasibility rule (1e-7 absolute here)
  EXPECT_LT(qp.Violation(solution.x), 1e-7);
  // a qp of this size takes ipopt a handful of iterations, never none and never its limit
  EXPECT_GT(solution.iterations, 0);
  EXPECT_LT(solution.iterations, 200);
}

// projection of p onto the box [lower, upper]: x = clamp(p)
TEST(IpoptQpSolverTest, ProjectionOntoBoxIsClamp) {
  const int n = 6;
  QuadraticProgram qp;
  qp.H = MatrixXd::Identity(n, n);
  VectorXd p(n);
  p << 3.0, -2.0, 0.25, 5.0, -7.0, 0.0;
  qp.g = -p;
  qp.A_eq = MatrixXd::Zero(0, n);
  qp.b_eq = VectorXd::Zero(0);
  qp.A_in = MatrixXd::Zero(0, n);
  qp.b_in = VectorXd::Zero(0);
  qp.lower = VectorXd::Constant(n, -1.0);
  qp.upper = VectorXd::Constant(n, 1.0);
  qp.lower[3] = -kInf;  // p[3] = 5 clamps to 1 through upper only
  qp.upper[4] = kInf;   // p[4] = −7 clamps to −1 through lower only
  const VectorXd expected = p.cwiseMax(qp.lower).cwiseMin(qp.upper);
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  // closed form; ipopt's bound multipliers converge to 1e-9, x to about the same
  EXPECT_LT((solution.x - expected).lpNorm<Eigen::Infinity>(), 1e-6);
  // ½|x|² − pᵀx of the clamp, same tolerance
  EXPECT_NEAR(solution.objective, 0.5 * expected.squaredNorm() - p.dot(expected), 1e-6);
  // honor_original_bounds keeps x inside the box, so no bound may be violated at all
  EXPECT_EQ(qp.Violation(solution.x), 0.0);
}

// projection of p onto the halfspace aᵀx ≥ c with aᵀp < c: x = p + (c − aᵀp)/|a|² a
TEST(IpoptQpSolverTest, ProjectionOntoHalfspaceIsClosedForm) {
  const int n = 4;
  QuadraticProgram qp;
  qp.H = MatrixXd::Identity(n, n);
  VectorXd p(n), a(n);
  p << 1.0, -2.0, 0.5, 3.0;
  a << 1.0, 2.0, -1.0, 0.5;
  const double c = 4.0;  // aᵀp = −2.0
  qp.g = -p;
  qp.A_eq = MatrixXd::Zero(0, n);
  qp.b_eq = VectorXd::Zero(0);
  qp.A_in = a.transpose();
  qp.b_in = VectorXd::Constant(1, c);
  qp.lower = VectorXd::Constant(n, -kInf);
  qp.upper = VectorXd::Constant(n, 10.0);  // far from active
  const VectorXd expected = p + (c - a.dot(p)) / a.squaredNorm() * a;
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  // closed form; ipopt converges to a kkt error of 1e-9 on a perfectly conditioned problem
  EXPECT_LT((solution.x - expected).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_NEAR(solution.objective, 0.5 * expected.squaredNorm() - p.dot(expected), 1e-6);
  // the active inequality must hold to the solver's feasibility rule, 1e-7 absolute here
  EXPECT_LT(qp.Violation(solution.x), 1e-7);
}

// min ½|x|² s.t. x₁ + x₂ ≥ 2 and x₁ ≤ 0.5: both active, x = (0.5, 1.5), multipliers 1.5 and 1
TEST(IpoptQpSolverTest, ActiveInequalityAndBound) {
  QuadraticProgram qp;
  qp.H = MatrixXd::Identity(2, 2);
  qp.g = VectorXd::Zero(2);
  qp.A_eq = MatrixXd::Zero(0, 2);
  qp.b_eq = VectorXd::Zero(0);
  qp.A_in = MatrixXd::Ones(1, 2);
  qp.b_in = VectorXd::Constant(1, 2.0);
  qp.lower = VectorXd::Constant(2, -kInf);
  qp.upper = VectorXd::Constant(2, kInf);
  qp.upper[0] = 0.5;
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  // closed form; both multipliers are O(1), so x is as accurate as the kkt error, ~1e-9
  EXPECT_NEAR(solution.x[0], 0.5, 1e-6);
  EXPECT_NEAR(solution.x[1], 1.5, 1e-6);
  // ½(0.25 + 2.25)
  EXPECT_NEAR(solution.objective, 1.25, 1e-6);
  EXPECT_LT(qp.Violation(solution.x), 1e-7);  // the feasibility rule, 1e-7 absolute here
}

TEST(IpoptQpSolverTest, RandomFeasibleProblemsAreSolvedToKkt) {
  IpoptQpSolver solver;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const FeasibleProblem p = RandomFeasibleProblem(30, 10, 15, seed);
    const QuadraticProgram& qp = p.qp;
    const QpSolution solution = solver.Solve(qp);
    ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
    // the solver's own feasibility rule: 10·1e-8 plus rounding, with right-hand sides of ~10
    EXPECT_LT(qp.Violation(solution.x), 1e-7);
    // x0 is feasible, so the minimum is no worse (1e-9 relative for ipopt's final accuracy)
    EXPECT_LE(solution.objective, qp.Objective(p.x0) + 1e-9 * (1 + std::abs(qp.Objective(p.x0))));
    // the objective returned is the one of the x returned
    EXPECT_NEAR(solution.objective, qp.Objective(solution.x),
                1e-12 * (1 + std::abs(solution.objective)));
    // variational inequality along the feasible direction x0 − x: ∇f(x)ᵀ(x0 − x) ≥ 0, to the
    // kkt error 1e-9 times the multipliers' and direction's scale (~1e2 here)
    const VectorXd gradient = qp.H * solution.x + qp.g;
    EXPECT_GE(gradient.dot(p.x0 - solution.x), -1e-6 * (1 + gradient.norm()));
    // kkt: constraints active to 1e-6 (interior-point slacks of inactive ones are ≥ ~1e-3 here)
    // carry least-squares multipliers that make the gradient vanish to 1e-6 relative, and
    // those of inequalities and bounds are not negative beyond 1e-6 relative
    double min_multiplier = 0;
    const double residual = KktResidual(qp, solution.x, 1e-6, &min_multiplier);
    const double scale = 1 + gradient.lpNorm<Eigen::Infinity>();
    EXPECT_LT(residual, 1e-6 * scale);
    EXPECT_GT(min_multiplier, -1e-6 * scale);
  }
}

// the torque optimisation's scale: right-hand sides of order 1e3 and still equality residuals
// below its 1e-6 absolute requirement
TEST(IpoptQpSolverTest, LargeRightHandSidesMeetAbsoluteTolerance) {
  FeasibleProblem p = RandomFeasibleProblem(94, 50, 32, 5);
  QuadraticProgram& qp = p.qp;
  const double scale = 1e3 / qp.b_eq.lpNorm<Eigen::Infinity>();
  qp.A_eq *= scale;  // |b_eq| = 1e3 at the same x0
  qp.b_eq *= scale;
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  EXPECT_NEAR(qp.b_eq.lpNorm<Eigen::Infinity>(), 1e3, 1e-9);  // the premise of this test
  // the project's requirement, absolute
  EXPECT_LT((qp.A_eq * solution.x - qp.b_eq).lpNorm<Eigen::Infinity>(), 1e-6);
  // and the solver's own rule, 10·1e-8 + 1e-12·(1 + 1e3)
  EXPECT_LT(qp.Violation(solution.x), 1.02e-7);
}

// x ≥ 1 through A_in and x ≤ 0 through upper
TEST(IpoptQpSolverTest, InfeasibleInequalityAndBoundIsNotSolved) {
  const int n = 3;
  QuadraticProgram qp;
  qp.H = MatrixXd::Identity(n, n);
  qp.g = VectorXd::Ones(n);
  qp.A_eq = MatrixXd::Zero(0, n);
  qp.b_eq = VectorXd::Zero(0);
  qp.A_in = MatrixXd::Identity(n, n);
  qp.b_in = VectorXd::Ones(n);
  qp.lower = VectorXd::Constant(n, -kInf);
  qp.upper = VectorXd::Zero(n);
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  // exact: any of the two is acceptable, kSolved never is
  EXPECT_TRUE(solution.status == QpStatus::kInfeasible || solution.status == QpStatus::kFailed)
      << QpStatusName(solution.status);
}

// x₁ = 1 and x₁ = 2: inconsistent (and rank-deficient) equalities
TEST(IpoptQpSolverTest, InconsistentEqualitiesAreNotSolved) {
  const int n = 3;
  QuadraticProgram qp;
  qp.H = MatrixXd::Identity(n, n);
  qp.g = VectorXd::Zero(n);
  qp.A_eq = MatrixXd::Zero(2, n);
  qp.A_eq(0, 0) = 1;
  qp.A_eq(1, 0) = 1;
  qp.b_eq = Eigen::Vector2d(1.0, 2.0);
  qp.A_in = MatrixXd::Zero(0, n);
  qp.b_in = VectorXd::Zero(0);
  qp.lower = VectorXd::Constant(n, -kInf);
  qp.upper = VectorXd::Constant(n, kInf);
  IpoptQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  EXPECT_NE(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);  // exact
}

TEST(IpoptQpSolverTest, EmptyBoundIntervalIsInfeasible) {
  QuadraticProgram qp = EqualityProblem(4, 1, 3);
  qp.lower[2] = 1.0;
  qp.upper[2] = 0.0;
  IpoptQpSolver solver;
  // found before ipopt runs, so exactly kInfeasible with no iterations
  const QpSolution solution = solver.Solve(qp);
  EXPECT_EQ(solution.status, QpStatus::kInfeasible);
  EXPECT_EQ(solution.iterations, 0);
}

TEST(IpoptQpSolverTest, AllVariablesFixed) {
  QuadraticProgram qp = EqualityProblem(3, 1, 4);
  qp.lower = Eigen::Vector3d(1.0, -2.0, 0.5);
  qp.upper = qp.lower;
  qp.b_eq = qp.A_eq * qp.lower;  // consistent with the fixed point
  IpoptQpSolver solver;
  QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  EXPECT_EQ(solution.x, qp.lower);  // exact: x is the bounds themselves
  qp.b_eq[0] += 1.0;                // now the fixed point misses the equality by 1
  solution = solver.Solve(qp);
  EXPECT_EQ(solution.status, QpStatus::kInfeasible);
}

TEST(IpoptQpSolverTest, IterationLimitIsFailed) {
  const FeasibleProblem p = RandomFeasibleProblem(30, 10, 15, 2);
  IpoptQpOptions options;
  options.max_iterations = 1;
  IpoptQpSolver solver(options);
  const QpSolution solution = solver.Solve(p.qp);
  // one interior-point iteration cannot reach a 1e-9 kkt error with active inequalities
  EXPECT_EQ(solution.status, QpStatus::kFailed) << QpStatusName(solution.status);
  EXPECT_LE(solution.iterations, 1);  // the limit is ipopt's iteration count
}

TEST(IpoptQpSolverTest, NanInGradientThrows) {
  QuadraticProgram qp = EqualityProblem(5, 2, 7);
  qp.g[3] = std::numeric_limits<double>::quiet_NaN();
  IpoptQpSolver solver;
  EXPECT_THROW(solver.Solve(qp), Error);
}

TEST(IpoptQpSolverTest, WrongSizeThrows) {
  QuadraticProgram qp = EqualityProblem(5, 2, 7);
  qp.upper = VectorXd::Constant(4, kInf);
  IpoptQpSolver solver;
  EXPECT_THROW(solver.Solve(qp), Error);
}

TEST(IpoptQpSolverTest, WarmStartRepeatsTheSolution) {
  const FeasibleProblem p = RandomFeasibleProblem(30, 10, 15, 3);
  IpoptQpSolver solver;
  const QpSolution first = solver.Solve(p.qp);
  const QpSolution second = solver.Solve(p.qp);  // warm: from first's primal-dual point
  ASSERT_EQ(first.status, QpStatus::kSolved) << QpStatusName(first.status);
  ASSERT_EQ(second.status, QpStatus::kSolved) << QpStatusName(second.status);
  // the minimiser is unique (H ≻ 0) and both runs reach a kkt error of 1e-9
  EXPECT_LT((second.x - first.x).lpNorm<Eigen::Infinity>(), 1e-8);
  // starting at the solution must save iterations (measured: 1-3 against ~15)
  EXPECT_LT(second.iterations, first.iterations);
}

TEST(IpoptQpSolverTest, SizeChangeBetweenSolves) {
  IpoptQpSolver solver;
  const QuadraticProgram small = EqualityProblem(20, 5, 21);
  const QuadraticProgram large = EqualityProblem(25, 8, 22);
  ASSERT_EQ(solver.Solve(small).status, QpStatus::kSolved);
  const QpSolution solution = solver.Solve(large);  // cold again: the sizes differ
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  // as in EqualityConstrainedMatchesKktSolution
  EXPECT_LT(RelativeError(solution.x, KktSolution(large)), 1e-6);
  // a cold solve is deterministic: a fresh solver gives the same x to rounding
  IpoptQpSolver fresh;
  const QpSolution reference = fresh.Solve(large);
  ASSERT_EQ(reference.status, QpStatus::kSolved);
  EXPECT_LT((solution.x - reference.x).lpNorm<Eigen::Infinity>(), 1e-8);
  // and back to the first size: a fresh start from the other problem's sizes
  const QpSolution again = solver.Solve(small);
  ASSERT_EQ(again.status, QpStatus::kSolved) << QpStatusName(again.status);
  EXPECT_LT(RelativeError(again.x, KktSolution(small)), 1e-6);
}

// a control loop's use: each qp a small change of the previous one, warm against cold
TEST(IpoptQpSolverTest, WarmStartedSequenceMatchesColdSolves) {
  const FeasibleProblem p = RandomFeasibleProblem(40, 12, 20, 9);
  std::mt19937 rng(10);
  const VectorXd g_direction = RandomMatrix(40, 1, rng);
  const VectorXd x_direction = RandomMatrix(40, 1, rng);
  IpoptQpSolver warm;
  IpoptQpOptions cold_options;
  cold_options.warm_start = false;
  IpoptQpSolver cold(cold_options);
  int warm_iterations = 0, cold_iterations = 0;
  for (int step = 0; step < 20; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    QuadraticProgram qp = p.qp;
    const double s = 0.05 * step;
    qp.g += s * g_direction;
    const VectorXd shift = 0.1 * s * x_direction;  // keeps x0 + shift feasible
    qp.b_eq += qp.A_eq * shift;
    qp.b_in += qp.A_in * shift;
    qp.lower += shift;
    qp.upper += shift;
    const QpSolution a = warm.Solve(qp);
    const QpSolution b = cold.Solve(qp);
    ASSERT_EQ(a.status, QpStatus::kSolved) << QpStatusName(a.status);
    ASSERT_EQ(b.status, QpStatus::kSolved) << QpStatusName(b.status);
    // the same unique minimiser, each to a kkt error of 1e-9 on a problem of condition ~1e3
    EXPECT_LT(RelativeError(a.x, b.x), 1e-6);
    warm_iterations += a.iterations;
    cold_iterations += b.iterations;
  }
  // the point of the warm start (measured: about a third of the cold iterations)
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(IpoptQpSolverTest, PrintsNothing) {
  const FeasibleProblem p = RandomFeasibleProblem(10, 3, 4, 12);
  ::testing::internal::CaptureStdout();
  {
    IpoptQpSolver solver;
    solver.Solve(p.qp);
    solver.Solve(p.qp);
  }
  const std::string output = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(output, "");  // exact: no banner, no iteration log
}

}  // namespace
}  // namespace hbal
