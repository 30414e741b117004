#include "qp/active_set_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "model/util/error.h"
#include "qp/ipopt_qp_solver.h"
#include "qp/qp.h"
#include "qp_test_util.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using testing::RandomMatrix;
using testing::RelativeError;

constexpr double kInf = std::numeric_limits<double>::infinity();

double Uniform(std::mt19937& rng) { return std::uniform_real_distribution<double>(0, 1)(rng); }

// the solver's own guarantee: feasibility_tolerance·(1 + the largest |right-hand side|)
double Tolerance(const QuadraticProgram& qp, double feasibility_tolerance = 1e-9) {
  double scale = 0;
  if (qp.b_eq.size() > 0) scale = std::max(scale, qp.b_eq.lpNorm<Eigen::Infinity>());
  if (qp.b_in.size() > 0) scale = std::max(scale, qp.b_in.lpNorm<Eigen::Infinity>());
  for (int i = 0; i < qp.variables(); ++i) {
    if (std::isfinite(qp.lower[i])) scale = std::max(scale, std::abs(qp.lower[i]));
    if (std::isfinite(qp.upper[i])) scale = std::max(scale, std::abs(qp.upper[i]));
  }
  return feasibility_tolerance * (1 + scale);
}

// a qp with no constraints at all, for the tests to add to
QuadraticProgram EmptyProblem(const MatrixXd& H, const VectorXd& g) {
  const int n = static_cast<int>(g.size());
  QuadraticProgram qp;
  qp.H = H;
  qp.g = g;
  qp.A_eq = MatrixXd::Zero(0, n);
  qp.b_eq = VectorXd::Zero(0);
  qp.A_in = MatrixXd::Zero(0, n);
  qp.b_in = VectorXd::Zero(0);
  qp.lower = VectorXd::Constant(n, -kInf);
  qp.upper = VectorXd::Constant(n, kInf);
  return qp;
}

// an orthonormal basis of the null space of A: the lu's kernel, gram-schmidt twice
MatrixXd NullBasis(const MatrixXd& A) {
  const int n = static_cast<int>(A.cols());
  if (A.rows() == 0) return MatrixXd::Identity(n, n);
  MatrixXd N = A.fullPivLu().kernel();
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < N.cols(); ++j) {
      for (int i = 0; i < j; ++i) N.col(j) -= N.col(i).dot(N.col(j)) * N.col(i);
      N.col(j).normalize();
    }
  }
  return N;
}

enum class Curvature {
  kDefinite,       // H positive definite
  kNullSpaceOnly,  // H singular, positive definite only on the null space of A_eq
};

// a qp built around a point x0 that meets every constraint (some inequalities and bounds
// exactly), so it is feasible; bounds are finite with probability 0.35 each
QuadraticProgram RandomFeasibleProblem(int n, int m_eq, int m_in, Curvature curvature,
                                       std::mt19937& rng) {
  const VectorXd x0 = 3 * RandomMatrix(n, 1, rng);
  const MatrixXd A_eq = RandomMatrix(m_eq, n, rng);
  MatrixXd H;
  if (curvature == Curvature::kDefinite) {
    const MatrixXd L = RandomMatrix(n, n, rng);
    H = L * L.transpose() / n + 0.05 * MatrixXd::Identity(n, n);
  } else {
    // curvature on the null space, plus some along half the range of A_eqᵀ: the rest of the
    // range is flat (H has rank below n)
    const MatrixXd N = NullBasis(A_eq);
    const MatrixXd B = RandomMatrix(static_cast<int>(N.cols()), static_cast<int>(N.cols()), rng);
    H = N * (B * B.transpose() / n + 0.05 * MatrixXd::Identity(N.cols(), N.cols())) * N.transpose();
    const MatrixXd Y = A_eq.topRows(m_eq / 2).transpose();
    H += Y * Y.transpose() / n;
    H = 0.5 * (H + H.transpose());
  }
  QuadraticProgram qp = EmptyProblem(H, 5 * RandomMatrix(n, 1, rng));
  qp.A_eq = A_eq;
  qp.b_eq = A_eq * x0;
  qp.A_in = RandomMatrix(m_in, n, rng);
  qp.b_in = qp.A_in * x0;
  for (int i = 0; i < m_in; ++i) qp.b_in[i] -= Uniform(rng) < 0.3 ? 0.0 : 2 * Uniform(rng);
  for (int i = 0; i < n; ++i) {
    if (Uniform(rng) < 0.35) qp.lower[i] = x0[i] - (Uniform(rng) < 0.3 ? 0.0 : Uniform(rng));
    if (Uniform(rng) < 0.35) qp.upper[i] = x0[i] + (Uniform(rng) < 0.3 ? 0.0 : Uniform(rng));
  }
  return qp;
}

