// the public api (src/humanoid_balance) against the stages it wraps: the same model, the
// paper's defaults, the errors as the library's.
#include "humanoid_balance/humanoid_balance.h"

#include <string>

#include <gtest/gtest.h>

#include "control/control_defaults.h"

namespace {

namespace hb = humanoid_balance;
const std::string kRobotA = std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid.xml";

// the public defaults are a copy of hbal's (control/control_defaults.h): equal, exactly
TEST(ControllerParameters, DefaultsAreThePapers) {
  const hb::ControllerParameters p;
  const hbal::ControlParameters internal;
  EXPECT_EQ(p.q_weight, internal.q_weight);
  EXPECT_EQ(p.qdot_weight, internal.qdot_weight);
  EXPECT_EQ(p.r_weight, internal.r_weight);
  EXPECT_EQ(p.kp, internal.kp);
  EXPECT_EQ(p.kd, internal.kd);
  EXPECT_EQ(p.w_u, internal.w_u);
  EXPECT_EQ(p.w_a, internal.w_a);
  EXPECT_EQ(p.w_tau, internal.w_tau);
  EXPECT_EQ(p.w_c, internal.w_c);
  EXPECT_EQ(p.friction, internal.friction);
  EXPECT_EQ(p.torque_limit, internal.torque_limit);
  EXPECT_EQ(p.controller, internal.controller);
}

// from the file or from its compiled mjModel: the same derivation, to the bit
TEST(Derive, FromAModelEqualsFromItsFile) {
  hb::MjModelPtr m = hb::LoadModel(kRobotA);
  const hb::ReducedModel from_model = hb::Derive(m.get());
  const hb::ReducedModel from_file = hb::Derive(kRobotA);
  EXPECT_EQ(from_model.k, 5);
  EXPECT_EQ(from_model.contacts, from_file.contacts);
  EXPECT_EQ(from_model.qpos0, from_file.qpos0);
  EXPECT_EQ(from_model.U, from_file.U);
  EXPECT_EQ(from_model.A, from_file.A);
  EXPECT_EQ(from_model.tau0, from_file.tau0);
  ASSERT_EQ(from_model.Phi.rows(), m->nv);
  // Φ₀ Û = Û Σ̂ (eq. 11), to round-off of |Φ₀| (1e-9: the eigensolver's, far above 1e-16)
  const Eigen::MatrixXd residual =
      from_model.Phi * from_model.U - from_model.U * from_model.Sigma.asDiagonal();
  EXPECT_LT(residual.norm(), 1e-9 * from_model.Phi.norm());
}

TEST(Derive, ErrorsAreTheLibrarysWithTheLine) {
  try {
    hb::Derive(std::string(HBAL_SOURCE_DIR) + "/mjcf/no_such_robot.xml");
    FAIL() << "derived a missing file";
  } catch (const hb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_robot.xml"), std::string::npos) << e.what();
  }
  hb::DeriveRequest request;
  request.contacts = {"left_foot", "no_such_foot"};
  try {
    hb::Derive(kRobotA, request);
    FAIL() << "derived on a missing body";
  } catch (const hb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_foot"), std::string::npos) << e.what();
  }
}

TEST(Controller, RefusesAnotherModelAndBadParameters) {
  const hb::ReducedModel model = hb::Derive(kRobotA);
  // another robot of robot A's very sizes (the paper-class one: the same tree, other segments),
  // and robot A with one body 1 g heavier: both refused, by name of what differs
  hb::MjModelPtr other = hb::LoadModel(std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid_paper.xml");
  ASSERT_EQ(other->nv, model.nv);
  ASSERT_EQ(other->nu, model.nu);
  EXPECT_THROW(hb::Controller(other.get(), model), hb::Error);
  hb::MjModelPtr m = hb::LoadModel(kRobotA);
  m->body_mass[2] += 1e-3;
  try {
    hb::Controller controller(m.get(), model);
    FAIL() << "made a controller on a robot 1 g heavier";
  } catch (const hb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("masses"), std::string::npos) << e.what();
  }
  m->body_mass[2] -= 1e-3;
  EXPECT_NO_THROW(hb::Controller(m.get(), model));
  hb::ControllerParameters bad;
  bad.kp = -1;
  try {
    hb::Controller controller(m.get(), model, bad);
    FAIL() << "made a controller with kp -1";
  } catch (const hb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("kp"), std::string::npos) << e.what();
  }
  bad = {};
  bad.solver = "simplex";
  EXPECT_THROW(hb::Controller(m.get(), model, bad), hb::Error);
}

// in mujoco's control callback: a step at the nominal pose writes ctrl = τ / gear, and τ holds
// the pose (the base's acceleration is that of a robot at rest: under 0.05 m/s², where a robot
// left without torques falls at g)
TEST(Controller, AsTheControlCallbackHoldsTheNominalPose) {
  hb::MjModelPtr m = hb::LoadModel(kRobotA);
  const hb::ReducedModel model = hb::Derive(m.get());
  hb::Controller controller(m.get(), model);
  mjData* d = mj_makeData(m.get());
  mju_copy(d->qpos, model.qpos0.data(), m->nq);
  hb::InstallControlCallback(&controller);
  mj_forward(m.get(), d);
  hb::InstallControlCallback(nullptr);
  EXPECT_TRUE(hb::ControlCallbackError().empty());
  ASSERT_TRUE(controller.last_step().solved);
  for (int i = 0; i < m->nu; ++i) {
    EXPECT_EQ(d->ctrl[i], controller.last_step().tau[i] / m->actuator_gainprm[mjNGAIN * i]);
  }
  EXPECT_LT(Eigen::Map<Eigen::Vector3d>(d->qacc).norm(), 0.05);
  mju_zero(d->ctrl, m->nu);
  mj_forward(m.get(), d);
  EXPECT_GT(Eigen::Map<Eigen::Vector3d>(d->qacc).norm(), 1.0);  // unheld, the pose does not hold
  mj_deleteData(d);
}

// an installed controller that goes away takes the callback with it: no step on freed memory
TEST(Controller, DestroyedWhileInstalledRemovesTheCallback) {
  hb::MjModelPtr m = hb::LoadModel(kRobotA);
  const hb::ReducedModel model = hb::Derive(m.get());
  {
    hb::Controller controller(m.get(), model);
    hb::InstallControlCallback(&controller);
    EXPECT_NE(mjcb_control, nullptr);
  }
  EXPECT_EQ(mjcb_control, nullptr);
  hb::Controller first(m.get(), model);
  hb::InstallControlCallback(&first);
  hb::Controller second = std::move(first);
  EXPECT_EQ(mjcb_control, nullptr);
}

// a call of the api leaves mujoco's globals as the caller had them
TEST(Api, GivesTheCallersMujocoHandlersBack) {
  static auto warning = [](const char*) {};
  mju_user_warning = +warning;
  mjcb_control = +[](const mjModel*, mjData*) {};
  const mjfGeneric control = mjcb_control;
  hb::MjModelPtr m = hb::LoadModel(kRobotA);
  hb::Derive(m.get());
  EXPECT_EQ(mju_user_warning, +warning);
  EXPECT_EQ(mju_user_error, nullptr);
  EXPECT_EQ(mjcb_control, control);
  mjcb_control = nullptr;
  mju_user_warning = nullptr;
}

}  // namespace
