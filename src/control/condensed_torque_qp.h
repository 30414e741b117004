// the torque optimisation of eqs. (29)-(32) condensed onto the point forces f. the actuated rows
// of the equation of motion (4) give τ from θ̈ and f; its base rows and the contact constraint
// (6) fix 18 components of θ̈ given f: with A = [M_b; J_C] and Aᵀ = Q R, θ̈ = Q (ζ₁, ζ₂) where
// ζ₁ = R⁻ᵀ(c + A_f f) and ζ₂ is free (R = Lᵀ from A Aᵀ = L Lᵀ, A's rows scaled to norm 1; Q is
// never formed: only Q₁ = AᵀL⁻ᵀ and the projector I − Q₁Q₁ᵀ appear). Q is orthogonal, so
// W_a (eq. 32) costs ½W_a‖ζ − Qᵀθ̈*‖², and in ζ₂ only that and the rank-k term of u (eq. 30)
// remain: ζ₂ is minimised out in closed form through a k x k cholesky (push-through identity).
// what is left is a qp over the point forces (3 per contact point: 24 for two box soles), and
// the forces λ of the model's joint couplings (free, as f without bounds or weight), whose only
// constraints are the friction pyramids; its minimiser, expanded, is the full problem's
// (the minimiser is unique). for W_τ = 0 and an Sᵀ with one nonzero per actuator (one joint
// each); otherwise TorqueOptimizer::Formulate is used. bounds on τ are not in it: the optimizer
// checks its answer against them.
#ifndef HBAL_CONTROL_CONDENSED_TORQUE_QP_H_
#define HBAL_CONTROL_CONDENSED_TORQUE_QP_H_

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "qp/qp.h"
#include "qp/small_product.h"

namespace hbal {

struct ConstrainedDynamics;
struct TorqueProblemTerms;
struct TorqueWeights;

class CondensedTorqueQp {
 public:
  // builds the qp over f; false when the condensed form does not apply (see above, or W_a,
  // W_u ≤ 0, or dependent rows in [M_b; J_C])
  bool Formulate(const TorqueProblemTerms& terms, const Eigen::MatrixXd& input_map,
                 const Eigen::VectorXd& tau0, const TorqueWeights& weights);
  const QuadraticProgram& qp() const { return qp_; }
  // θ̈ and τ of the full problem's minimiser with point forces f, after a true Formulate of
  // the same terms
  void Expand(const TorqueProblemTerms& terms, const Eigen::VectorXd& f, Eigen::VectorXd* qacc,
              Eigen::VectorXd* tau);

 private:
  // the row of Sᵀ each actuator drives (gear_ its entry) and the rows none drives
  bool FindActuatedRows(const Eigen::MatrixXd& st);
  // A = [J_C; M_b] (J_C's `rows`, all when null), its rows scaled, A Aᵀ and its cholesky; the
  // count of J_C's rows in A
  int BuildConstraintRows(const ConstrainedDynamics& dyn, const std::vector<int>* rows);
  // whether the cholesky met no dependent row among J_C's first m
  bool ContactRowsIndependent(int m) const;
  // a's actuated columns (a: M, or J_p and J_eq): a block of a itself when they are one run of
  // consecutive columns (no copy), else `gathered`, the copy Formulate made
  Eigen::Ref<const Eigen::MatrixXd> Actuated(const Eigen::MatrixXd& a,
                                             const Eigen::MatrixXd& gathered) const;

  Eigen::MatrixXd st_;  // the Sᵀ they were found for
  bool structured_ = false;
  std::vector<int> actuated_row_, base_row_;
  bool actuated_block_ = false;            // actuated_row_ is one run of consecutive rows
  std::vector<char> driven_;
  Eigen::VectorXd gear_, gear_inverse_;
  Eigen::MatrixXd a_;                      // A = [J_C; M_b], each row scaled to 1
  std::vector<int> jc_rows_;               // J_C's independent rows when some depend, else empty
  Eigen::VectorXd row_scale_;
  Eigen::MatrixXd gram_;                   // A Aᵀ = L Lᵀ
  Eigen::LLT<Eigen::MatrixXd> gram_llt_;
  Eigen::MatrixXd f_map_;                  // [F ζ₁₀ − t₁], F = L⁻¹A_f: ζ₁ = ζ₁₀ + F f
  Eigen::VectorXd zeta10_;
  int zero_rows_ = -1;                     // J_C's rows, f_map_'s zero block
  // M_aᵀ, J_p's columns, at the actuated rows, when those are not one run (else blocks of the
  // terms' own: Actuated)
  Eigen::MatrixXd m_actuated_, j_actuated_;
  Eigen::MatrixXd input_map_;              // the ÛᵀSᵀ B̃ was made from
  // B̃ = ÛᵀSᵀ D⁻¹ (D the actuated entries of Sᵀ) as the products take it: −B̃ and B̃ᵀ
  Eigen::MatrixXd b_negated_, b_scaled_t_;
  Eigen::MatrixXd kt_;                     // [Kᵀ θ̈*], K = B̃ M_a
  Eigen::MatrixXd rotated_;                // Q₁ᵀ[Kᵀ θ̈*] = [K₁ᵀ t₁]
  Eigen::MatrixXd rotated_t_;              // K₁
  Eigen::MatrixXd gram_k_;                 // [U_w t₂]ᵀ[U_w t₂]
  Eigen::MatrixXd u_f_, v_, n_inverse_;    // [U_f δ], L_N⁻¹[U_f δ], N⁻¹ = I/W_u + U_wU_wᵀ/W_a
  Eigen::MatrixXd g_t_;                    // Gᵀ, h_ = Gᵀ G
  Eigen::MatrixXd h_;                      // H and gᵀ below it (lower triangle)
  // the products of every Formulate (small_product.h)
  SmallProduct kt_product_;                                  // M_a B̃ᵀ
  SmallProduct gram_product_{SmallProduct::Right::kTransposed};  // A Aᵀ
  SmallProduct rotated_product_;                             // A [Kᵀ θ̈*]
  SmallProduct u_f_product_;                                 // K₁[F ζ₁₀ − t₁]
  SmallProduct input_product_{SmallProduct::Right::kTransposed, true};  // − B̃ J_p,aᵀ
  SmallProduct hessian_product_{SmallProduct::Right::kTransposed};      // Gᵀ G
  Eigen::LLT<Eigen::MatrixXd> n_llt_;
  Eigen::VectorXd scratch_, zeta_;
  Eigen::VectorXd h_actuated_, point_weights_;  // h_a; W_c per point force
  double w_a_ = 1;
  int corners_ = -1;
  int unknowns_ = -1;                      // f's and λ's count the constraints were built for
  Eigen::MatrixXd stacked_;                // [J_p; J_eq] when the model has joint couplings
  double friction_ = -1;
  QuadraticProgram qp_;
};

}  // namespace hbal

#endif  // HBAL_CONTROL_CONDENSED_TORQUE_QP_H_