// the torque optimisation's shape: x = (θ̈ 38, τ 32, f 24), M θ̈ − Sᵀτ − J_pᵀf = −h and
// J_c θ̈ = −c (50 equalities), 4 pyramid faces per corner (32 rows) and f_z ≥ 0 (8 bounds).
// the τ block of H is W_u BᵀB (rank 5) + w_tau I: singular when w_tau = 0. built around a
// feasible point with some corners unloaded and some forces on a pyramid edge; with
// torque_limits, |τ| ≤ 1.1 max |τ₀| as well (64 more bounds, on the variables the equation of
// motion gives)
QuadraticProgram TorqueShapedProblem(double w_tau, std::mt19937& rng, bool torque_limits = false) {
  const int na = 38, nu = 32, nf = 24, corners = 8, nc = 12;
  const int n = na + nu + nf;
  const double mu = 0.8;
  const MatrixXd L = RandomMatrix(na, na, rng);
  const MatrixXd M = L * L.transpose() / na + 0.2 * MatrixXd::Identity(na, na);
  const MatrixXd Jp = 0.3 * RandomMatrix(nf, na, rng);
  const MatrixXd Jc = RandomMatrix(nc, na, rng);
  const MatrixXd B = 0.5 * RandomMatrix(5, nu, rng);
  MatrixXd H = MatrixXd::Zero(n, n);
  H.topLeftCorner(na, na).setIdentity();
  H.block(na, na, nu, nu) = B.transpose() * B + w_tau * MatrixXd::Identity(nu, nu);
  H.bottomRightCorner(nf, nf) = 1e-3 * MatrixXd::Identity(nf, nf);
  VectorXd g(n);
  g << -RandomMatrix(na, 1, rng), -20 * B.transpose() * RandomMatrix(5, 1, rng), VectorXd::Zero(nf);
  QuadraticProgram qp = EmptyProblem(H, g);

  VectorXd x0(n);
  x0 << RandomMatrix(na, 1, rng), 10 * RandomMatrix(nu, 1, rng), VectorXd::Zero(nf);
  for (int c = 0; c < corners; ++c) {
    const double fz = Uniform(rng) < 0.25 ? 0.0 : 150 * Uniform(rng);
    x0[na + nu + 3 * c] = mu * fz * (Uniform(rng) < 0.25 ? 1.0 : 2 * Uniform(rng) - 1);
    x0[na + nu + 3 * c + 1] = mu * fz * (2 * Uniform(rng) - 1);
    x0[na + nu + 3 * c + 2] = fz;
  }
  qp.A_eq = MatrixXd::Zero(na + nc, n);
  qp.A_eq.topLeftCorner(na, na) = M;
  qp.A_eq.block(6, na, nu, nu) = -MatrixXd::Identity(nu, nu);  // Sᵀ: the first 6 unactuated
  qp.A_eq.block(0, na + nu, na, nf) = -Jp.transpose();
  qp.A_eq.bottomLeftCorner(nc, na) = Jc;
  qp.b_eq = qp.A_eq * x0;
  qp.A_in = MatrixXd::Zero(4 * corners, n);
  qp.b_in = VectorXd::Zero(4 * corners);
  for (int c = 0; c < corners; ++c) {
    for (int face = 0; face < 4; ++face) {
      qp.A_in(4 * c + face, na + nu + 3 * c + face / 2) = face % 2 == 0 ? -1.0 : 1.0;
      qp.A_in(4 * c + face, na + nu + 3 * c + 2) = mu;
    }
    qp.lower[na + nu + 3 * c + 2] = 0;
  }
  if (torque_limits) {
    const double limit = 1.1 * x0.segment(na, nu).lpNorm<Eigen::Infinity>();
    qp.lower.segment(na, nu).setConstant(-limit);
    qp.upper.segment(na, nu).setConstant(limit);
  }
  return qp;
}

// stationarity, complementary slackness and dual feasibility at the solver's own multipliers
void ExpectKkt(const QuadraticProgram& qp, const QpSolution& solution,
               const ActiveSetQpSolver& solver) {
  const VectorXd& x = solution.x;
  const VectorXd& lambda = solver.inequality_multipliers();
  const VectorXd& lower = solver.lower_multipliers();
  const VectorXd& upper = solver.upper_multipliers();
  ASSERT_EQ(lambda.size(), qp.A_in.rows());
  ASSERT_EQ(lower.size(), qp.variables());
  ASSERT_EQ(upper.size(), qp.variables());
  // dual feasibility holds exactly: the method keeps every multiplier ≥ 0
  EXPECT_GE(lambda.size() > 0 ? lambda.minCoeff() : 0.0, 0.0);
  EXPECT_GE(lower.minCoeff(), 0.0);
  EXPECT_GE(upper.minCoeff(), 0.0);
  // a row with a positive multiplier lies on its boundary, to the rounding of A x (1e-9 of
  // the right-hand sides' scale): complementary slackness
  const double on_boundary = Tolerance(qp);
  for (int j = 0; j < lambda.size(); ++j) {
    if (lambda[j] > 0) {
      EXPECT_LE(std::abs(qp.A_in.row(j).dot(x) - qp.b_in[j]), on_boundary);
    }
  }
  for (int i = 0; i < qp.variables(); ++i) {
    if (lower[i] > 0) {
      EXPECT_LE(std::abs(x[i] - qp.lower[i]), on_boundary);
    }
    if (upper[i] > 0) {
      EXPECT_LE(std::abs(x[i] - qp.upper[i]), on_boundary);
    }
  }
  // Hx + g − A_inᵀλ − μ_l + μ_u = A_eqᵀν for the least-squares ν: the residual is rounding,
  // 1e-8 of the terms' size (the reduced problem's condition is ~1e4-1e6)
  VectorXd r = qp.H * x + qp.g - lower + upper;
  if (qp.A_in.rows() > 0) r -= qp.A_in.transpose() * lambda;
  double size = 1 + (qp.H * x).lpNorm<Eigen::Infinity>() + qp.g.lpNorm<Eigen::Infinity>() +
                lower.lpNorm<Eigen::Infinity>() + upper.lpNorm<Eigen::Infinity>();
  if (qp.A_in.rows() > 0) size += (qp.A_in.transpose() * lambda).lpNorm<Eigen::Infinity>();
  if (qp.A_eq.rows() > 0) {
    const VectorXd nu = qp.A_eq.transpose().colPivHouseholderQr().solve(r);
    r -= qp.A_eq.transpose() * nu;
  }
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-8 * size);
}

