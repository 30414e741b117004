#include "qp/qp_backends.h"

#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

TEST(QpBackendsTest, EveryRegisteredBackendIsMadeByItsName) {
  ASSERT_GE(QpBackendNames().size(), 2u);
  EXPECT_EQ(QpBackendNames().front(), "active_set");  // the default
  for (const std::string& name : QpBackendNames()) {
    EXPECT_TRUE(IsQpBackend(name));
    EXPECT_EQ(MakeQpSolver(name)->name(), name);
  }
  EXPECT_EQ(QpBackendList(), "active_set or ipopt");
}

TEST(QpBackendsTest, AnUnknownNameIsAnErrorListingTheBackends) {
  EXPECT_FALSE(IsQpBackend("snopt"));
  try {
    MakeQpSolver("snopt");
    FAIL() << "snopt is no backend";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("active_set or ipopt"), std::string::npos) << e.what();
  }
}

// min ½|x|² − x₀ with x₀ + x₁ = 1, x₁ ≥ 0.8: x = (0.2, 0.8), the bound active. every backend
// must find it; 1e-6 is Ipopt's default tolerance (the active-set solver is exact to 1e-12)
TEST(QpBackendsTest, EveryBackendSolvesTheSameSmallProblem) {
  QuadraticProgram qp;
  qp.H = Eigen::Matrix2d::Identity();
  qp.g = Eigen::Vector2d(-1, 0);
  qp.A_eq = Eigen::RowVector2d(1, 1);
  qp.b_eq = Eigen::VectorXd::Constant(1, 1.0);
  qp.A_in = Eigen::MatrixXd(0, 2);
  qp.b_in = Eigen::VectorXd(0);
  const double inf = std::numeric_limits<double>::infinity();
  qp.lower = Eigen::Vector2d(-inf, 0.8);
  qp.upper = Eigen::Vector2d(inf, inf);
  for (const std::string& name : QpBackendNames()) {
    const QpSolution solution = MakeQpSolver(name)->Solve(qp);
    ASSERT_EQ(solution.status, QpStatus::kSolved) << name;
    EXPECT_NEAR(solution.x[0], 0.2, 1e-6) << name;
    EXPECT_NEAR(solution.x[1], 0.8, 1e-6) << name;
  }
}

}  // namespace
}  // namespace hbal
