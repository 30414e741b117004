// Ĝ and Ĉ of the reduced model: by sampling poses and velocities (eq. 23), and analytically
// from Γ and Λ (eqs. 21-22).
#ifndef HBAL_REDUCTION_SAMPLED_TERMS_H_
#define HBAL_REDUCTION_SAMPLED_TERMS_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "reduction/linearization.h"
#include "reduction/mode_selection.h"

namespace hbal {

struct SamplingOptions {
  int samples = 20;         // N poses (and as many velocities), in ± pairs
  double magnitude = 0.01;  // standard deviation of each reduced coordinate, rad or m
  uint64_t seed = 1;
};

struct SampledTerms {
  Eigen::MatrixXd G;          // Ĝ, k x k
  Eigen::MatrixXd C;          // Ĉ, k x k
  double G_residual = 0;      // |Ĝ Q − Y| / |Y| of the least-squares fit
  double C_rms = 0;           // rms of Ĉ Q̇ − Y per sample, N·m (Ĉ ≈ 0 makes a ratio moot)
  double max_contact_error = 0;  // worst contact-body pose error after ik, m or rad
};

// the samples: Δθᵢ = ±Û qᵢ, qᵢ ~ N(0, magnitude²), made contact-consistent by ik; τᵢ by the
// same rule as τ₀ (model/holding_torque.h); then Ĝ from Ĝ Ûᵀ Δθ'ᵢ = Ûᵀ Sᵀ (τᵢ − τ₀) (eq. 23).
// at each pose a velocity ±θ̇ᵢ in the contacts' null space, with the least-norm acceleration
// that satisfies eq. (6), gives Ĉ Ûᵀθ̇ᵢ = ÛᵀSᵀ(τᵢ − τ₀) − Σ̂⁻¹Ûᵀθ̈ᵢ − Ĝ Ûᵀ Δθ'ᵢ. the ± pairs
// cancel the even (second-order) terms in both fits. input_map is Ûᵀ Sᵀ at θ₀ (eq. 18).
// the pairs are evaluated on the threads of data (derive_workspace.h), each into its own slots,
// the random numbers drawn first and the fits made after in one order: the result does not
// depend on the number of threads.
SampledTerms FitSampledTerms(const mjModel* m, const std::vector<mjData*>& data,
                             const Eigen::VectorXd& qpos0, const Eigen::VectorXd& tau0,
                             const std::vector<int>& contact_bodies, const ModeBasis& basis,
                             const Eigen::MatrixXd& input_map, const SamplingOptions& options);

// eq. (21): Ĝ = −Σ̂⁻¹ Ûᵀ Γ Û
Eigen::MatrixXd AnalyticG(const Linearization& lin, const ModeBasis& basis);
Eigen::MatrixXd AnalyticG(const ModeLinearization& lin, const ModeBasis& basis);
// eq. (22): Ĉ = −Σ̂⁻¹ Ûᵀ Λ Û
Eigen::MatrixXd AnalyticC(const Linearization& lin, const ModeBasis& basis);
Eigen::MatrixXd AnalyticC(const ModeLinearization& lin, const ModeBasis& basis);

}  // namespace hbal

#endif  // HBAL_REDUCTION_SAMPLED_TERMS_H_