// the reference: ipopt told to stop at a scaled kkt error of 1e-12 (its default is 1e-9) and
// 1e-10 infeasibility, each problem cold
IpoptQpOptions TightIpopt() {
  IpoptQpOptions options;
  options.tolerance = 1e-12;
  options.feasibility_tolerance = 1e-10;
  options.max_iterations = 500;
  options.warm_start = false;
  return options;
}

// solves with both backends and checks the answer: status, feasibility, kkt, and agreement
// with ipopt on x and the objective
void ExpectAgreesWithIpopt(const QuadraticProgram& qp, ActiveSetQpSolver* solver,
                           IpoptQpSolver* ipopt) {
  const QpSolution solution = solver->Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved) << QpStatusName(solution.status);
  // the solver's promise for a kSolved x
  EXPECT_LE(qp.Violation(solution.x), Tolerance(qp));
  EXPECT_DOUBLE_EQ(solution.objective, qp.Objective(solution.x));
  ExpectKkt(qp, solution, *solver);
  const QpSolution reference = ipopt->Solve(qp);
  ASSERT_EQ(reference.status, QpStatus::kSolved) << QpStatusName(reference.status);
  // the minimiser is unique and ipopt's is within ~1e-9 of it (TightIpopt): 1e-6 relative
  // leaves room for ipopt's ill-conditioned ends
  EXPECT_LT(RelativeError(solution.x, reference.x), 1e-6);
  EXPECT_NEAR(solution.objective, reference.objective, 1e-6 * (1 + std::abs(reference.objective)));
}

TEST(ActiveSetQpSolverTest, NameIsActiveSet) {
  ActiveSetQpSolver solver;
  EXPECT_EQ(solver.name(), "active_set");
}

// no constraints: x = −H⁻¹g, found with no dual step
TEST(ActiveSetQpSolverTest, UnconstrainedIsNewtonStep) {
  std::mt19937 rng(1);
  const MatrixXd L = RandomMatrix(12, 12, rng);
  const QuadraticProgram qp =
      EmptyProblem(L * L.transpose() + MatrixXd::Identity(12, 12), RandomMatrix(12, 1, rng));
  ActiveSetQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved);
  const VectorXd expected = -qp.H.ldlt().solve(qp.g);
  // two cholesky solves of a matrix of condition ~1e2: rounding only
  EXPECT_LT(RelativeError(solution.x, expected), 1e-12);
  EXPECT_EQ(solution.iterations, 0);
}

// equalities only: the kkt system [H A_eqᵀ; A_eq 0] solved directly
TEST(ActiveSetQpSolverTest, EqualitiesMatchKktSolve) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    std::mt19937 rng(100 + seed);
    QuadraticProgram qp = RandomFeasibleProblem(25, 10, 0, Curvature::kDefinite, rng);
    qp.lower.setConstant(-kInf);
    qp.upper.setConstant(kInf);
    const int n = 25, m = 10;
    MatrixXd kkt = MatrixXd::Zero(n + m, n + m);
    kkt << qp.H, qp.A_eq.transpose(), qp.A_eq, MatrixXd::Zero(m, m);
    VectorXd rhs(n + m);
    rhs << -qp.g, qp.b_eq;
    const VectorXd expected = kkt.fullPivLu().solve(rhs).head(n);
    ActiveSetQpSolver solver;
    const QpSolution solution = solver.Solve(qp);
    ASSERT_EQ(solution.status, QpStatus::kSolved);
    // two direct solves of a system of condition ~1e4: agreement to 1e-10
    EXPECT_LT(RelativeError(solution.x, expected), 1e-10) << "seed " << seed;
    EXPECT_LT((qp.A_eq * solution.x - qp.b_eq).lpNorm<Eigen::Infinity>(), 1e-10);
  }
}

// redundant but consistent equalities (a row repeated as a combination of others) are fine
TEST(ActiveSetQpSolverTest, RankDeficientEqualities) {
  std::mt19937 rng(7);
  QuadraticProgram qp = RandomFeasibleProblem(15, 6, 4, Curvature::kDefinite, rng);
  QuadraticProgram redundant = qp;
  redundant.A_eq.conservativeResize(8, 15);
  redundant.b_eq.conservativeResize(8);
  redundant.A_eq.row(6) = qp.A_eq.row(0) - 2 * qp.A_eq.row(3);
  redundant.b_eq[6] = qp.b_eq[0] - 2 * qp.b_eq[3];
  redundant.A_eq.row(7) = qp.A_eq.row(5);
  redundant.b_eq[7] = qp.b_eq[5];
  ActiveSetQpSolver solver;
  const QpSolution a = solver.Solve(qp);
  const QpSolution b = solver.Solve(redundant);
  ASSERT_EQ(a.status, QpStatus::kSolved);
  ASSERT_EQ(b.status, QpStatus::kSolved);
  // the same feasible set, so the same minimiser up to the rounding of two factorisations
  EXPECT_LT(RelativeError(b.x, a.x), 1e-9);
}

