#include "control/linear_mpc.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "control/observer.h"
#include "model/util/error.h"

namespace hbal {

LinearMpc::LinearMpc(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const LinearQuadraticRegulatorResult& lqr, const Eigen::MatrixXd& R,
                     ContactLimits limits, const MpcParameters& parameters)
    : K_(lqr.K),
      limits_(std::move(limits)),
      solver_([&] {
        ActiveSetQpOptions options;
        options.max_iterations = parameters.max_iterations;
        return options;
      }()) {
  const int n = static_cast<int>(A.rows()), k = static_cast<int>(B.cols());
  if (A.cols() != n || B.rows() != n || K_.rows() != k || K_.cols() != n || R.rows() != k ||
      R.cols() != k || limits_.Gx.cols() != n || limits_.Gu.cols() != k) {
    throw Error("mpc: the sizes of A, B, K, R and the contact limits disagree");
  }
  if (!(parameters.dt > 0)) throw Error("mpc: 'dt' must be positive");
  stages_ = static_cast<int>(std::lround(parameters.horizon / parameters.dt));
  if (!(parameters.horizon > 0) || stages_ < 1) {
    throw Error("mpc: 'horizon' must be at least one stage of 'dt'");
  }
  moves_ = parameters.moves;
  if (moves_ < 1 || moves_ > stages_) {
    throw Error("mpc: 'moves' must be 1.." + std::to_string(stages_) + " (the stages)");
  }
  // ẋ = (A − BK)x + Bc, zero-order hold over dt
  const DiscreteModel closed = Discretize(A - B * K_, B, parameters.dt);
  phi_ = closed.Ad;
  gamma_ = closed.Bd;

  const int nc = k * moves_, rows = limits_.rows();
  // at stage 0 a row that c₀ does not enter (a joint range) is a fact about x₀, not a choice
  std::vector<int> first_rows;
  for (int i = 0; i < rows; ++i) {
    if (limits_.Gu.row(i).squaredNorm() > 0) first_rows.push_back(i);
  }
  const int first = static_cast<int>(first_rows.size()), total = first + rows * (stages_ - 1);
  const Eigen::MatrixXd g_closed = limits_.Gx - limits_.Gu * K_;
  qp_.H = Eigen::MatrixXd::Zero(nc, nc);
  // block b holds its correction over its stages: dt times their count
  for (int j = 0; j < stages_; ++j) {
    qp_.H.block(k * Block(j), k * Block(j), k, k) += 2 * parameters.dt * R;
  }
  qp_.g = Eigen::VectorXd::Zero(nc);
  qp_.A_eq.resize(0, nc);
  qp_.b_eq.resize(0);
  qp_.A_in.resize(total, nc);
  qp_.lower = Eigen::VectorXd::Constant(nc, -std::numeric_limits<double>::infinity());
  qp_.upper = Eigen::VectorXd::Constant(nc, std::numeric_limits<double>::infinity());
  b0_.resize(total);
  bx_.resize(total, n);
  Eigen::MatrixXd sx = Eigen::MatrixXd::Identity(n, n), sc = Eigen::MatrixXd::Zero(n, nc);
  for (int j = 0; j < stages_; ++j) {
    // g_closed x_j + Gu c_j ≤ h  as  −(g_closed Sc_j + Gu E_j) C ≥ g_closed Sx_j x₀ − h
    const int b = Block(j);
    Eigen::MatrixXd block = g_closed * sc;
    block.middleCols(k * b, k) += limits_.Gu;
    if (j == 0) {
      for (int r = 0; r < first; ++r) {
        qp_.A_in.row(r) = -block.row(first_rows[r]);
        b0_[r] = -limits_.h[first_rows[r]];
        bx_.row(r) = g_closed.row(first_rows[r]);
      }
    } else {
      const int at = first + rows * (j - 1);
      qp_.A_in.middleRows(at, rows) = -block;
      b0_.segment(at, rows) = -limits_.h;
      bx_.middleRows(at, rows) = g_closed * sx;
    }
    sc = phi_ * sc;
    sc.middleCols(k * b, k) += gamma_;
    sx = phi_ * sx;
  }
  qp_.b_in = b0_;
}

MpcStep LinearMpc::Solve(const Eigen::VectorXd& x) {
  MpcStep step;
  const int k = static_cast<int>(K_.rows());
  step.u = -K_ * x;
  step.c = Eigen::VectorXd::Zero(k * moves_);
  qp_.b_in.noalias() = bx_ * x;
  qp_.b_in += b0_;
  ++solves_;
  const QpSolution solution = solver_.Solve(qp_);
  step.status = solution.status;
  step.iterations = solution.iterations;
  if (solution.status != QpStatus::kSolved) {
    ++fallbacks_;
    return step;
  }
  step.fallback = false;
  step.c = solution.x;
  step.u += solution.x.head(k);
  step.active = static_cast<int>(solver_.active_set().size());
  constrained_ += step.active > 0;
  return step;
}

Eigen::MatrixXd LinearMpc::Predict(const Eigen::VectorXd& x, const Eigen::VectorXd& c) const {
  const int k = static_cast<int>(K_.rows());
  Eigen::MatrixXd states(x.size(), stages_ + 1);
  states.col(0) = x;
  for (int j = 0; j < stages_; ++j) {
    states.col(j + 1) = phi_ * states.col(j) + gamma_ * c.segment(k * Block(j), k);
  }
  return states;
}

}  // namespace hbal
