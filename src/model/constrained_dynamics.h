// full dynamics under flat contact constraints (paper III-B, eqs. 4-7), read from mujoco.
#ifndef HBAL_MODEL_CONSTRAINED_DYNAMICS_H_
#define HBAL_MODEL_CONSTRAINED_DYNAMICS_H_

#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// the terms of eqs. (4)-(7) at one state (θ, θ̇) with a set of contact bodies
struct ConstrainedDynamics {
  Eigen::MatrixXd M;           // joint-space inertia, n x n (eq. 4)
  Eigen::VectorXd h;           // c + g = qfrc_bias - qfrc_passive, n (eq. 4)
  Eigen::MatrixXd St;          // S^T from the actuator moments, n x nu (eq. 5)
  // constraint jacobian, m x n (eq. 6): 6 rows per contact body, then one per active joint
  // coupling of the model (equality_constraints.h)
  Eigen::MatrixXd Jc;
  Eigen::VectorXd Jcdot_qvel;  // J̇_C θ̇, m (eq. 6)
  int equality_rows = 0;       // the joint-coupling rows at the end of Jc
  // the rows of Jc that depend on the rows before them, ascending (DependentRows): Φ and φ
  // are made from the others. empty for most robots; two flat feet on legs of five joints (no
  // ankle roll) have one (J_C's rank 11 of 12)
  std::vector<int> dependent_rows;
  Eigen::MatrixXd Phi;         // constrained inverse inertia Φ, n x n (eq. 7)
  Eigen::VectorXd phi;         // φ, n (eq. 7)

  // θ̈ = Φ Sᵀ τ + φ (eq. 7)
  Eigen::VectorXd Acceleration(const Eigen::VectorXd& tau) const { return Phi * St * tau + phi; }
};

// which terms to compute: Φ needs J_C and mujoco's sparse factor of M (M dense is left empty);
// φ needs h and J̇_C θ̇ too; the equation of motion is M, h, Sᵀ, J_C and J̇_C θ̇ without Φ, φ (what
// the torque optimisation needs)
enum class DynamicsTerms { kPhiOnly, kAll, kEquationOfMotion };

// evaluates eqs. (4)-(7) at (qpos, qvel); each contact body adds 6 world-frame rows at its
// origin (3 translational, then 3 rotational), each active joint coupling one row. uses d as
// scratch: d's state is overwritten.
ConstrainedDynamics ComputeConstrainedDynamics(const mjModel* m, mjData* d,
                                               Eigen::Ref<const Eigen::VectorXd> qpos,
                                               Eigen::Ref<const Eigen::VectorXd> qvel,
                                               const std::vector<int>& contact_bodies,
                                               DynamicsTerms terms = DynamicsTerms::kAll);
// the same into dyn, reusing its storage: kEquationOfMotion makes no heap allocation once dyn
// has the sizes (Φ's terms do)
void ComputeConstrainedDynamics(const mjModel* m, mjData* d,
                                Eigen::Ref<const Eigen::VectorXd> qpos,
                                Eigen::Ref<const Eigen::VectorXd> qvel,
                                const std::vector<int>& contact_bodies, DynamicsTerms terms,
                                ConstrainedDynamics* dyn);

// the equation-of-motion terms (kEquationOfMotion) read from d at its own state, whose position
// and velocity stages are done there (mj_forward, or mj_step1 before the control is set): the
// same numbers ComputeConstrainedDynamics gives at d's qpos and qvel, without redoing the stages
ConstrainedDynamics EquationOfMotionFromData(const mjModel* m, const mjData* d,
                                             const std::vector<int>& contact_bodies);
// the same into dyn, reusing its storage: no heap allocation once it has the sizes (but for the
// rows of joint couplings) — what a controller calls every tick
void EquationOfMotionFromData(const mjModel* m, const mjData* d,
                              const std::vector<int>& contact_bodies, ConstrainedDynamics* dyn);

// the 6 rows per body of J_C at the kinematics already in d (mj_kinematics, mj_comPos done)
Eigen::MatrixXd ContactJacobian(const mjModel* m, const mjData* d,
                                const std::vector<int>& contact_bodies);
void ContactJacobian(const mjModel* m, const mjData* d, const std::vector<int>& contact_bodies,
                     Eigen::MatrixXd* jac);

// a row of J_C whose part outside the span of the rows before it is below this fraction of it
// (squared: the pivot of the gram matrix's cholesky in row order against its diagonal entry,
// sin² of the angle between the row and that span) depends on them: within 0.57° of the span.
// measured (tests/robots): legs of five joints give 1e-15-3e-7 through a push as the pelvis
// rolls, near-dependent rows the torque optimisation must not enforce (kept, they ask for the
// large accelerations of a near-singular closed chain and the robot falls); legs of six 2.6e-2
constexpr double kDependentRow = 1e-4;

// the rows of a gram matrix G = A Aᵀ (A's rows in any metric) that depend on the rows before
// them: a cholesky in row order that skips each row whose pivot is below kDependentRow times
// its diagonal entry (a zero row is dependent). ascending
std::vector<int> DependentRows(const Eigen::MatrixXd& gram);

// the independent rows of jc (those DependentRows of its row-normalised gram does not list),
// ascending
std::vector<int> IndependentRows(const Eigen::MatrixXd& jc);

// rank of a symmetric psd matrix: eigenvalues above relative_tolerance times the largest
int SymmetricRank(const Eigen::MatrixXd& symmetric, double relative_tolerance = 1e-9);

}  // namespace hbal

#endif  // HBAL_MODEL_CONSTRAINED_DYNAMICS_H_