// H = I: the minimiser is the clamp of p to the box, exactly
TEST(ActiveSetQpSolverTest, BoxProjectionIsClamp) {
  VectorXd p(6);
  p << 3.0, -2.0, 0.25, 5.0, -7.0, 0.0;
  QuadraticProgram qp = EmptyProblem(MatrixXd::Identity(6, 6), -p);
  qp.lower.setConstant(-1);
  qp.upper.setConstant(1);
  qp.lower[3] = -kInf;  // 5 clamps through the upper bound alone
  qp.upper[4] = kInf;   // −7 through the lower one alone
  ActiveSetQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved);
  const VectorXd expected = p.cwiseMax(qp.lower).cwiseMin(qp.upper);
  // each step moves one coordinate onto its bound: exact to the last bit or two
  EXPECT_LT((solution.x - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_EQ(qp.Violation(solution.x), 0.0);
  // clamped coordinates are 0, 1, 3 and 4; their multipliers are |p − x|
  EXPECT_EQ(solver.active_set().size(), 4u);
  EXPECT_NEAR(solver.upper_multipliers()[0], 2.0, 1e-14);
  EXPECT_NEAR(solver.lower_multipliers()[4], 6.0, 1e-14);
}

// projection onto the halfspace aᵀx ≥ c: x = p + (c − aᵀp)/|a|² a
TEST(ActiveSetQpSolverTest, HalfspaceProjection) {
  VectorXd p(4), a(4);
  p << 1.0, -2.0, 0.5, 3.0;
  a << 1.0, 2.0, -1.0, 0.5;
  QuadraticProgram qp = EmptyProblem(MatrixXd::Identity(4, 4), -p);
  qp.A_in = a.transpose();
  qp.b_in = VectorXd::Constant(1, 4.0);
  ActiveSetQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved);
  const VectorXd expected = p + (4.0 - a.dot(p)) / a.squaredNorm() * a;
  // one full step: rounding only
  EXPECT_LT((solution.x - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_EQ(solution.iterations, 1);
  // the multiplier is (c − aᵀp)/|a|²
  EXPECT_NEAR(solver.inequality_multipliers()[0], (4.0 - a.dot(p)) / a.squaredNorm(), 1e-14);
}

// H singular but positive definite where the equality leaves freedom: x₂ is fixed at 3 and
// ½x₁² + x₁ + 5x₂ is minimised at x₁ = −1
TEST(ActiveSetQpSolverTest, SingularHessianDefiniteOnNullSpace) {
  MatrixXd H = MatrixXd::Zero(2, 2);
  H(0, 0) = 1;
  VectorXd g(2);
  g << 1, 5;
  QuadraticProgram qp = EmptyProblem(H, g);
  qp.A_eq = (MatrixXd(1, 2) << 0, 2).finished();
  qp.b_eq = VectorXd::Constant(1, 6);
  ActiveSetQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved);
  // exact arithmetic on small integers
  EXPECT_NEAR(solution.x[0], -1, 1e-15);
  EXPECT_NEAR(solution.x[1], 3, 1e-15);
  // with no equality H is singular where g pushes: unbounded, so never solved
  qp.A_eq = MatrixXd::Zero(0, 2);
  qp.b_eq = VectorXd::Zero(0);
  EXPECT_EQ(solver.Solve(qp).status, QpStatus::kFailed);
}

// a sole corner pushed down into the floor: f = 0, where f_z ≥ 0 and the four pyramid faces
// (five rows in three unknowns, all dependent) meet
TEST(ActiveSetQpSolverTest, DegenerateVertexOfThePyramid) {
  VectorXd target(3);
  target << 0.3, -0.2, -5.0;
  QuadraticProgram qp = EmptyProblem(MatrixXd::Identity(3, 3), -target);
  qp.A_in = MatrixXd::Zero(4, 3);
  for (int face = 0; face < 4; ++face) {
    qp.A_in(face, face / 2) = face % 2 == 0 ? -1.0 : 1.0;
    qp.A_in(face, 2) = 0.7;
  }
  qp.b_in = VectorXd::Zero(4);
  qp.lower[2] = 0;
  ActiveSetQpSolver solver;
  const QpSolution solution = solver.Solve(qp);
  ASSERT_EQ(solution.status, QpStatus::kSolved);
  // the apex of the pyramid, to rounding
  EXPECT_LT(solution.x.lpNorm<Eigen::Infinity>(), 1e-14);
  ExpectKkt(qp, solution, solver);
}

TEST(ActiveSetQpSolverTest, RandomProblemsAgreeWithIpopt) {
  struct Shape {
    int n, m_eq, m_in;
  };
  const Shape shapes[] = {{3, 0, 2}, {8, 2, 6}, {15, 5, 12}, {30, 10, 25}, {60, 20, 40}};
  ActiveSetQpSolver solver;
  IpoptQpSolver ipopt(TightIpopt());
  int with_active_rows = 0, with_active_bounds = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    for (const Shape& s : shapes) {
      std::mt19937 rng(1000 * seed + s.n);
      const Curvature curvature =
          s.m_eq > 0 && seed % 2 == 1 ? Curvature::kNullSpaceOnly : Curvature::kDefinite;
      const QuadraticProgram qp = RandomFeasibleProblem(s.n, s.m_eq, s.m_in, curvature, rng);
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " n " << s.n);
      ExpectAgreesWithIpopt(qp, &solver, &ipopt);
      // the minimiser's active set, by its multipliers (ExpectKkt checked they are consistent)
      const VectorXd& lambda = solver.inequality_multipliers();
      if (lambda.size() > 0 && lambda.maxCoeff() > 0) ++with_active_rows;
      if (solver.lower_multipliers().maxCoeff() > 0 || solver.upper_multipliers().maxCoeff() > 0) {
        ++with_active_bounds;
      }
    }
  }
  // not a count of the loop's own trips: agreement on problems whose minimiser is interior
  // would test a linear solve only. most must end on inequality rows and on bounds (measured:
  // 187 and 185 of 200), and some must not (so the interior case is compared as well)
  EXPECT_GE(with_active_rows, 150);
  EXPECT_GE(with_active_bounds, 150);
  EXPECT_LT(with_active_rows, 200);
}

