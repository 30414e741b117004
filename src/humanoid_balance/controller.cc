#include "humanoid_balance/controller.h"

#include <cmath>
#include <string>

#include "control/balance_controller.h"
#include "humanoid_balance/internal.h"
#include "model/actuators.h"
#include "model/robot.h"
#include "qp/qp_backends.h"

namespace humanoid_balance {
namespace {

// a parameter's range, as a scenario's controllers: keys are checked (scenario_loader.cc)
void Require(bool holds, const char* name, const char* range, double value) {
  if (!holds) {
    throw Error(std::string("ControllerParameters.") + name + " must be " + range + ", not " +
                std::to_string(value));
  }
}

hbal::ControlParameters Internal(const ControllerParameters& p) {
  Require(p.q_weight >= 0, "q_weight", ">= 0", p.q_weight);
  Require(p.qdot_weight >= 0, "qdot_weight", ">= 0", p.qdot_weight);
  Require(p.r_weight > 0, "r_weight", "> 0", p.r_weight);
  Require(p.kp >= 0, "kp", ">= 0", p.kp);
  Require(p.kd >= 0, "kd", ">= 0", p.kd);
  Require(p.w_u >= 0, "w_u", ">= 0", p.w_u);
  Require(p.w_a > 0, "w_a", "> 0", p.w_a);
  Require(p.w_tau >= 0, "w_tau", ">= 0", p.w_tau);
  Require(p.w_c > 0, "w_c", "> 0", p.w_c);
  Require(p.friction > 0, "friction", "> 0", p.friction);
  Require(p.torque_limit > 0, "torque_limit", "> 0", p.torque_limit);
  hbal::ControlParameters internal;
  internal.q_weight = p.q_weight;
  internal.qdot_weight = p.qdot_weight;
  internal.r_weight = p.r_weight;
  internal.kp = p.kp;
  internal.kd = p.kd;
  internal.w_u = p.w_u;
  internal.w_a = p.w_a;
  internal.w_tau = p.w_tau;
  internal.w_c = p.w_c;
  internal.friction = p.friction;
  internal.torque_limit = p.torque_limit;
  internal.controller = p.controller;
  return internal;
}

// m is the model the reduced model was derived from, as far as the controller reads it
void RequireSameModel(const mjModel* m, const ReducedModel& model) {
  if (!m) throw Error("Controller: no model (nullptr)");
  if (!model.derived) throw Error("Controller: the reduced model was not made by Derive");
  if (m->nq != model.nq || m->nv != model.nv || m->nu != model.nu) {
    throw Error("Controller: the model has nq " + std::to_string(m->nq) + ", nv " +
                std::to_string(m->nv) + ", nu " + std::to_string(m->nu) +
                "; the reduced model was derived on nq " + std::to_string(model.nq) + ", nv " +
                std::to_string(model.nv) + ", nu " + std::to_string(model.nu));
  }
  if (internal::ModelFingerprint(m) != model.derived->fingerprint) {
    throw Error("Controller: the model's bodies (frames, masses, inertias), geoms (frames, "
                "sizes) or actuators (gears, gains) differ from those of the model the reduced "
                "model was derived on");
  }
}

}  // namespace

struct Controller::Impl {
  Impl(const mjModel* m, const ReducedModel& model, const ControllerParameters& parameters)
      : robot(hbal::Robot::FromModel(m, "mjModel")),
        controller(robot, model.derived->model, Internal(parameters),
                   hbal::MakeQpSolver(parameters.solver)),
        measured(robot.MakeData()) {}

  void Publish() {
    step.tau = control.tau;
    step.x_hat = control.x_hat;
    step.u_star = control.u_star;
    step.solved = control.status != hbal::QpStatus::kFailed;
    step.qp_us = control.qp_us;
    step.total_us = control.total_us;
  }

  hbal::Robot robot;  // a copy of the loop's model: the controller's kinematics
  hbal::BalanceController controller;
  hbal::MjDataPtr measured;  // Torques' state
  hbal::ControlStep control;
  ControllerStep step;
  bool started = false;
};

Controller::Controller(const mjModel* m, const ReducedModel& model,
                       const ControllerParameters& parameters) {
  RequireSameModel(m, model);
  impl_ = internal::Translated([&] { return std::make_unique<Impl>(m, model, parameters); });
}

namespace {
Controller* installed = nullptr;  // mjcb_control's controller
std::string callback_error;
}  // namespace

// a controller that goes away, or whose state moves to another, is no longer the callback's
Controller::~Controller() {
  if (installed == this) InstallControlCallback(nullptr);
}
Controller::Controller(Controller&& other) noexcept : impl_(std::move(other.impl_)) {
  if (installed == &other) InstallControlCallback(nullptr);
}
Controller& Controller::operator=(Controller&& other) noexcept {
  if (installed == &other || installed == this) InstallControlCallback(nullptr);
  impl_ = std::move(other.impl_);
  return *this;
}

void Controller::Reset(const mjData* d) {
  internal::Translated([&] { impl_->controller.Reset(d); });
  impl_->started = true;
}

void Controller::Restart() { impl_->started = false; }

const ControllerStep& Controller::Step(const mjModel* m, mjData* d) {
  if (m->nq != impl_->robot.nq() || m->nv != impl_->robot.nv() || m->nu != impl_->robot.nu()) {
    throw Error("Controller::Step: not the model the controller was made for");
  }
  if (!impl_->started) Reset(d);
  // the kinematics on the controller's own copy of the model: d's stages are not relied on
  internal::Translated([&] { impl_->controller.Step(d, /*forwarded=*/false, &impl_->control); });
  hbal::SetMotorForces(impl_->robot.model(), impl_->control.tau, d);
  impl_->Publish();
  return impl_->step;
}

Eigen::VectorXd Controller::Torques(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
  const mjModel* m = impl_->robot.model();
  if (qpos.size() != m->nq || qvel.size() != m->nv) {
    throw Error("Controller::Torques: qpos has " + std::to_string(qpos.size()) +
                " entries and qvel " + std::to_string(qvel.size()) + "; the model has nq " +
                std::to_string(m->nq) + " and nv " + std::to_string(m->nv));
  }
  if (!qpos.allFinite() || !qvel.allFinite()) {
    throw Error("Controller::Torques: qpos or qvel is not finite");
  }
  mjData* d = impl_->measured.get();
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos;
  Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv) = qvel;
  if (!impl_->started) Reset(d);
  internal::Translated([&] { impl_->controller.Step(d, /*forwarded=*/false, &impl_->control); });
  impl_->Publish();
  return impl_->step.tau;
}

const ControllerStep& Controller::last_step() const { return impl_->step; }

int Controller::failed_solves() const { return impl_->controller.failed_solves(); }

namespace {

// no exception may cross mujoco's c frames: a failed step zeroes the controls and removes the
// callback, its message kept for ControlCallbackError
void ControlCallback(const mjModel* m, mjData* d) {
  if (!installed) return;
  try {
    installed->Step(m, d);
  } catch (const std::exception& e) {
    callback_error = e.what();
    mju_zero(d->ctrl, m->nu);
    InstallControlCallback(nullptr);
  } catch (...) {
    callback_error = "a step failed with an exception that is not a std::exception";
    mju_zero(d->ctrl, m->nu);
    InstallControlCallback(nullptr);
  }
}
}  // namespace

void InstallControlCallback(Controller* controller) {
  installed = controller;
  mjcb_control = controller ? ControlCallback : nullptr;
  if (controller) callback_error.clear();
}

const std::string& ControlCallbackError() { return callback_error; }

}  // namespace humanoid_balance
