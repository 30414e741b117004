#include "reduction/sampled_terms.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/QR>

#include "model/constrained_dynamics.h"
#include "model/contact_ik.h"
#include "model/error.h"
#include "model/holding_torque.h"
#include "model/tangent.h"

namespace hbal {
namespace {

// least squares X with X Q = Y, columns of Q and Y being samples
Eigen::MatrixXd FitRight(const Eigen::MatrixXd& q, const Eigen::MatrixXd& y) {
  return q.transpose().colPivHouseholderQr().solve(y.transpose()).transpose();
}

}  // namespace

Eigen::MatrixXd AnalyticG(const Linearization& lin, const ModeBasis& basis) {
  return -(basis.Sigma.cwiseInverse().asDiagonal() * basis.U.transpose() * lin.Gamma * basis.U);
}

Eigen::MatrixXd AnalyticC(const Linearization& lin, const ModeBasis& basis) {
  return -(basis.Sigma.cwiseInverse().asDiagonal() * basis.U.transpose() * lin.Lambda * basis.U);
}

SampledTerms FitSampledTerms(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos0,
                             const Eigen::VectorXd& tau0, const std::vector<int>& contact_bodies,
                             const ModeBasis& basis, const SamplingOptions& options) {
  const int k = static_cast<int>(basis.Sigma.size());
  const int nv = m->nv;
  if (options.samples < 2 * k || options.samples % 2 != 0) {
    throw Error("sampling: samples = " + std::to_string(options.samples) +
                " must be even and at least 2k = " + std::to_string(2 * k));
  }
  if (!(options.magnitude > 0) || options.magnitude > 0.5) {
    throw Error("sampling: magnitude = " + std::to_string(options.magnitude) +
                " must be in (0, 0.5]");
  }
  const Eigen::MatrixXd& u = basis.U;
  Eigen::MatrixXd st = ComputeConstrainedDynamics(m, d, qpos0, Eigen::VectorXd::Zero(nv),
                                                  contact_bodies, DynamicsTerms::kPhiOnly).St;
  Eigen::MatrixXd input_map = u.transpose() * st;  // eq. (18)
  std::vector<BodyPose> targets = BodyPoses(m, d, qpos0, contact_bodies);

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, options.magnitude);
  auto random_reduced = [&] {
    Eigen::VectorXd q(k);
    for (int i = 0; i < k; ++i) q[i] = normal(rng);
    return q;
  };

  const int n_samples = options.samples;
  Eigen::MatrixXd q_samples(k, n_samples), g_rhs(k, n_samples);
  std::vector<Eigen::VectorXd> poses;
  SampledTerms result;
  for (int pair = 0; pair < n_samples / 2; ++pair) {
    Eigen::VectorXd q = random_reduced();
    for (int sign = 0; sign < 2; ++sign) {
      int i = 2 * pair + sign;
      Eigen::VectorXd guess = IntegratePose(m, qpos0, u * q, sign == 0 ? 1.0 : -1.0);
      Eigen::VectorXd pose = ProjectOntoContacts(m, d, guess, targets);
      Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = pose;
      mj_kinematics(m, d);
      result.max_contact_error =
          std::max(result.max_contact_error, PoseError(d, targets).lpNorm<Eigen::Infinity>());
      ContactTorque hold = ComputeHoldingTorque(m, d, pose, contact_bodies);
      q_samples.col(i) = u.transpose() * PoseDifference(m, qpos0, pose);  // eq. (16)
      g_rhs.col(i) = input_map * (hold.tau - tau0);                       // eq. (18)
      poses.push_back(pose);
    }
  }
  // eq. (23)
  result.G = FitRight(q_samples, g_rhs);
  result.G_residual = (result.G * q_samples - g_rhs).norm() / g_rhs.norm();

  // Ĉ: at each sampled pose a velocity pair ±θ̇ᵢ
  Eigen::MatrixXd qd_samples(k, n_samples), c_rhs(k, n_samples);
  for (int pair = 0; pair < n_samples / 2; ++pair) {
    const Eigen::VectorXd& pose = poses[2 * pair];
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
    ConstrainedDynamics at_rest = ComputeConstrainedDynamics(m, d, pose, zero, contact_bodies,
                                                             DynamicsTerms::kPhiOnly);
    Eigen::MatrixXd jc = at_rest.Jc;
    Eigen::VectorXd qd = random_reduced();
    Eigen::VectorXd raw = u * qd;
    // project onto the null space of J_C at this pose: θ̇ − J_C⁺ J_C θ̇
    Eigen::VectorXd qvel = raw;
    if (jc.rows() > 0) qvel -= jc.transpose() * (jc * jc.transpose()).ldlt().solve(jc * raw);
    for (int sign = 0; sign < 2; ++sign) {
      int i = 2 * pair + sign;
      Eigen::VectorXd v = sign == 0 ? qvel : Eigen::VectorXd(-qvel);
      ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, d, pose, v, contact_bodies);
      // the least-norm θ̈ with J_C θ̈ = −J̇_C θ̇ (eq. 6)
      Eigen::VectorXd qacc = Eigen::VectorXd::Zero(nv);
      if (jc.rows() > 0) {
        qacc = -dyn.Jc.transpose() * (dyn.Jc * dyn.Jc.transpose()).ldlt().solve(dyn.Jcdot_qvel);
      }
      ContactTorque torque = ComputeContactTorque(m, d, pose, v, qacc, contact_bodies);
      qd_samples.col(i) = u.transpose() * v;
      c_rhs.col(i) = input_map * (torque.tau - tau0) -
                     basis.Sigma.cwiseInverse().asDiagonal() * (u.transpose() * qacc) -
                     result.G * q_samples.col(2 * pair);
    }
  }
  result.C = FitRight(qd_samples, c_rhs);
  result.C_rms = (result.C * qd_samples - c_rhs).norm() / std::sqrt(double(n_samples));
  return result;
}

}  // namespace hbal