// no equalities (the condensed torque qp's case: Z = I), with and without coordinates that no
// inequality or bound touches (the joint couplings' λ), again against ipopt; the solves
// alternate between the two shapes so that the buffers the no-equality path trades
// (C, G) are reused either way
TEST(ActiveSetQpSolverTest, NoEqualitiesAgreeWithIpopt) {
  ActiveSetQpSolver solver;
  IpoptQpSolver ipopt(TightIpopt());
  int with_active_rows = 0;
  for (unsigned seed = 0; seed < 30; ++seed) {
    for (const int untouched : {0, 4}) {
      std::mt19937 rng(77 * seed + untouched);
      const int touched = 16 - untouched;
      QuadraticProgram qp = RandomFeasibleProblem(touched, 0, 12, Curvature::kDefinite, rng);
      if (untouched > 0) {
        // free coordinates appended, coupled to the others through H (still definite)
        const MatrixXd L = RandomMatrix(16, 16, rng);
        MatrixXd H = L * L.transpose() / 16 + 0.05 * MatrixXd::Identity(16, 16);
        H.topLeftCorner(touched, touched) += qp.H;
        QuadraticProgram wide = EmptyProblem(H, VectorXd::Zero(16));
        wide.g << qp.g, 5 * RandomMatrix(untouched, 1, rng);
        wide.A_in = MatrixXd::Zero(qp.A_in.rows(), 16);
        wide.A_in.leftCols(touched) = qp.A_in;
        wide.b_in = qp.b_in;
        wide.lower.head(touched) = qp.lower;
        wide.upper.head(touched) = qp.upper;
        qp = wide;
      }
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " untouched " << untouched);
      ExpectAgreesWithIpopt(qp, &solver, &ipopt);
      if (solver.inequality_multipliers().maxCoeff() > 0) ++with_active_rows;
    }
  }
  // most minimisers lie on some row, else this compares linear solves only (measured: 60 of 60)
  EXPECT_GE(with_active_rows, 40);
}

TEST(ActiveSetQpSolverTest, TorqueShapedProblemsAgreeWithIpopt) {
  ActiveSetQpSolver solver;
  IpoptQpSolver ipopt(TightIpopt());
  for (unsigned seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(5000 + seed);
    // W_τ = 0 (the τ block of H has rank 5) for most, a small W_τ for the rest; torque
    // limits on a third
    const QuadraticProgram qp = TorqueShapedProblem(seed % 4 == 0 ? 1e-3 : 0.0, rng, seed % 3 == 1);
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    ExpectAgreesWithIpopt(qp, &solver, &ipopt);
  }
}

