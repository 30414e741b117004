// a dense convex quadratic program and the interface its solvers implement.
#ifndef HBAL_QP_QP_H_
#define HBAL_QP_QP_H_

#include <string>

#include <Eigen/Core>

namespace hbal {

// minimise ½xᵀHx + gᵀx  subject to  A_eq x = b_eq,  A_in x ≥ b_in,  lower ≤ x ≤ upper
// (±infinity for an absent bound). H is symmetric positive semidefinite.
struct QuadraticProgram {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A_eq;
  Eigen::VectorXd b_eq;
  Eigen::MatrixXd A_in;
  Eigen::VectorXd b_in;
  Eigen::VectorXd lower, upper;

  int variables() const { return static_cast<int>(g.size()); }
  double Objective(const Eigen::VectorXd& x) const;
  // largest violation of any constraint at x (0 when feasible)
  double Violation(const Eigen::VectorXd& x) const;
  // the same numbers, the products with x in a buffer of the caller's (no allocation once sized)
  double Objective(const Eigen::VectorXd& x, Eigen::VectorXd* product) const;
  double Violation(const Eigen::VectorXd& x, Eigen::VectorXd* product) const;
  // largest |entry| of the right-hand sides and finite bounds: the scale of rounding in A x − b
  double RightHandSideScale() const;
};

enum class QpStatus { kSolved, kInfeasible, kFailed };
const char* QpStatusName(QpStatus status);

struct QpSolution {
  QpStatus status = QpStatus::kFailed;
  Eigen::VectorXd x;  // only meaningful when solved
  double objective = 0;
  int iterations = 0;
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual std::string name() const = 0;
  // never returns kSolved with an x that violates a constraint by more than its tolerance
  virtual QpSolution Solve(const QuadraticProgram& qp) = 0;
  // the same into solution; a backend that keeps its buffers reuses solution's storage
  // (the active-set one allocates nothing once the sizes are set)
  virtual void SolveInto(const QuadraticProgram& qp, QpSolution* solution) {
    *solution = Solve(qp);
  }
};

// throws Error when the sizes disagree or an entry is NaN
void ValidateQuadraticProgram(const QuadraticProgram& qp);

}  // namespace hbal

#endif  // HBAL_QP_QP_H_
