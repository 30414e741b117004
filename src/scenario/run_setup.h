// what a run builds from its scenario before the first step: the robot, a controller per spec
// on its reduced model, and the bodies the scenario names, each checked with an error that
// names the scenario's file and line.
#ifndef HBAL_SCENARIO_RUN_SETUP_H_
#define HBAL_SCENARIO_RUN_SETUP_H_

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "control/balance_controller.h"
#include "control/reference_path.h"
#include "model/floor.h"
#include "model/robot.h"
#include "qp/qp.h"
#include "reduction/reduced_model.h"
#include "scenario/controller_sequence.h"
#include "scenario/scenario.h"

namespace hbal {

struct RunSetup {
  explicit RunSetup(Robot loaded) : robot(std::move(loaded)) {}

  Robot robot;
  bool floor_added = false;                    // the model had none (model/floor.h)
  std::vector<std::string> motors_made;        // servos made motors (actuators: torque)
  int root_body = -1;                          // the free joint's body
  std::vector<ReducedModel> models;            // one per controller, in order
  std::vector<BalanceController> controllers;  // on those models
  std::vector<std::vector<int>> contact_sets;  // each controller's contact bodies
  std::vector<std::vector<std::string>> contact_names;  // the same by name
  // per controller, per contact body: its sole's normal in the body's frame at the nominal
  // pose, where the sole is flat (the body's z axis, exactly, for a sole drawn level in it)
  std::vector<std::vector<Eigen::Vector3d>> sole_up;
  // the model's feet when a controller names no contacts (model/contact_bodies.h), and what
  // found them ("left_foot, right_foot: the lowest body ..."; empty when every one names its)
  std::vector<std::string> found_contacts;
  std::string contacts_found;
  std::set<int> feet;                          // every controller's contact bodies
  std::vector<int> foot_list;                  // the same, in id order
  std::vector<int> push_bodies;                // one per push
  int k_max = 0;                               // the largest order
  Eigen::VectorXd initial_qpos;                // the scenario's initial pose, resolved
  std::vector<Eigen::Vector3d> nominal_coms;   // the com at each controller's nominal pose
  std::optional<ControllerSequence> sequence;
  // per controller, θ_ref of eq. (31) when it is a path (reference_pose: {to, duration});
  // otherwise not moving (a pose held is set on the controller)
  std::vector<ReferencePath> references;
};

// throws Error naming the scenario file and line for names and orders the robot lacks;
// on_robot_loaded is called once the robot is loaded, before the controllers are built
RunSetup BuildRunSetup(const Scenario& scenario,
                       const std::function<void(bool floor_added)>& on_robot_loaded = {});

// the scenario's robot: its mjcf file, or the generated text; errors name the scenario.
// BuildRunSetup's is loaded without textures (LoadOptions)
LoadedRobot LoadScenarioRobot(const Scenario& scenario, const LoadOptions& options = {});

// a torque optimisation backend by name (control/qp_backends.h: the registered ones)
std::unique_ptr<QpSolver> MakeSolver(const std::string& name);

// an error found while running, at a scenario line (0: a node set by --set, with no place)
[[noreturn]] void FailAt(const Scenario& scenario, int line, const std::string& message);

}  // namespace hbal

#endif  // HBAL_SCENARIO_RUN_SETUP_H_