// the kinds of infeasibility: contradictory rows, a violated nonnegative combination, an
// equality out of reach of the box, inconsistent equalities, an empty bound interval, and
// contradictory pyramid faces in the torque optimisation's shape
QuadraticProgram RandomInfeasibleProblem(int kind, std::mt19937& rng) {
  const int size = 4 + static_cast<int>(20 * Uniform(rng));
  QuadraticProgram qp =
      kind == 5 ? TorqueShapedProblem(0.0, rng)
                : RandomFeasibleProblem(size, size / 4, size / 2, Curvature::kDefinite, rng);
  const int n = qp.variables();
  const int m_in = static_cast<int>(qp.A_in.rows());
  switch (kind) {
    case 0:
    case 5: {  // a row and its opposite, 0.5 apart the wrong way
      qp.A_in.conservativeResize(m_in + 1, n);
      qp.b_in.conservativeResize(m_in + 1);
      qp.A_in.row(m_in) = -qp.A_in.row(0);
      qp.b_in[m_in] = -qp.b_in[0] + 0.5;
      break;
    }
    case 1: {  // −Σ w_j a_j x ≥ −Σ w_j b_j + 1 contradicts a_j x ≥ b_j for w ≥ 0
      const VectorXd w = VectorXd::NullaryExpr(m_in, [&] { return Uniform(rng); });
      qp.A_in.conservativeResize(m_in + 1, n);
      qp.b_in.conservativeResize(m_in + 1);
      qp.A_in.row(m_in) = -(w.transpose() * qp.A_in.topRows(m_in));
      qp.b_in[m_in] = -w.dot(qp.b_in.head(m_in)) + 1;
      break;
    }
    case 2: {  // 1ᵀx = 2n with every x_i ≤ 1
      qp.A_eq = MatrixXd::Ones(1, n);
      qp.b_eq = VectorXd::Constant(1, 2.0 * n);
      qp.upper = VectorXd::Constant(n, 1.0);
      break;
    }
    case 3: {  // a combination of the equality rows with the wrong right-hand side
      const int m = static_cast<int>(qp.A_eq.rows());
      const VectorXd w = RandomMatrix(m, 1, rng);
      qp.A_eq.conservativeResize(m + 1, n);
      qp.b_eq.conservativeResize(m + 1);
      qp.A_eq.row(m) = w.transpose() * qp.A_eq.topRows(m);
      qp.b_eq[m] = w.dot(qp.b_eq.head(m)) + 1;
      break;
    }
    default: {  // a bound interval upside down
      qp.lower[0] = 1;
      qp.upper[0] = 0.5;
      break;
    }
  }
  return qp;
}

TEST(ActiveSetQpSolverTest, InfeasibleProblemsAreReported) {
  ActiveSetQpSolver solver;
  IpoptQpSolver ipopt(TightIpopt());
  for (unsigned seed = 0; seed < 60; ++seed) {
    std::mt19937 rng(9000 + seed);
    const QuadraticProgram qp = RandomInfeasibleProblem(seed % 6, rng);
    // a certificate of infeasibility exists for each, so never solved and never "failed"
    EXPECT_EQ(solver.Solve(qp).status, QpStatus::kInfeasible) << "seed " << seed;
    // the independent word on the construction, once per kind (ipopt's restoration phase takes
    // ~0.15 s on each): ipopt finds no feasible point either (it says so for all 60, measured)
    if (seed < 6) {
      EXPECT_EQ(ipopt.Solve(qp).status, QpStatus::kInfeasible) << "ipopt, seed " << seed;
    }
  }
  // and the detection is not a blanket verdict: the feasible problem the first five kinds are
  // made from is solved (the sixth is TorqueShapedProblem, solved in the tests above)
  for (unsigned seed = 0; seed < 5; ++seed) {
    std::mt19937 rng(9000 + seed);
    const int size = 4 + static_cast<int>(20 * Uniform(rng));
    const QuadraticProgram base =
        RandomFeasibleProblem(size, size / 4, size / 2, Curvature::kDefinite, rng);
    EXPECT_EQ(solver.Solve(base).status, QpStatus::kSolved) << "seed " << seed;
  }
}

// a slowly varying sequence, as the controller makes one: the warm start must find the same
// minimiser as a cold start, in fewer dual steps overall
TEST(ActiveSetQpSolverTest, WarmStartMatchesColdWithFewerIterations) {
  std::mt19937 rng(77);
  const QuadraticProgram base = TorqueShapedProblem(0.0, rng);
  const VectorXd dg = RandomMatrix(base.variables(), 1, rng);
  const VectorXd db = 5 * RandomMatrix(static_cast<int>(base.b_eq.rows()), 1, rng);
  ActiveSetQpSolver warm;
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQpSolver cold(cold_options);
  int warm_iterations = 0, cold_iterations = 0;
  for (int step = 0; step < 60; ++step) {
    QuadraticProgram qp = base;
    qp.g += std::sin(0.05 * step) * dg;
    qp.b_eq += std::sin(0.03 * step) * db;
    const QpSolution a = warm.Solve(qp);
    const QpSolution b = cold.Solve(qp);
    ASSERT_EQ(a.status, QpStatus::kSolved) << "step " << step;
    ASSERT_EQ(b.status, QpStatus::kSolved) << "step " << step;
    // one strictly convex minimiser, reached by two paths: the objective to 1e-9 relative
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1 + std::abs(b.objective))) << step;
    // and x to the same relative error times the reduced problem's condition (~1e3)
    EXPECT_LT(RelativeError(a.x, b.x), 1e-7) << "step " << step;
    warm_iterations += a.iterations;
    cold_iterations += b.iterations;
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

