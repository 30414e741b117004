#include "scenario/run_setup.h"

#include <algorithm>

#include "model/actuators.h"
#include "model/contact_bodies.h"
#include "model/equality_constraints.h"
#include "model/floor.h"
#include "model/floor_contact.h"
#include "model/kinematics.h"
#include "model/util/error.h"
#include "model/util/names.h"
#include "qp/qp_backends.h"
#include "scenario/poses.h"

namespace hbal {
LoadedRobot LoadScenarioRobot(const Scenario& scenario, const LoadOptions& options) {
  try {
    LoadedRobot loaded =
        scenario.robot_xml.empty()
            ? LoadRobotWithFloor(scenario.robot, scenario.floor, options)
            : LoadedRobot{
                  Robot::FromXml(scenario.robot_xml, scenario.robot, "robot.xml", options),
                  false, {}};
    CheckEqualityConstraints(loaded.robot.model(), scenario.robot);
    if (scenario.actuators == ActuatorMode::kTorque) {
      loaded.motors_made = ConvertServosToMotors(loaded.robot.mutable_model());
    }
    return loaded;
  } catch (const Error& e) {
    throw Error(scenario.path + ": robot: " + e.what());
  }
}

namespace {

StandOptions StandOf(const Scenario& scenario) {
  StandOptions stand;
  stand.roles = scenario.roles;
  stand.from = scenario.stand_from;
  return stand;
}

// the model's feet at its reference pose qpos0, for the controllers that name no contacts
void FindFeet(RunSetup* setup) {
  std::string how;
  setup->found_contacts = NamedOrFoundContacts(setup->robot, {}, &how);
  setup->contacts_found = JoinNames(setup->found_contacts) + ": " + how;
}

// each contact body's sole normal in its frame: the world's z at the model's nominal pose, where
// its soles are flat; the body's z axis itself when within 1e-12 of it (a sole drawn level
// keeps the tilt's own numbers)
std::vector<Eigen::Vector3d> SoleNormals(Robot& robot, const ReducedModel& model) {
  SetKinematics(robot.model(), robot.data(), model.qpos0);
  std::vector<Eigen::Vector3d> normals;
  for (int body : model.contact_bodies) {
    Eigen::Vector3d up = Eigen::Map<const Eigen::Vector3d>(robot.data()->xmat + 9 * body + 6);
    if ((up - Eigen::Vector3d::UnitZ()).norm() < 1e-12) up = Eigen::Vector3d::UnitZ();
    normals.push_back(up);
  }
  return normals;
}

// the whole robot's com at a pose (on the robot's scratch data)
Eigen::Vector3d NominalCom(Robot& robot, const Eigen::VectorXd& qpos) {
  SetKinematics(robot.model(), robot.data(), qpos);
  return Eigen::Map<const Eigen::Vector3d>(robot.data()->subtree_com);
}

// a controller per spec, each on the model derived at its nominal pose (which may name an
// earlier controller's)
void BuildControllers(const Scenario& scenario, RunSetup* setup) {
  Robot& robot = setup->robot;
  setup->controllers.reserve(scenario.controllers.size());
  std::vector<std::pair<std::string, Eigen::VectorXd>> poses;  // earlier nominal poses
  for (const ControllerSpec& spec : scenario.controllers) {
    try {
      // contacts: left out, the model's feet (model/contact_bodies.h), found once
      if (spec.contacts.empty() && setup->contacts_found.empty()) FindFeet(setup);
      const std::vector<std::string>& contacts =
          spec.contacts.empty() ? setup->found_contacts : spec.contacts;
      setup->contact_names.push_back(contacts);
      DeriveOptions options;
      options.contacts = contacts;
      options.order = spec.order;
      options.method = spec.method == "analytic" ? TermsMethod::kAnalytic : TermsMethod::kSampled;
      options.sampling = spec.sampling;
      Eigen::VectorXd nominal = ResolvePose(robot, spec.nominal_pose, contacts, poses,
                                            StandOf(scenario));
      setup->models.push_back(DeriveReducedModel(robot, nominal, options));
      poses.emplace_back(spec.name, nominal);
      setup->controllers.emplace_back(robot, setup->models.back(), spec.parameters,
                                      MakeSolver(spec.solver));
    } catch (const Error& e) {
      FailAt(scenario, spec.line, "controller '" + spec.name + "': " + e.what());
    }
    setup->nominal_coms.push_back(NominalCom(robot, setup->models.back().qpos0));
    setup->contact_sets.push_back(setup->models.back().contact_bodies);
    setup->sole_up.push_back(SoleNormals(robot, setup->models.back()));
    for (int body : setup->contact_sets.back()) setup->feet.insert(body);
    setup->k_max = std::max(setup->k_max, setup->models.back().k);
  }
  try {
    setup->sequence.emplace(setup->contact_sets, scenario.switching, robot.model()->opt.timestep);
  } catch (const Error& e) {
    FailAt(scenario, scenario.controllers.back().line, e.what());
  }
}

// the pushed bodies (the expectations check the bodies they name: scenario/expectations/)
void ResolveBodies(const Scenario& scenario, RunSetup* setup) {
  const Robot& robot = setup->robot;
  for (const PushSpec& push : scenario.pushes) {
    try {
      setup->push_bodies.push_back(robot.BodyId(push.body));
    } catch (const Error& e) {
      FailAt(scenario, push.line, e.what());
    }
  }
  setup->foot_list.assign(setup->feet.begin(), setup->feet.end());
}

// the initial pose, on which the first controller's contact bodies stand on the floor (a later
// controller's may be in the air until it lands)
void ResolveInitialPose(const Scenario& scenario, RunSetup* setup) {
  try {
    setup->initial_qpos = ResolvePose(setup->robot, scenario.initial_pose,
                                      setup->contact_names[0], {}, StandOf(scenario));
  } catch (const Error& e) {
    FailAt(scenario, std::max(1, scenario.initial_pose.line),
           std::string("initial_pose: ") + e.what());
  }
  try {
    CheckContactsOnFloor(setup->robot.model(), setup->robot.data(), setup->initial_qpos,
                         setup->contact_sets[0]);
  } catch (const Error& e) {
    FailAt(scenario, scenario.controllers[0].line,
           "controller '" + scenario.controllers[0].name + "': at the initial pose: " + e.what());
  }
}

// a pose of reference_pose: `nominal` (controller i's), `initial`, an earlier controller's name,
// a keyframe or a pose generated from any of those
Eigen::VectorXd ReferenceQpos(const Scenario& scenario, RunSetup* setup, size_t i,
                              const PoseRef& pose) {
  const Eigen::VectorXd& nominal = setup->models[i].qpos0;
  if (!pose.generated && pose.keyframe == "nominal") return nominal;
  if (!pose.generated && pose.keyframe == "initial") return setup->initial_qpos;
  std::vector<std::pair<std::string, Eigen::VectorXd>> named = {{"nominal", nominal},
                                                                {"initial", setup->initial_qpos}};
  for (size_t j = 0; j < i; ++j) named.emplace_back(scenario.controllers[j].name,
                                                    setup->models[j].qpos0);
  return ResolvePose(setup->robot, pose, setup->contact_names[i], named, StandOf(scenario));
}

// θ_ref of eq. (31) per controller: the nominal pose unless reference_pose says otherwise; a
// pose held is set on the controller, a path is the run's to follow (simulation.cc)
void ResolveReferences(const Scenario& scenario, RunSetup* setup) {
  const mjModel* m = setup->robot.model();
  setup->references.resize(scenario.controllers.size());
  for (size_t i = 0; i < scenario.controllers.size(); ++i) {
    const ControllerSpec& spec = scenario.controllers[i];
    if (spec.reference_pose.IsNominal()) continue;
    try {
      const ReferencePoseSpec& reference = spec.reference_pose;
      const Eigen::VectorXd to = ReferenceQpos(scenario, setup, i, reference.to);
      const Eigen::VectorXd from = reference.duration > 0
                                       ? ReferenceQpos(scenario, setup, i, reference.from)
                                       : to;
      setup->references[i] = ReferencePath(m, from, to, reference.duration);
      if (reference.duration == 0) setup->controllers[i].set_reference_pose(to);
    } catch (const Error& e) {
      FailAt(scenario, spec.reference_pose.line,
             "controller '" + spec.name + "': reference_pose: " + e.what());
    }
  }
}

}  // namespace

void FailAt(const Scenario& scenario, int line, const std::string& message) {
  throw Error(scenario.path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
}

std::unique_ptr<QpSolver> MakeSolver(const std::string& name) { return MakeQpSolver(name); }

RunSetup BuildRunSetup(const Scenario& scenario,
                       const std::function<void(bool floor_added)>& on_robot_loaded) {
  InstallMujocoHooks();
  // the run's robot is never drawn: pictures come from a copy of their own
  LoadOptions options;
  options.textures = false;
  LoadedRobot loaded = LoadScenarioRobot(scenario, options);
  RunSetup setup(std::move(loaded.robot));
  setup.floor_added = loaded.floor_added;
  setup.motors_made = loaded.motors_made;
  if (on_robot_loaded) on_robot_loaded(setup.floor_added);
  const mjModel* m = setup.robot.model();
  if (m->njnt == 0 || m->jnt_type[0] != mjJNT_FREE) {
    throw Error(scenario.robot + ": the robot needs a free joint as its first joint");
  }
  setup.root_body = m->jnt_bodyid[0];
  BuildControllers(scenario, &setup);
  ResolveBodies(scenario, &setup);
  ResolveInitialPose(scenario, &setup);
  ResolveReferences(scenario, &setup);
  return setup;
}

}  // namespace hbal
