#include "control/balance_controller.h"

#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "control/stopwatch.h"
#include "model/actuators.h"
#include "model/constrained_dynamics.h"
#include "model/contact_surface.h"
#include "model/tangent.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// the parameters' weights and the model's bounds on τ (none for robots without limits)
TorqueWeights WeightsOf(const ControlParameters& p, const mjModel* m) {
  TorqueWeights weights;
  const ActuatorBounds bounds = ReadActuatorBounds(m);
  if (bounds.Any()) {
    weights.tau_lower = bounds.lower;
    weights.tau_upper = bounds.upper;
  }
  weights.w_u = p.w_u;
  weights.w_a = p.w_a;
  weights.w_tau = p.w_tau;
  weights.friction = p.friction;
  weights.torque_limit = p.torque_limit;
  return weights;
}

// a diagonal of k entries: the per-mode list, or the scalar k times
Eigen::VectorXd PerMode(const char* key, double scalar, const std::vector<double>& per_mode,
                        int k) {
  if (per_mode.empty()) return Eigen::VectorXd::Constant(k, scalar);
  if (static_cast<int>(per_mode.size()) != k) {
    throw Error(std::string("'") + key + "' lists " + std::to_string(per_mode.size()) +
                " weights for a model of order " + std::to_string(k));
  }
  return Eigen::Map<const Eigen::VectorXd>(per_mode.data(), k);
}

// a scratch mjData of the controller's own
MjDataPtr NewData(const mjModel* m) {
  MjDataPtr d(mj_makeData(m));
  if (!d) throw Error("controller: mujoco could not allocate mjData");
  return d;
}

}  // namespace

Eigen::MatrixXd LqrStateWeight(const ControlParameters& parameters, int k) {
  Eigen::VectorXd diagonal(2 * k);
  diagonal << PerMode("q_weight", parameters.q_weight, parameters.q_weights, k),
      PerMode("qdot_weight", parameters.qdot_weight, parameters.qdot_weights, k);
  return diagonal.asDiagonal();
}

Eigen::MatrixXd LqrInputWeight(const ControlParameters& parameters, int k) {
  return PerMode("r_weight", parameters.r_weight, parameters.r_weights, k).asDiagonal();
}

BalanceController::BalanceController(const Robot& robot, const ReducedModel& model,
                                     const ControlParameters& parameters,
                                     std::unique_ptr<QpSolver> solver)
    : m_(robot.model()),
      model_(model),
      parameters_(parameters),
      contact_bodies_(robot.BodyIds(model.contacts)),
      lqr_(LinearQuadraticRegulator(model.A, model.B, LqrStateWeight(parameters, model.k),
                                    LqrInputWeight(parameters, model.k))),
      observer_(model.A, model.B, robot.model()->opt.timestep, parameters.observer_poles[0],
                parameters.observer_poles[1]),
      optimizer_(model.input_map, model.tau0, WeightsOf(parameters, robot.model()),
                 std::move(solver)),
      reference_(model.qpos0),
      last_tau_(model.tau0) {
  RequireMotors(m_, robot.path());
  // the soles at the nominal pose, carried with the feet every step (on a data of the
  // constructor's own, freed after it: scratch_ is made only if a Step redoes the kinematics)
  MjDataPtr setup = NewData(m_);
  mju_copy(setup->qpos, model.qpos0.data(), m_->nq);
  mj_kinematics(m_, setup.get());
  surfaces_ = FindContactSurfaces(m_, setup.get(), contact_bodies_);
  terms_.w_c = Eigen::VectorXd::Constant(model.contacts.size(), parameters.w_c);
  terms_.contact_points = ContactPointCounts(surfaces_);
  if (parameters.controller == "mpc") {
    ContactLimitOptions options;
    options.friction = parameters.friction;
    options.cop_margin = parameters.mpc.cop_margin;
    options.min_normal_force = parameters.mpc.min_normal_force;
    options.joint_ranges = parameters.mpc.joint_ranges;
    options.joint_margin = parameters.mpc.joint_margin;
    options.tau_lower = optimizer_.weights().tau_lower;
    options.tau_upper = optimizer_.weights().tau_upper;
    mpc_ = std::make_unique<LinearMpc>(
        model.A, model.B, lqr_, LqrInputWeight(parameters, model.k),
        LinearizeContactLimits(m_, setup.get(), model, options), parameters.mpc);
  } else if (parameters.controller != "lqr") {
    throw Error("controller must be lqr or mpc, not '" + parameters.controller + "'");
  }
}

