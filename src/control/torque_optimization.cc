#include "control/torque_optimization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "model/util/error.h"

namespace hbal {
namespace {

// eq. (29) at x = (θ̈, τ, f): the objective of Formulate's qp, without forming it
// (input_tau0 = ÛᵀSᵀτ₀; u and w_c are buffers, w_c holding PointForceWeights(terms))
double FullObjective(const TorqueWeights& w, const Eigen::MatrixXd& input_map,
                     const Eigen::VectorXd& input_tau0, const TorqueProblemTerms& terms,
                     const TorqueSolution& s, const Eigen::VectorXd& w_c, Eigen::VectorXd* u) {
  u->noalias() = input_map * s.tau;
  double value = 0.5 * w.w_a * s.qacc.squaredNorm() - w.w_a * terms.qacc_star.dot(s.qacc) +
                 0.5 * w.w_u * u->squaredNorm() - w.w_u * u->dot(terms.u_star + input_tau0) +
                 0.5 * w.w_tau * s.tau.squaredNorm();
  for (int i = 0; i < s.corner_forces.size(); ++i) {
    value += 0.5 * w_c[i] * s.corner_forces[i] * s.corner_forces[i];
  }
  return value;
}

}  // namespace

bool TorqueWeights::Bounded() const {
  return std::isfinite(torque_limit) || tau_lower.size() > 0 || tau_upper.size() > 0;
}

double TorqueWeights::Lower(int i) const {
  return std::max(-torque_limit, tau_lower.size() > i ? tau_lower[i] : -torque_limit);
}

double TorqueWeights::Upper(int i) const {
  return std::min(torque_limit, tau_upper.size() > i ? tau_upper[i] : torque_limit);
}

Eigen::VectorXd PointForceWeights(const TorqueProblemTerms& terms) {
  Eigen::VectorXd weights;
  PointForceWeights(terms, &weights);
  return weights;
}

void PointForceWeights(const TorqueProblemTerms& terms, Eigen::VectorXd* out) {
  const ConstrainedDynamics& dyn = *terms.dynamics;
  const int contacts = static_cast<int>(dyn.Jc.rows() - dyn.equality_rows) / 6;
  if (terms.w_c.size() != contacts) {
    throw Error("torque optimisation: W_c needs one weight per contact body");
  }
  if (static_cast<int>(terms.contact_points.size()) != contacts) {
    throw Error("torque optimisation: one point count per contact body");
  }
  int points = 0;
  for (int count : terms.contact_points) points += count;
  if (terms.corner_jacobian.rows() != 3 * points) {
    throw Error("torque optimisation: J_p needs 3 rows per contact point");
  }
  Eigen::VectorXd& weights = *out;
  weights.resize(3 * points);
  int row = 0;
  for (int b = 0; b < contacts; ++b) {
    weights.segment(row, 3 * terms.contact_points[b]).setConstant(terms.w_c[b]);
    row += 3 * terms.contact_points[b];
  }
}

Eigen::MatrixXd FrictionPyramidRows(int corners, double friction, int columns, int first) {
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(4 * corners, columns);
  for (int c = 0; c < corners; ++c) {
    const int col = first + 3 * c;
    for (int axis = 0; axis < 2; ++axis) {
      for (int sign = 0; sign < 2; ++sign) {
        const int row = 4 * c + 2 * axis + sign;
        rows(row, col + axis) = sign == 0 ? -1.0 : 1.0;
        rows(row, col + 2) = friction;
      }
    }
  }
  return rows;
}

TorqueOptimizer::TorqueOptimizer(Eigen::MatrixXd input_map, Eigen::VectorXd tau0,
                                 TorqueWeights weights, std::unique_ptr<QpSolver> solver)
    : input_map_(std::move(input_map)),
      tau0_(std::move(tau0)),
      weights_(weights),
      solver_(std::move(solver)) {
  if (input_map_.cols() != tau0_.size()) throw Error("torque optimisation: ÛᵀSᵀ and τ₀ differ");
  input_tau0_.noalias() = input_map_ * tau0_;
}

QuadraticProgram TorqueOptimizer::Formulate(const TorqueProblemTerms& terms) const {
  const ConstrainedDynamics& dyn = *terms.dynamics;
  const int n = static_cast<int>(dyn.M.rows());
  const int nu = static_cast<int>(tau0_.size());
  const int nf = static_cast<int>(terms.corner_jacobian.rows());
  const int ne = dyn.equality_rows;
  const int corners = nf / 3;
  const Eigen::VectorXd w_c = PointForceWeights(terms);
  const int nx = n + nu + nf + ne;
  const int tau_at = n, f_at = n + nu, lambda_at = n + nu + nf;
  const double inf = std::numeric_limits<double>::infinity();

  QuadraticProgram qp;
  // eq. (29): the hessian is block diagonal
  qp.H = Eigen::MatrixXd::Zero(nx, nx);
  qp.H.topLeftCorner(n, n).diagonal().setConstant(weights_.w_a);
  qp.H.block(tau_at, tau_at, nu, nu) = weights_.w_u * input_map_.transpose() * input_map_;
  qp.H.block(tau_at, tau_at, nu, nu).diagonal().array() += weights_.w_tau;
  qp.H.block(f_at, f_at, nf, nf).diagonal() = w_c;
  qp.g = Eigen::VectorXd::Zero(nx);
  qp.g.head(n) = -weights_.w_a * terms.qacc_star;                       // eq. (32)
  qp.g.segment(tau_at, nu) =
      -weights_.w_u * input_map_.transpose() * (terms.u_star + input_map_ * tau0_);  // eq. (30)

  // eq. (4) and eq. (6), on J_C's independent rows (those that depend on them, as with legs
  // without an ankle roll, add nothing; every point force stays)
  const std::vector<int> rows = IndependentRows(dyn.Jc);
  const int m = static_cast<int>(rows.size());
  qp.A_eq = Eigen::MatrixXd::Zero(n + m, nx);
  qp.A_eq.topLeftCorner(n, n) = dyn.M;
  qp.A_eq.block(0, tau_at, n, nu) = -dyn.St;
  qp.A_eq.block(0, f_at, n, nf) = -terms.corner_jacobian.transpose();
  qp.A_eq.block(0, lambda_at, n, ne) = -dyn.Jc.bottomRows(ne).transpose();
  qp.A_eq.bottomLeftCorner(m, n) = dyn.Jc(rows, Eigen::all);
  qp.b_eq.resize(n + m);
  qp.b_eq << -dyn.h, -dyn.Jcdot_qvel(rows);

  // friction pyramid: μf_z ∓ f_x ≥ 0, μf_z ∓ f_y ≥ 0
  qp.A_in = FrictionPyramidRows(corners, weights_.friction, nx, f_at);
  qp.b_in = Eigen::VectorXd::Zero(4 * corners);
  qp.lower = Eigen::VectorXd::Constant(nx, -inf);
  qp.upper = Eigen::VectorXd::Constant(nx, inf);
  for (int i = 0; i < nu; ++i) {
    qp.lower[tau_at + i] = weights_.Lower(i);
    qp.upper[tau_at + i] = weights_.Upper(i);
  }
  for (int c = 0; c < corners; ++c) qp.lower[f_at + 3 * c + 2] = 0;  // f_z ≥ 0
  return qp;
}

TorqueSolution TorqueOptimizer::Solve(const TorqueProblemTerms& terms) {
  TorqueSolution result;
  Solve(terms, &result);
  return result;
}

void TorqueOptimizer::Solve(const TorqueProblemTerms& terms, TorqueSolution* out) {
  TorqueSolution& result = *out;
  result.status = QpStatus::kFailed;
  result.objective = 0;
  const int n = static_cast<int>(terms.dynamics->M.rows());
  const int nu = static_cast<int>(tau0_.size());
  const int nf = static_cast<int>(terms.corner_jacobian.rows());
  const int ne = terms.dynamics->equality_rows;
  PointForceWeights(terms, &point_weights_);  // checks the contact terms
  if (!condensed_.Formulate(terms, input_map_, tau0_, weights_)) {
    SolveFull(terms, &result);
    return;
  }
  // the condensed qp's unknowns: (f, λ)
  solver_->SolveInto(condensed_.qp(), &qp_solution_);
  const QpSolution& solution = qp_solution_;
  result.status = solution.status;
  if (solution.status == QpStatus::kSolved) {
    result.corner_forces = solution.x.head(nf);
    result.equality_forces = solution.x.tail(ne);
    condensed_.Expand(terms, solution.x, &result.qacc, &result.tau);
    // past a bound on τ: the full problem, which has the bounds (the condensed one minimises τ
    // out of them); within them its minimiser is the bounded problem's too
    if (weights_.Bounded() && !WithinBounds(result.tau)) {
      SolveFull(terms, &result);
      return;
    }
    result.objective = FullObjective(weights_, input_map_, input_tau0_, terms, result,
                                     point_weights_, &reduced_input_);
  }
  if (log_) {
    QpSolution full = solution;
    full.objective = result.objective;
    if (solution.status == QpStatus::kSolved) {
      full.x.resize(n + nu + solution.x.size());
      full.x << result.qacc, result.tau, solution.x;
    }
    log_->push_back({Formulate(terms), full, condensed_.qp()});
  }
}

void TorqueOptimizer::SolveFull(const TorqueProblemTerms& terms, TorqueSolution* out) {
  TorqueSolution& result = *out;
  const int n = static_cast<int>(terms.dynamics->M.rows());
  const int nu = static_cast<int>(tau0_.size());
  const int nf = static_cast<int>(terms.corner_jacobian.rows());
  const int ne = terms.dynamics->equality_rows;
  QuadraticProgram qp = Formulate(terms);
  QpSolution solution = solver_->Solve(qp);
  if (log_) log_->push_back({qp, solution, qp});
  result.status = solution.status;
  if (solution.status != QpStatus::kSolved) return;
  result.qacc = solution.x.head(n);
  result.tau = solution.x.segment(n, nu);
  // onto the bounds the backend keeps to its tolerance (1e-9 relative): the torques the
  // actuators apply, with nothing left for mujoco to clamp
  if (weights_.Bounded()) {
    for (int i = 0; i < nu; ++i) {
      result.tau[i] = std::clamp(result.tau[i], weights_.Lower(i), weights_.Upper(i));
    }
  }
  result.corner_forces = solution.x.segment(n + nu, nf);
  result.equality_forces = solution.x.tail(ne);
  result.objective = solution.objective;
}

bool TorqueOptimizer::WithinBounds(const Eigen::VectorXd& tau) const {
  for (int i = 0; i < tau.size(); ++i) {
    if (!(tau[i] >= weights_.Lower(i) && tau[i] <= weights_.Upper(i))) return false;
  }
  return true;
}

}  // namespace hbal
