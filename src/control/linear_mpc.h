// a linear model-predictive controller on the reduced model inside the contact limits (issue 20,
// item 2; beyond the paper, whose u* is the lqr's −Kx̂).
//
// the input is parametrised about the lqr: u = −Kx + c, c held over each stage of dt, and the
// same over each of `moves` blocks of consecutive stages that cover the horizon (move blocking;
// pre-stabilised, "dual-mode" mpc). the cost is the lqr's, ∫₀ᵀ xᵀQx + uᵀRu dt + x(T)ᵀP x(T),
// with P the riccati solution of eq. (33) as the terminal cost. completing the square with the
// care (PA + AᵀP − PBR⁻¹BᵀP + Q = 0, K = R⁻¹BᵀP) gives, for any c(t), exactly
//   ∫₀ᵀ xᵀQx + uᵀRu dt + x(T)ᵀP x(T) = x₀ᵀP x₀ + ∫₀ᵀ cᵀR c dt,
// so the qp condensed over the corrections is  min dt Σ_j c_jᵀ R c_j  (j over the stages, c_j its
// block's correction), nothing in its cost depending on x₀: with no limit active the answer is
// c = 0, u = −Kx exactly. the limits of contact_limits.h hold at the start of every stage
// j < N = horizon / dt on the zero-order-hold discretisation of ẋ = (A − BK)x + Bc:
// x_j = Φʲx₀ + Σᵢ Φʲ⁻¹⁻ⁱΓ c_i, u_j = −Kx_j + c_j (at j = 0 only the rows c₀ enters). that makes
// rows A_in C ≥ b₀ + B_x x₀ with A_in, b₀, B_x formed once; each solve updates b_in and calls the
// project's active-set qp, warm-started from the last active set. a solve that is not kSolved
// gives the lqr's u = −Kx and counts as a fallback.
#ifndef HBAL_CONTROL_LINEAR_MPC_H_
#define HBAL_CONTROL_LINEAR_MPC_H_

#include <Eigen/Core>

#include "control/contact_limits.h"
#include "control/control_defaults.h"
#include "control/lqr.h"
#include "qp/active_set_qp_solver.h"
#include "qp/qp.h"

namespace hbal {

struct MpcStep {
  QpStatus status = QpStatus::kFailed;
  bool fallback = true;      // u is the lqr's −Kx
  Eigen::VectorXd u;         // −Kx + c₀, k
  Eigen::VectorXd c;         // the corrections of every block, k·moves (0 on fallback)
  int iterations = 0;
  int active = 0;            // active rows at the solution
};

class LinearMpc {
 public:
  // A, B: eq. (3); lqr: K and P of eq. (33) with the input weight R. throws Error on bad sizes
  // or parameters (dt ≤ 0, horizon < dt, moves outside 1..stages)
  LinearMpc(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
            const LinearQuadraticRegulatorResult& lqr, const Eigen::MatrixXd& R,
            ContactLimits limits, const MpcParameters& parameters);

  MpcStep Solve(const Eigen::VectorXd& x);

  int stages() const { return stages_; }
  int moves() const { return moves_; }
  int solves() const { return solves_; }
  int fallbacks() const { return fallbacks_; }
  int constrained() const { return constrained_; }  // solves with a limit active: c ≠ 0
  const ContactLimits& limits() const { return limits_; }
  // the qp of the last solve (b_in for its x)
  const QuadraticProgram& qp() const { return qp_; }
  // the predicted state at the start of every stage, x_0..x_N (2k x N+1), for corrections c
  Eigen::MatrixXd Predict(const Eigen::VectorXd& x, const Eigen::VectorXd& c) const;
  const Eigen::MatrixXd& closed_loop_transition() const { return phi_; }  // Φ
  const Eigen::MatrixXd& closed_loop_input() const { return gamma_; }     // Γ
  // the block of stage j: stages split into `moves` blocks of equal length (± 1 stage)
  int Block(int j) const { return static_cast<int>((static_cast<long>(j) * moves_) / stages_); }

 private:
  Eigen::MatrixXd K_, phi_, gamma_;
  ContactLimits limits_;
  int stages_ = 0, moves_ = 0;
  QuadraticProgram qp_;
  Eigen::VectorXd b0_;
  Eigen::MatrixXd bx_;
  ActiveSetQpSolver solver_;
  int solves_ = 0, fallbacks_ = 0, constrained_ = 0;
};

}  // namespace hbal

#endif  // HBAL_CONTROL_LINEAR_MPC_H_