// a warm start from an unrelated active set (the previous problem was another one of the same
// sizes) still ends at the cold answer
// a warm start whose rows are still the active set is solved on them alone, with no dual step
// (DualMethod::SolveOnRows); when they are not (a multiplier would be negative, or another row
// is violated) the dual method runs as before. both must give the cold minimiser and satisfy
// the optimality conditions: a sequence of qps whose linear term turns slowly has long
// stretches of one active set and changes in between
TEST(ActiveSetQpSolverTest, WarmStartsOnKeptAndChangedActiveSetsMatchCold) {
  std::mt19937 rng(91);
  const QuadraticProgram base = RandomFeasibleProblem(20, 0, 16, Curvature::kDefinite, rng);
  const VectorXd dg = 4 * RandomMatrix(base.variables(), 1, rng);
  ActiveSetQpSolver warm;
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQpSolver cold(cold_options);
  int kept = 0, changed = 0;
  std::vector<int> previous;
  for (int step = 0; step < 80; ++step) {
    QuadraticProgram qp = base;
    qp.g += std::sin(0.08 * step) * dg;
    const QpSolution a = warm.Solve(qp);
    ASSERT_EQ(a.status, QpStatus::kSolved) << "step " << step;
    ExpectKkt(qp, a, warm);
    const QpSolution b = cold.Solve(qp);
    ASSERT_EQ(b.status, QpStatus::kSolved) << "step " << step;
    // one minimiser; 1e-9: the two paths differ by rounding in a well-conditioned problem
    EXPECT_LT(RelativeError(a.x, b.x), 1e-9) << "step " << step;
    std::vector<int> now = warm.active_set();
    std::sort(now.begin(), now.end());
    if (step > 0) (now == previous ? kept : changed) += 1;
    previous = now;
  }
  // both cases, many times (measured: 64 kept, 15 changed)
  EXPECT_GE(kept, 30);
  EXPECT_GE(changed, 5);
}

// the warm rows repaired a row at a time: projections of targets t onto x ≤ 1 whose clamped set
// gains a coordinate (the most violated row added), then loses one (the most negative
// multiplier dropped), then changes by one of each. every solve is the cold solver's minimiser
// and takes no dual step (iterations 0): without the repair the dual method would start from
// the old rows (one step for each added row)
TEST(ActiveSetQpSolverTest, WarmRowsRepairedARowAtATimeTakeNoDualStep) {
  const int n = 4;
  QuadraticProgram qp = EmptyProblem(MatrixXd::Identity(n, n), VectorXd::Zero(n));
  qp.upper.setConstant(1);
  ActiveSetQpSolver warm;
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQpSolver cold(cold_options);
  const std::vector<std::vector<double>> targets = {
      {2, 0.5, 0.5, 0.5},   // x₀ clamped
      {2, 3, 0.5, 0.5},     // and x₁: the most violated row added
      {0.5, 3, 0.5, 0.5},   // x₀ freed: its multiplier negative, dropped
      {0.5, 0.5, 4, 0.5}};  // x₁ freed, x₂ clamped: one of each
  for (size_t i = 0; i < targets.size(); ++i) {
    qp.g = -Eigen::Map<const VectorXd>(targets[i].data(), n);
    const QpSolution a = warm.Solve(qp);
    const QpSolution b = cold.Solve(qp);
    ASSERT_EQ(a.status, QpStatus::kSolved) << i;
    ASSERT_EQ(b.status, QpStatus::kSolved) << i;
    // a clamp: exact to rounding
    EXPECT_LT((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-14) << i;
    if (i > 0) EXPECT_EQ(a.iterations, 0) << i;
  }
}

TEST(ActiveSetQpSolverTest, WarmStartAfterAJumpMatchesCold) {
  ActiveSetQpSolver warm;
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQpSolver cold(cold_options);
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(300 + seed);
    const QuadraticProgram qp = seed % 2 == 0
                                    ? TorqueShapedProblem(0.0, rng)
                                    : RandomFeasibleProblem(94, 50, 32, Curvature::kDefinite, rng);
    const QpSolution a = warm.Solve(qp);
    const QpSolution b = cold.Solve(qp);
    ASSERT_EQ(a.status, QpStatus::kSolved) << "seed " << seed;
    ASSERT_EQ(b.status, QpStatus::kSolved) << "seed " << seed;
    // as above: one minimiser, the objective to 1e-9 relative
    EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1 + std::abs(b.objective))) << seed;
  }
}

// without equalities a solver keeps the rows C and d it made when the next qp's A_in, b_in and
// bounds are byte for byte the same (the torque optimisation's pyramid rows): a sequence that
// repeats them, changes each alone and puts a qp with equalities (which makes other rows)
// between gives, solve for solve, the bits of a fresh solver (cold starts both: the same steps)
TEST(ActiveSetQpSolverTest, KeptRowsFollowEveryChangeOfTheRows) {
  std::mt19937 rng(23);
  const QuadraticProgram base = RandomFeasibleProblem(12, 0, 10, Curvature::kDefinite, rng);
  // each change on a row the base minimiser is on, or a bound it then violates
  ActiveSetQpOptions options;
  options.warm_start = false;
  ActiveSetQpSolver first(options);
  const QpSolution at_base = first.Solve(base);
  ASSERT_EQ(at_base.status, QpStatus::kSolved);
  const int active = first.active_set().empty() ? 0 : first.active_set()[0];
  ASSERT_LT(active, base.A_in.rows());  // an A_in row (the random problems' bounds are loose)
  QuadraticProgram row = base, rhs = base, lower = base, upper = base;
  row.A_in.row(active) *= 1.5;
  rhs.b_in[active] += 0.3;
  // a lower bound above x on a variable with room below its upper one, and the converse
  int below = -1, above = -1;
  for (int i = 0; i < base.variables(); ++i) {
    if (below < 0 && base.upper[i] > at_base.x[i] + 0.2) below = i;
    if (above < 0 && base.lower[i] < at_base.x[i] - 0.2 && i != below) above = i;
  }
  ASSERT_GE(below, 0);
  ASSERT_GE(above, 0);
  lower.lower[below] = at_base.x[below] + 0.1;
  upper.upper[above] = at_base.x[above] - 0.1;
  const QuadraticProgram equalities = RandomFeasibleProblem(12, 3, 10, Curvature::kDefinite, rng);
  ActiveSetQpSolver kept(options);
  int distinct = 0;
  VectorXd last;
  // each change alone (from and back to base), then base after a qp with equalities
  const std::vector<const QuadraticProgram*> sequence = {
      &base, &base, &rhs, &base, &lower, &base, &upper, &base, &row, &equalities, &base, &base};
  for (const QuadraticProgram* qp : sequence) {
    ActiveSetQpSolver fresh(options);
    const QpSolution a = kept.Solve(*qp);
    const QpSolution b = fresh.Solve(*qp);
    ASSERT_EQ(a.status, QpStatus::kSolved);
    ASSERT_EQ(b.status, QpStatus::kSolved);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(kept.active_set(), fresh.active_set());
    distinct += last.size() == a.x.size() && last != a.x;
    last = a.x;
  }
  // the changes move the minimiser (else stale rows could pass unnoticed): every change of
  // qp moves it (9 of the 11 pairs), the repeats do not
  EXPECT_EQ(distinct, 9);
}

