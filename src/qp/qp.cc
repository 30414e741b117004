#include "qp/qp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/util/error.h"

namespace hbal {

double QuadraticProgram::Objective(const Eigen::VectorXd& x) const {
  Eigen::VectorXd product;
  return Objective(x, &product);
}

double QuadraticProgram::Violation(const Eigen::VectorXd& x) const {
  Eigen::VectorXd product;
  return Violation(x, &product);
}

double QuadraticProgram::Objective(const Eigen::VectorXd& x, Eigen::VectorXd* product) const {
  product->noalias() = H * x;
  return 0.5 * x.dot(*product) + g.dot(x);
}

double QuadraticProgram::Violation(const Eigen::VectorXd& x, Eigen::VectorXd* product) const {
  double worst = 0;
  if (A_eq.rows() > 0) {
    product->noalias() = A_eq * x;
    worst = std::max(worst, (*product - b_eq).cwiseAbs().maxCoeff());
  }
  if (A_in.rows() > 0) {
    product->noalias() = A_in * x;
    worst = std::max(worst, (b_in - *product).cwiseMax(0.0).maxCoeff());
  }
  if (lower.size() > 0) worst = std::max(worst, (lower - x).cwiseMax(0.0).maxCoeff());
  if (upper.size() > 0) worst = std::max(worst, (x - upper).cwiseMax(0.0).maxCoeff());
  return worst;
}

double QuadraticProgram::RightHandSideScale() const {
  double scale = 0;
  if (b_eq.size() > 0) scale = std::max(scale, b_eq.cwiseAbs().maxCoeff());
  if (b_in.size() > 0) scale = std::max(scale, b_in.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    if (std::isfinite(lower[i])) scale = std::max(scale, std::abs(lower[i]));
    if (std::isfinite(upper[i])) scale = std::max(scale, std::abs(upper[i]));
  }
  return scale;
}

const char* QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kSolved:
      return "solved";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

namespace {

// every entry finite: x·0 is 0 for a finite x and NaN for an infinite or NaN one, and a sum
// keeps a NaN (one vectorised pass, where allFinite compares entry by entry)
template <typename Matrix>
bool AllFinite(const Matrix& x) {
  return (x.array() * 0.0).sum() == 0.0;
}

}  // namespace

void ValidateQuadraticProgram(const QuadraticProgram& qp) {
  const Eigen::Index n = qp.g.size();
  auto size_error = [](const std::string& what) {
    throw Error("qp: " + what + " has the wrong size");
  };
  if (qp.H.rows() != n || qp.H.cols() != n) size_error("H");
  if (qp.A_eq.cols() != n && qp.A_eq.rows() > 0) size_error("A_eq");
  if (qp.b_eq.size() != qp.A_eq.rows()) size_error("b_eq");
  if (qp.A_in.cols() != n && qp.A_in.rows() > 0) size_error("A_in");
  if (qp.b_in.size() != qp.A_in.rows()) size_error("b_in");
  if (qp.lower.size() != n) size_error("lower");
  if (qp.upper.size() != n) size_error("upper");
  if (!AllFinite(qp.H) || !AllFinite(qp.g) || !AllFinite(qp.A_eq) || !AllFinite(qp.b_eq) ||
      !AllFinite(qp.A_in) || !AllFinite(qp.b_in)) {
    throw Error("qp: H, g, A or b holds NaN or infinity");
  }
  if (qp.lower.hasNaN() || qp.upper.hasNaN()) throw Error("qp: a bound is NaN");
}

}  // namespace hbal
