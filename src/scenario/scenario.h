// a scenario: the robot, its controllers, the pushes, what must happen, and what to render.
// read from yaml (see README, "Scenario format"); every default is here.
#ifndef HBAL_SCENARIO_SCENARIO_H_
#define HBAL_SCENARIO_SCENARIO_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/control_defaults.h"
#include "reduction/sampled_terms.h"

namespace hbal {

struct ControllerSpec {
  std::string name = "balance";
  std::string nominal_pose = "upright";  // keyframe, or "default"
  std::vector<std::string> contacts = {"left_foot", "right_foot"};
  int order = 5;                           // k
  std::string method = "sampled";          // how Ĝ, Ĉ are computed
  std::string solver = "ipopt";            // torque optimisation backend
  SamplingOptions sampling;
  ControlParameters parameters;
  int line = 0;  // where it stands in the file, for errors found later
};

struct PushSpec {
  std::string body;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world frame
  double start = 0, end = 0;                        // s
  bool at_point = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // body frame, m; else the body's com
  int line = 0;
};

struct Expectations {
  std::optional<bool> upright;          // never fell (false: must fall)
  std::optional<double> q_max;          // max over the run of |q|, reduced coordinates
  std::optional<double> final_q_max;    // |q| at the end
  std::optional<double> foot_tilt_max;  // largest tilt of a contact body's sole, rad
  std::optional<double> tilted_time_max;  // time with a sole tilted over tilt_threshold, s
  std::optional<double> fall_time_min;  // s: a fall, if any, comes no earlier than this
  double tilt_threshold = 0.02;         // rad: a sole tilted more than this is off the floor
};

struct RenderSpec {
  double snapshot_every = 0.2;  // s
  int width = 640, height = 480;
  bool video = true;
  int fps = 30;
  std::string camera = "side";
};

struct Scenario {
  std::string path;  // the yaml file
  std::string name;
  std::string robot;  // mjcf path, resolved against the scenario's folder
  double duration = 3.0;
  std::string initial_pose = "upright";
  std::vector<ControllerSpec> controllers;
  std::vector<PushSpec> pushes;
  Expectations expect;
  RenderSpec render;
  double fall_height_fraction = 0.7;  // fell: pelvis below this fraction of its start height
};

// throws Error "FILE:LINE: message" for a broken file, an unknown key, a wrong type or an
// impossible value; names, poses and k are checked against the robot when it is run
Scenario LoadScenario(const std::string& path);

}  // namespace hbal

#endif  // HBAL_SCENARIO_SCENARIO_H_