// a warm start is not attempted across sizes, and an infeasible solve forgets the active set
TEST(ActiveSetQpSolverTest, WarmStartAcrossSizesAndFailures) {
  std::mt19937 rng(11);
  const QuadraticProgram small = RandomFeasibleProblem(10, 3, 8, Curvature::kDefinite, rng);
  const QuadraticProgram large = RandomFeasibleProblem(20, 3, 8, Curvature::kDefinite, rng);
  ActiveSetQpSolver solver;
  ActiveSetQpOptions cold_options;
  cold_options.warm_start = false;
  ActiveSetQpSolver cold(cold_options);
  ASSERT_EQ(solver.Solve(small).status, QpStatus::kSolved);
  EXPECT_FALSE(solver.active_set().empty());
  const QpSolution a = solver.Solve(large);
  const QpSolution b = cold.Solve(large);
  ASSERT_EQ(a.status, QpStatus::kSolved);
  // a different size starts cold: the very same steps, so the same bits
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.x, b.x);
  QuadraticProgram infeasible = large;
  infeasible.lower[0] = 2;
  infeasible.upper[0] = 1;
  EXPECT_EQ(solver.Solve(infeasible).status, QpStatus::kInfeasible);
  EXPECT_TRUE(solver.active_set().empty());
  EXPECT_EQ(solver.inequality_multipliers().size(), 0);
}

TEST(ActiveSetQpSolverTest, InvalidInputThrows) {
  std::mt19937 rng(3);
  QuadraticProgram qp = RandomFeasibleProblem(6, 2, 3, Curvature::kDefinite, rng);
  ActiveSetQpSolver solver;
  QuadraticProgram nan_g = qp;
  nan_g.g[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solver.Solve(nan_g), Error);
  QuadraticProgram nan_h = qp;
  nan_h.H(1, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solver.Solve(nan_h), Error);
  // an infinity anywhere in H, A or b (an infinite bound is a bound, not an error)
  for (const double inf : {kInf, -kInf}) {
    QuadraticProgram inf_h = qp;
    inf_h.H(4, 0) = inf;
    EXPECT_THROW(solver.Solve(inf_h), Error);
    QuadraticProgram inf_a = qp;
    inf_a.A_in(inf_a.A_in.rows() - 1, 5) = inf;
    EXPECT_THROW(solver.Solve(inf_a), Error);
    QuadraticProgram inf_b = qp;
    inf_b.b_eq[inf_b.b_eq.size() - 1] = inf;
    EXPECT_THROW(solver.Solve(inf_b), Error);
  }
  // the largest finite numbers are finite (their sum overflows, their products with 0 do not)
  QuadraticProgram huge = qp;
  huge.A_in.row(0).setConstant(std::numeric_limits<double>::max());
  EXPECT_NO_THROW(solver.Solve(huge));
  QuadraticProgram nan_bound = qp;
  nan_bound.lower[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solver.Solve(nan_bound), Error);
  QuadraticProgram wrong_size = qp;
  wrong_size.b_in.resize(2);
  EXPECT_THROW(solver.Solve(wrong_size), Error);
}

// the iteration limit is honoured and reported as a failure, never as a solution
TEST(ActiveSetQpSolverTest, IterationLimitIsFailure) {
  std::mt19937 rng(5);
  const QuadraticProgram qp = TorqueShapedProblem(0.0, rng);
  ActiveSetQpOptions options;
  options.max_iterations = 1;
  ActiveSetQpSolver limited(options);
  ActiveSetQpSolver solver;
  const QpSolution full = solver.Solve(qp);
  ASSERT_EQ(full.status, QpStatus::kSolved);
  ASSERT_GT(full.iterations, 1);  // the problem does need more than one step
  const QpSolution cut = limited.Solve(qp);
  EXPECT_EQ(cut.status, QpStatus::kFailed);
  EXPECT_LE(cut.iterations, 1);
}

}  // namespace
}  // namespace hbal
