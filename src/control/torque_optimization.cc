#include "control/torque_optimization.h"

#include <utility>

#include "model/error.h"
#include "model/sole.h"

namespace hbal {

TorqueOptimizer::TorqueOptimizer(Eigen::MatrixXd input_map, Eigen::VectorXd tau0,
                                 TorqueWeights weights, std::unique_ptr<QpSolver> solver)
    : input_map_(std::move(input_map)),
      tau0_(std::move(tau0)),
      weights_(weights),
      solver_(std::move(solver)) {
  if (input_map_.cols() != tau0_.size()) throw Error("torque optimisation: ÛᵀSᵀ and τ₀ differ");
}

QuadraticProgram TorqueOptimizer::Formulate(const TorqueProblemTerms& terms) const {
  const ConstrainedDynamics& dyn = *terms.dynamics;
  const int n = static_cast<int>(dyn.M.rows());
  const int nu = static_cast<int>(tau0_.size());
  const int nf = static_cast<int>(terms.corner_jacobian.rows());
  const int corners = nf / 3;
  const int contacts = static_cast<int>(dyn.Jc.rows()) / 6;
  if (terms.w_c.size() != contacts || corners != kSoleCorners * contacts) {
    throw Error("torque optimisation: W_c needs one weight per contact body");
  }
  const int nx = n + nu + nf;
  const int tau_at = n, f_at = n + nu;
  const double inf = std::numeric_limits<double>::infinity();

  QuadraticProgram qp;
  // eq. (29): the hessian is block diagonal
  qp.H = Eigen::MatrixXd::Zero(nx, nx);
  qp.H.topLeftCorner(n, n).diagonal().setConstant(weights_.w_a);
  qp.H.block(tau_at, tau_at, nu, nu) = weights_.w_u * input_map_.transpose() * input_map_;
  qp.H.block(tau_at, tau_at, nu, nu).diagonal().array() += weights_.w_tau;
  for (int c = 0; c < corners; ++c) {
    qp.H.block(f_at + 3 * c, f_at + 3 * c, 3, 3).diagonal().setConstant(
        terms.w_c[c / kSoleCorners]);
  }
  qp.g = Eigen::VectorXd::Zero(nx);
  qp.g.head(n) = -weights_.w_a * terms.qacc_star;                       // eq. (32)
  qp.g.segment(tau_at, nu) =
      -weights_.w_u * input_map_.transpose() * (terms.u_star + input_map_ * tau0_);  // eq. (30)

  // eq. (4) and eq. (6)
  const int m = static_cast<int>(dyn.Jc.rows());
  qp.A_eq = Eigen::MatrixXd::Zero(n + m, nx);
  qp.A_eq.topLeftCorner(n, n) = dyn.M;
  qp.A_eq.block(0, tau_at, n, nu) = -dyn.St;
  qp.A_eq.block(0, f_at, n, nf) = -terms.corner_jacobian.transpose();
  qp.A_eq.bottomLeftCorner(m, n) = dyn.Jc;
  qp.b_eq.resize(n + m);
  qp.b_eq << -dyn.h, -dyn.Jcdot_qvel;

  // friction pyramid: μf_z ∓ f_x ≥ 0, μf_z ∓ f_y ≥ 0
  qp.A_in = Eigen::MatrixXd::Zero(4 * corners, nx);
  qp.b_in = Eigen::VectorXd::Zero(4 * corners);
  const double mu = weights_.friction;
  for (int c = 0; c < corners; ++c) {
    int col = f_at + 3 * c;
    for (int axis = 0; axis < 2; ++axis) {
      for (int sign = 0; sign < 2; ++sign) {
        int row = 4 * c + 2 * axis + sign;
        qp.A_in(row, col + axis) = sign == 0 ? -1.0 : 1.0;
        qp.A_in(row, col + 2) = mu;
      }
    }
  }
  qp.lower = Eigen::VectorXd::Constant(nx, -inf);
  qp.upper = Eigen::VectorXd::Constant(nx, inf);
  qp.lower.segment(tau_at, nu).setConstant(-weights_.torque_limit);
  qp.upper.segment(tau_at, nu).setConstant(weights_.torque_limit);
  for (int c = 0; c < corners; ++c) qp.lower[f_at + 3 * c + 2] = 0;  // f_z ≥ 0
  return qp;
}

TorqueSolution TorqueOptimizer::Solve(const TorqueProblemTerms& terms) {
  QuadraticProgram qp = Formulate(terms);
  QpSolution solution = solver_->Solve(qp);
  if (log_) log_->push_back({qp, solution});
  TorqueSolution result;
  result.status = solution.status;
  if (solution.status != QpStatus::kSolved) return result;
  const int n = static_cast<int>(terms.dynamics->M.rows());
  const int nu = static_cast<int>(tau0_.size());
  result.qacc = solution.x.head(n);
  result.tau = solution.x.segment(n, nu);
  result.corner_forces = solution.x.tail(solution.x.size() - n - nu);
  result.objective = solution.objective;
  return result;
}

}  // namespace hbal
