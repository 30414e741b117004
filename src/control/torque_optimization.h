// the torque optimisation of paper IV-A (eqs. 29-32): from the reduced model's desired input u*
// and the joints' desired accelerations θ̈* to joint torques, with contact force limits.
#ifndef HBAL_CONTROL_TORQUE_OPTIMIZATION_H_
#define HBAL_CONTROL_TORQUE_OPTIMIZATION_H_

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "control/condensed_torque_qp.h"
#include "model/constrained_dynamics.h"
#include "qp/qp.h"

namespace hbal {

struct TorqueWeights {
  double w_u = 1;      // W_u (eq. 30)
  double w_a = 1;      // W_a (eq. 32)
  double w_tau = 0;    // W_τ (eq. 29)
  double friction = 1;  // μ: |f_x|, |f_y| ≤ μ f_z at every contact point
  double torque_limit = std::numeric_limits<double>::infinity();  // |τ| bound, N·m
  // per actuator, the force it can apply (the model's limits, model/actuators.h); empty: none
  Eigen::VectorXd tau_lower, tau_upper;

  // some bound on τ: torque_limit or the per-actuator ones
  bool Bounded() const;
  // the bounds on τ_i, both of them
  double Lower(int i) const;
  double Upper(int i) const;
};

// the state-dependent terms at one control step
struct TorqueProblemTerms {
  const ConstrainedDynamics* dynamics;  // M, h, Sᵀ, J_C, J̇_C θ̇ at (θ, θ̇)
  // J_p: 3 rows per contact point (contact_surface.h), the points of each contact body in turn
  Eigen::MatrixXd corner_jacobian;
  Eigen::VectorXd u_star;               // u*, k
  Eigen::VectorXd qacc_star;            // θ̈* (eq. 31), n
  Eigen::VectorXd w_c;                  // W_c per contact body (the stepping ramp raises one)
  std::vector<int> contact_points;      // the number of points of each contact body
};

// the W_c of each point force's component (3 per point), from the per-contact weights; throws
// Error unless the terms have one weight and one point count per contact body and J_p's rows
// match the counts
Eigen::VectorXd PointForceWeights(const TorqueProblemTerms& terms);
void PointForceWeights(const TorqueProblemTerms& terms, Eigen::VectorXd* weights);

struct TorqueSolution {
  QpStatus status = QpStatus::kFailed;
  Eigen::VectorXd tau;            // τ, nu
  Eigen::VectorXd qacc;           // the θ̈ the solution expects
  Eigen::VectorXd corner_forces;  // the expected contact forces, 3 per point, world frame
  Eigen::VectorXd equality_forces;  // λ, one per joint coupling row of J_C (may be empty)
  double objective = 0;
};

// unknowns x = (θ̈, τ, f, λ): minimise ½Z_u + ½Z_a + ½τᵀW_ττ + ½fᵀW_cf (eq. 29) with
// u = ÛᵀSᵀ(τ − τ₀), subject to the equation of motion (4), M θ̈ + h = Sᵀτ + J_pᵀf + J_eqᵀλ,
// and the constraint (6), J_Cθ̈ + J̇_Cθ̇ = 0, so that the expected forces are the ones that keep
// the soles in place (and the model's joint couplings, J_eq the last dyn.equality_rows rows of
// J_C, λ their forces: free, unweighted; none for most robots); every point force in its
// friction pyramid with f_z ≥ 0, which puts the centre of pressure inside each sole (the
// convex polygon of its points, any number of them).
// one solved problem, for cross-checking backends on the problems of a real run
struct LoggedQp {
  QuadraticProgram qp;       // the full problem (Formulate)
  QpSolution solution;       // x = (θ̈, τ, f), its objective
  QuadraticProgram solved;   // what the backend solved: the condensed qp over f, or qp
};

// the rows μf_z ∓ f_x ≥ 0, μf_z ∓ f_y ≥ 0 of each point's friction pyramid, 4 per point, over
// `columns` unknowns of which the point forces start at `first`
Eigen::MatrixXd FrictionPyramidRows(int corners, double friction, int columns, int first);

class TorqueOptimizer {
 public:
  // input_map: ÛᵀSᵀ (k x nu); tau0: τ₀
  TorqueOptimizer(Eigen::MatrixXd input_map, Eigen::VectorXd tau0, TorqueWeights weights,
                  std::unique_ptr<QpSolver> solver);

  // the qp of one step over x = (θ̈, τ, f) (exposed for tests and for recording problems)
  QuadraticProgram Formulate(const TorqueProblemTerms& terms) const;
  // solves the condensed qp over f (condensed_torque_qp.h) when it applies, else Formulate's;
  // with bounds on τ the condensed qp's answer stands when it keeps them (it is then the bounded
  // problem's minimiser too), else Formulate's, which has them, is solved
  TorqueSolution Solve(const TorqueProblemTerms& terms);
  // the same into solution, reusing its storage and the optimizer's: with the condensed qp and
  // the active-set backend no heap allocation once the sizes are set (but when logging). on
  // failure only status is meaningful
  void Solve(const TorqueProblemTerms& terms, TorqueSolution* solution);
  const QpSolver& solver() const { return *solver_; }
  const TorqueWeights& weights() const { return weights_; }
  // every later Solve appends its problem and solution here (nullptr: none)
  void set_log(std::vector<LoggedQp>* log) { log_ = log; }

 private:
  Eigen::MatrixXd input_map_;
  Eigen::VectorXd tau0_;
  TorqueWeights weights_;
  std::unique_ptr<QpSolver> solver_;
  Eigen::VectorXd input_tau0_;  // ÛᵀSᵀτ₀
  CondensedTorqueQp condensed_;
  // Solve's buffers: the point forces' weights, ÛᵀSᵀτ of the objective, the backend's solution
  Eigen::VectorXd point_weights_, reduced_input_;
  QpSolution qp_solution_;
  std::vector<LoggedQp>* log_ = nullptr;

  // Formulate's qp solved by the backend into result (and logged)
  void SolveFull(const TorqueProblemTerms& terms, TorqueSolution* result);
  bool WithinBounds(const Eigen::VectorXd& tau) const;
};

}  // namespace hbal

#endif  // HBAL_CONTROL_TORQUE_OPTIMIZATION_H_
