// helpers of the qp tests: random matrices and the relative error the backends are compared by.
#ifndef HBAL_TESTS_QP_QP_TEST_UTIL_H_
#define HBAL_TESTS_QP_QP_TEST_UTIL_H_

#include <random>

#include <Eigen/Core>

namespace hbal {
namespace testing {

// entries drawn from the standard normal distribution
inline Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd x(rows, cols);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  return x;
}

// |x − reference|∞ over 1 + |reference|∞
inline double RelativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).lpNorm<Eigen::Infinity>() / (1 + reference.lpNorm<Eigen::Infinity>());
}

}  // namespace testing
}  // namespace hbal

#endif  // HBAL_TESTS_QP_QP_TEST_UTIL_H_
