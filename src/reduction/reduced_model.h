// the k-DOF linear model of eqs. (1)-(3), derived from a full model, with the mappings between
// the two (eqs. 15, 16, 18).
#ifndef HBAL_REDUCTION_REDUCED_MODEL_H_
#define HBAL_REDUCTION_REDUCED_MODEL_H_

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/robot.h"
#include "reduction/derive_workspace.h"
#include "reduction/mode_selection.h"
#include "reduction/sampled_terms.h"

namespace hbal {

enum class TermsMethod { kSampled, kAnalytic };

struct DeriveOptions {
  std::vector<std::string> contacts;  // contact body names, 6 constraints each
  int order = 5;                      // k
  TermsMethod method = TermsMethod::kSampled;
  ModeSelection selection = ModeSelection::kSmallestSigma;
  SamplingOptions sampling;
  double epsilon = 1e-6;         // central-difference step of eq. (10)
  double rank_tolerance = 1e-9;  // σ below this times the largest count as zero
};

struct ReducedModel {
  std::string mjcf;
  std::vector<std::string> contacts;
  std::vector<int> contact_bodies;
  Eigen::VectorXd qpos0;  // θ₀, nq
  Eigen::VectorXd tau0;   // τ₀, nu (eq. 8)
  int nv = 0;
  // J_C's rows at θ₀ (eq. 6) and how many of them are independent (fewer for legs without an
  // ankle roll: Φ is made from those, model/constrained_dynamics.h)
  int constraints = 0, independent_constraints = 0;
  int rank = 0;                     // l
  Eigen::MatrixXd Phi;              // Φ₀ (eq. 7), n x n
  Eigen::VectorXd singular_values;  // all n σ of Φ₀, descending
  int k = 0;
  Eigen::VectorXd Sigma;  // Σ̂ = M̂⁻¹ (eq. 20), k
  Eigen::MatrixXd U;      // Û, n x k
  Eigen::MatrixXd G, C;   // Ĝ, Ĉ, k x k (eq. 1)
  Eigen::MatrixXd A, B;   // eq. (3): 2k x 2k, 2k x k
  Eigen::MatrixXd input_map;  // Ûᵀ Sᵀ, k x nu (eq. 18)

  // provenance and checks
  std::string method;     // sampled | analytic
  std::string selection;  // smallest | largest
  Eigen::MatrixXd G_analytic, C_analytic, G_sampled, C_sampled;
  double G_relative_difference = 0;  // |Ĝ_sampled − Ĝ_analytic| / |Ĝ_analytic|
  SamplingOptions sampling;
  double G_fit_residual = 0, C_fit_rms = 0;
  double epsilon = 1e-6;
  bool tau0_floor_can_hold = true;
  // what the modes do: com shift per unit q (3 x k, m) and the dof names (n)
  Eigen::MatrixXd com_directions;
  std::vector<std::string> dof_names;

  // eq. (16): q = Ûᵀ (θ ⊖ θ₀)
  Eigen::VectorXd ReducedCoordinates(const mjModel* m, const Eigen::VectorXd& qpos) const;
  // the same into q, with θ ⊖ θ₀ left in difference (no allocation once both are sized)
  void ReducedCoordinates(const mjModel* m, const double* qpos, Eigen::VectorXd* difference,
                          Eigen::VectorXd* q) const;
  // eq. (15): δθ = Û q, returned as the pose θ₀ ⊕ Û q
  Eigen::VectorXd FullPose(const mjModel* m, const Eigen::VectorXd& q) const;
  // eq. (18): u = Ûᵀ Sᵀ δτ
  Eigen::VectorXd ReducedInput(const Eigen::VectorXd& delta_tau) const {
    return input_map * delta_tau;
  }
};

// eq. (3): A = [0 1; −Σ̂Ĝ −Σ̂Ĉ], B = [0; Σ̂]
void StateSpace(const Eigen::VectorXd& sigma, const Eigen::MatrixXd& g, const Eigen::MatrixXd& c,
                Eigen::MatrixXd* a, Eigen::MatrixXd* b);

// derives the model at qpos0: τ₀, Φ₀ and its modes, Γ Û and Λ Û, Ĝ and Ĉ (both methods), A, B.
// the evaluations of eq. (7) are shared among the workspace's threads (none: the robot's own
// scratch data alone); the model is the same for any number of threads, to the bit.
// throws Error on an unknown body, k out of range, or a qpos0 of the wrong size or not finite.
ReducedModel DeriveReducedModel(Robot& robot, const Eigen::VectorXd& qpos0,
                                const DeriveOptions& options,
                                DeriveWorkspace* workspace = nullptr);

}  // namespace hbal

#endif  // HBAL_REDUCTION_REDUCED_MODEL_H_