void BalanceController::Reset(const mjData* measured) {
  Eigen::Map<const Eigen::VectorXd> qpos(measured->qpos, m_->nq);
  Eigen::Map<const Eigen::VectorXd> qvel(measured->qvel, m_->nv);
  observer_.Reset(model_.ReducedCoordinates(m_, qpos), model_.U.transpose() * qvel);
}

ControlStep BalanceController::Step(const mjData* measured, bool forwarded) {
  ControlStep step;
  Step(measured, forwarded, &step);
  return step;
}

void BalanceController::Step(const mjData* measured, bool forwarded, ControlStep* out) {
  auto start = std::chrono::steady_clock::now();
  ControlStep& step = *out;
  Eigen::Map<const Eigen::VectorXd> qvel(measured->qvel, m_->nv);
  model_.ReducedCoordinates(m_, measured->qpos, &pose_offset_, &step.y);  // eq. (16)
  step.x_hat = observer_.Correct(step.y);
  step.u_star.noalias() = -lqr_.K * step.x_hat;
  step.mpc_fallback = false;
  if (mpc_) {
    const MpcStep planned = mpc_->Solve(step.x_hat);
    step.u_star = planned.u;
    step.mpc_fallback = planned.fallback;
  }

  // eq. (31), θ̇_ref = θ̈_ref = 0 unless a path set them
  TorqueProblemTerms& terms = terms_;
  PoseDifference(m_, measured->qpos, reference_.data(), &pose_offset_);
  terms.qacc_star = parameters_.kp * pose_offset_ - parameters_.kd * qvel;
  if (reference_qvel_.size() > 0) {
    terms.qacc_star += parameters_.kd * reference_qvel_ + reference_qacc_;
  }
  terms.u_star = step.u_star;

  // the kinematics and dynamics at (θ, θ̇): the measured data's own, or redone on scratch_
  const mjData* at_state = measured;
  if (forwarded) {
    EquationOfMotionFromData(m_, measured, contact_bodies_, &dynamics_);
  } else {
    if (!scratch_) scratch_ = NewData(m_);
    Eigen::Map<const Eigen::VectorXd> qpos(measured->qpos, m_->nq);
    ComputeConstrainedDynamics(m_, scratch_.get(), qpos, qvel, contact_bodies_,
                               DynamicsTerms::kEquationOfMotion, &dynamics_);
    at_state = scratch_.get();
  }
  terms.dynamics = &dynamics_;
  UpdateContactSurfaces(m_, at_state, &surfaces_);
  // the contact points' jacobians from their bodies', the first rows of J_C
  ContactPointJacobian(m_, at_state, surfaces_, contact_bodies_, dynamics_.Jc,
                       &terms.corner_jacobian);
  auto qp_start = std::chrono::steady_clock::now();
  TorqueSolution& solution = solution_;
  optimizer_.Solve(terms, &solution);
  step.qp_us = MicrosecondsSince(qp_start);
  step.status = solution.status;
  step.expected_fz.setConstant(surfaces_.size(), std::nan(""));
  step.expected_cop.setConstant(surfaces_.size(), 2, std::nan(""));
  if (solution.status == QpStatus::kSolved) {
    last_tau_ = solution.tau;
    step.corner_forces = solution.corner_forces;
    int point = 0;
    for (size_t b = 0; b < surfaces_.size(); ++b) {
      double fz = 0;
      Eigen::Vector2d moment = Eigen::Vector2d::Zero();
      for (const Eigen::Vector3d& p : surfaces_[b].points) {
        const double f = solution.corner_forces[3 * point++ + 2];
        fz += f;
        moment += f * p.head<2>();
      }
      step.expected_fz[b] = fz;
      if (fz > 1e-9) step.expected_cop.row(b) = (moment / fz).transpose();
    }
  } else {
    step.corner_forces.resize(0);
    ++failed_solves_;
  }
  step.tau = last_tau_;
  // the observer advances with the input actually applied, u = ÛᵀSᵀ(τ − τ₀) (eq. 18)
  tau_offset_ = step.tau - model_.tau0;
  step.u_applied.noalias() = model_.input_map * tau_offset_;
  observer_.Predict(step.u_applied);
  step.total_us = MicrosecondsSince(start);
}

}  // namespace hbal
