#include "humanoid_balance/reduced_model.h"

#include "humanoid_balance/internal.h"
#include "model/actuators.h"
#include "model/contact_bodies.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/pose/named_pose.h"
#include "model/robot.h"
#include "scenario/scenario.h"

namespace humanoid_balance {
namespace {

// the public copy of a derivation
ReducedModel Published(hbal::ReducedModel derived, const mjModel* m) {
  ReducedModel model;
  model.k = derived.k;
  model.nq = m->nq;
  model.nv = m->nv;
  model.nu = m->nu;
  model.contacts = derived.contacts;
  model.constraints = derived.constraints;
  model.independent_constraints = derived.independent_constraints;
  model.rank = derived.rank;
  model.qpos0 = derived.qpos0;
  model.tau0 = derived.tau0;
  model.Phi = derived.Phi;
  model.singular_values = derived.singular_values;
  model.Sigma = derived.Sigma;
  model.U = derived.U;
  model.G = derived.G;
  model.C = derived.C;
  model.A = derived.A;
  model.B = derived.B;
  model.input_map = derived.input_map;
  model.derived = std::make_shared<internal::DerivedModel>(
      internal::DerivedModel{std::move(derived), internal::ModelFingerprint(m)});
  return model;
}

// hbal derive's steps on a loaded robot: the contacts (found when none are named), the pose
// with the soles on the floor, the model
ReducedModel DeriveOn(hbal::Robot& robot, const DeriveRequest& request) {
  hbal::CheckEqualityConstraints(robot.model(), robot.path());
  hbal::DeriveOptions options;
  std::string how;
  options.contacts = hbal::NamedOrFoundContacts(robot, request.contacts, &how);
  options.order = request.order;
  options.sampling.samples = hbal::DefaultSamples(request.order);
  hbal::PoseOptions pose;
  pose.pose = request.pose;
  Eigen::VectorXd qpos0 = request.qpos;
  if (qpos0.size() == 0) qpos0 = hbal::ResolvePoseOptions(robot, pose, options.contacts);
  hbal::CheckPoseContacts(robot, qpos0, robot.BodyIds(options.contacts), pose);
  return Published(hbal::DeriveReducedModel(robot, qpos0, options), robot.model());
}

}  // namespace

ReducedModel Derive(const mjModel* m, const DeriveRequest& request) {
  return internal::Translated([&] {
    hbal::Robot robot = hbal::Robot::FromModel(m, "mjModel");
    return DeriveOn(robot, request);
  });
}

ReducedModel Derive(const std::string& mjcf_path, const DeriveRequest& request) {
  return internal::Translated([&] {
    hbal::LoadedRobot loaded = hbal::LoadRobotWithFloor(mjcf_path, hbal::FloorMode::kAuto);
    return DeriveOn(loaded.robot, request);
  });
}

MjModelPtr LoadModel(const std::string& mjcf_path) {
  return internal::Translated([&] {
    hbal::LoadedRobot loaded = hbal::LoadRobotWithFloor(mjcf_path, hbal::FloorMode::kAuto);
    return MjModelPtr(mj_copyModel(nullptr, loaded.robot.model()));
  });
}

std::vector<std::string> MakeMotors(mjModel* m) {
  return internal::Translated([&] { return hbal::ConvertServosToMotors(m); });
}

}  // namespace humanoid_balance
