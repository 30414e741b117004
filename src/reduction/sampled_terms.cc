#include "reduction/sampled_terms.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/QR>

#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/pose/contact_ik.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "reduction/derive_workspace.h"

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

Eigen::MatrixXd AnalyticG(const ModeLinearization& lin, const ModeBasis& basis) {
  return -(basis.Sigma.cwiseInverse().asDiagonal() * basis.U.transpose() * lin.GammaU);
}

Eigen::MatrixXd AnalyticC(const ModeLinearization& lin, const ModeBasis& basis) {
  return -(basis.Sigma.cwiseInverse().asDiagonal() * basis.U.transpose() * lin.LambdaU);
}

SampledTerms FitSampledTerms(const mjModel* m, const std::vector<mjData*>& data,
                             const Eigen::VectorXd& qpos0, const Eigen::VectorXd& tau0,
                             const std::vector<int>& contact_bodies, const ModeBasis& basis,
                             const Eigen::MatrixXd& input_map, const SamplingOptions& options) {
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
  if (data.empty()) throw Error("sampling: no scratch data to work on");
  const Eigen::MatrixXd& u = basis.U;
  const std::vector<BodyPose> targets = BodyPoses(m, data[0], qpos0, contact_bodies);

  // the random numbers in the order of one pass: every pair's pose, then every pair's velocity
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, options.magnitude);
  auto random_reduced = [&] {
    Eigen::VectorXd q(k);
    for (int i = 0; i < k; ++i) q[i] = normal(rng);
    return q;
  };
  const int n_samples = options.samples, pairs = n_samples / 2;
  std::vector<Eigen::VectorXd> pose_draws(pairs), velocity_draws(pairs);
  for (Eigen::VectorXd& q : pose_draws) q = random_reduced();
  for (Eigen::VectorXd& q : velocity_draws) q = random_reduced();

  // each pair on a thread: the poses ±Û qᵢ made consistent, their τᵢ; at the + pose the
  // velocities ±θ̇ᵢ, their accelerations and torques
  struct Sample {
    Eigen::VectorXd pose, hold_tau, qvel, qacc, torque_tau;
    double contact_error = 0;
  };
  std::vector<Sample> samples(n_samples);
  ParallelFor(pairs, data, [&](int pair, mjData* d) {
    for (int sign = 0; sign < 2; ++sign) {
      Sample& sample = samples[2 * pair + sign];
      Eigen::VectorXd guess =
          IntegratePose(m, qpos0, u * pose_draws[pair], sign == 0 ? 1.0 : -1.0);
      sample.pose = ProjectOntoContacts(m, d, guess, targets);
      Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = sample.pose;
      mj_kinematics(m, d);
      sample.contact_error = PoseError(d, targets).lpNorm<Eigen::Infinity>();
      sample.hold_tau = ComputeHoldingTorque(m, d, sample.pose, contact_bodies).tau;
    }
    const Eigen::VectorXd& pose = samples[2 * pair].pose;
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
    // J_C at the pose: the equation-of-motion terms skip Φ, and J_C is the same
    ConstrainedDynamics at_rest = ComputeConstrainedDynamics(m, d, pose, zero, contact_bodies,
                                                             DynamicsTerms::kEquationOfMotion);
    Eigen::MatrixXd jc = at_rest.Jc;
    Eigen::VectorXd raw = u * velocity_draws[pair];
    // project onto the null space of J_C at this pose: θ̇ − J_C⁺ J_C θ̇
    Eigen::VectorXd qvel = raw;
    if (jc.rows() > 0) qvel -= jc.transpose() * (jc * jc.transpose()).ldlt().solve(jc * raw);
    for (int sign = 0; sign < 2; ++sign) {
      Sample& sample = samples[2 * pair + sign];
      sample.qvel = sign == 0 ? qvel : Eigen::VectorXd(-qvel);
      const Eigen::VectorXd& v = sample.qvel;
      ConstrainedDynamics dyn = ComputeConstrainedDynamics(m, d, pose, v, contact_bodies);
      // the least-norm θ̈ with J_C θ̈ = −J̇_C θ̇ (eq. 6)
      Eigen::VectorXd qacc = Eigen::VectorXd::Zero(nv);
      if (jc.rows() > 0) {
        qacc = -dyn.Jc.transpose() * (dyn.Jc * dyn.Jc.transpose()).ldlt().solve(dyn.Jcdot_qvel);
      }
      sample.qacc = qacc;
      sample.torque_tau = ComputeContactTorque(m, d, pose, v, qacc, contact_bodies).tau;
    }
  });

  // eq. (23)
  SampledTerms result;
  Eigen::MatrixXd q_samples(k, n_samples), g_rhs(k, n_samples);
  for (int i = 0; i < n_samples; ++i) {
    result.max_contact_error = std::max(result.max_contact_error, samples[i].contact_error);
    q_samples.col(i) = u.transpose() * PoseDifference(m, qpos0, samples[i].pose);  // eq. (16)
    g_rhs.col(i) = input_map * (samples[i].hold_tau - tau0);                      // eq. (18)
  }
  result.G = FitRight(q_samples, g_rhs);
  result.G_residual = (result.G * q_samples - g_rhs).norm() / g_rhs.norm();

  // Ĉ: at each sampled pose a velocity pair ±θ̇ᵢ
  Eigen::MatrixXd qd_samples(k, n_samples), c_rhs(k, n_samples);
  for (int i = 0; i < n_samples; ++i) {
    const Sample& sample = samples[i];
    qd_samples.col(i) = u.transpose() * sample.qvel;
    c_rhs.col(i) = input_map * (sample.torque_tau - tau0) -
                   basis.Sigma.cwiseInverse().asDiagonal() * (u.transpose() * sample.qacc) -
                   result.G * q_samples.col(2 * (i / 2));
  }
  result.C = FitRight(qd_samples, c_rhs);
  result.C_rms = (result.C * qd_samples - c_rhs).norm() / std::sqrt(double(n_samples));
  return result;
}

}  // namespace hbal
