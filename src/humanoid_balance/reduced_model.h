// a k-DOF linear model of a humanoid's dynamics (Yamane, eqs. 1-3), derived from its mjModel at
// a pose with its feet flat on the floor.
#ifndef HUMANOID_BALANCE_REDUCED_MODEL_H_
#define HUMANOID_BALANCE_REDUCED_MODEL_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace humanoid_balance {

namespace internal {
struct DerivedModel;  // the derivation as the controller needs it
}  // namespace internal

struct DeriveRequest {
  // the pose θ₀ the model is derived at: "stand" (the soles flat on the floor, knees bent), a
  // keyframe's name, or "default" (the model's qpos0); ignored when qpos is given (nq entries)
  std::string pose = "stand";
  Eigen::VectorXd qpos;
  // the contact bodies, 6 constraints each; empty: the model's feet, found from its tree
  std::vector<std::string> contacts;
  int order = 5;  // k, the modes kept (1 .. the rank of Φ₀)
};

struct ReducedModel {
  int k = 0;                          // modes kept
  int nq = 0, nv = 0, nu = 0;         // of the full model
  std::vector<std::string> contacts;  // the contact bodies (found ones when none were named)
  // J_C's rows at θ₀ (eq. 6), how many are independent (fewer for five-joint legs), Φ₀'s rank l
  int constraints = 0, independent_constraints = 0, rank = 0;
  Eigen::VectorXd qpos0;  // θ₀, nq (rad and m; the base's quaternion w, x, y, z)
  Eigen::VectorXd tau0;   // τ₀, nu, N·m: the torques that hold θ₀ on the contacts (eq. 8)
  Eigen::MatrixXd Phi;    // Φ₀, nv x nv, the inverse inertia seen through the contacts (eq. 7)
  Eigen::VectorXd singular_values;  // all nv σ of Φ₀, descending (eq. 11)
  Eigen::VectorXd Sigma;  // Σ̂, k: the kept σ, the largest inertias first (eq. 20)
  Eigen::MatrixXd U;      // Û, nv x k, orthonormal: δθ = Û q (eq. 15)
  Eigen::MatrixXd G, C;   // Ĝ, Ĉ, k x k (eq. 1)
  Eigen::MatrixXd A, B;   // ẋ = A x + B u, x = (q, q̇): 2k x 2k, 2k x k (eq. 3)
  Eigen::MatrixXd input_map;  // Ûᵀ Sᵀ, k x nu: u = Ûᵀ Sᵀ (τ − τ₀) (eq. 18)
  // the derivation itself, as Controller reads it (the fields above are a copy)
  std::shared_ptr<const internal::DerivedModel> derived;
};

// derives the model of m at the request's pose; m's own floor holds the soles. throws Error
// naming the body, pose or order at fault (a body that does not exist, soles off the floor, k
// past the rank)
ReducedModel Derive(const mjModel* m, const DeriveRequest& request = {});
// the same from an mjcf file, with a floor added when the model has none (as hbal derive does)
ReducedModel Derive(const std::string& mjcf_path, const DeriveRequest& request = {});

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

// an mjcf file compiled as Derive(mjcf_path) compiles it (a floor added when it has none);
// throws Error with mujoco's message, naming the file and line
MjModelPtr LoadModel(const std::string& mjcf_path);

// the model's position and velocity servos made motors with the same force range, so that the
// controller's torques drive them (hbal's `actuators: torque`); returns their names
std::vector<std::string> MakeMotors(mjModel* m);

}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_REDUCED_MODEL_H_
