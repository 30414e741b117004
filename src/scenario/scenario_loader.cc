#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "model/design/humanoid_design.h"
#include "model/design/robot_generator.h"
#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/utf8.h"
#include "qp/qp_backends.h"
#include "scenario/expectation.h"
#include "scenario/map_reader.h"
#include "scenario/scenario.h"
#include "scenario/scenario_overrides.h"

namespace hbal {
namespace {

// a scenario's length: 10 steps of the humanoid's 1 ms at least (a shorter run judges nothing);
// 1e5 s at most, 1e8 steps, some 4 h at the 6.8x real time of a run without pictures (docs/speed.md,
// Speed): a longer one is a typo (1e12 s would take 4000 years)
constexpr double kMinDuration = 0.01, kMaxDuration = 1e5;
// the nodes a scenario may hold, aliases counted each time they are used
constexpr long kMaxNodes = 1000000;
// how deep lists and maps may nest: a scenario needs 5; an alias inside its own anchor
// (`&a [*a]`) is a cycle that would recurse for ever
constexpr int kMaxDepth = 64;

// every map in the tree: its keys are names, none given twice (yaml-cpp would keep both and
// read the first)
void CheckKeys(const YAML::Node& node, const std::string& file, long* budget, int depth = 0) {
  auto fail = [&](const YAML::Node& at, const std::string& message) {
    FailAtNode(file, at, message);
  };
  if (--*budget < 0) {
    fail(node, "more than " + std::to_string(kMaxNodes) + " values (aliases repeated?)");
  }
  if (depth > kMaxDepth) {
    fail(node, "lists and maps nested deeper than " + std::to_string(kMaxDepth) +
                   " (an alias inside its own anchor?)");
  }
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckKeys(item, file, budget, depth + 1);
    return;
  }
  // summary.json holds names and values: json is utf-8
  if (node.IsScalar() && !IsValidUtf8(node.Scalar())) fail(node, "a value is not valid UTF-8");
  if (!node.IsMap()) return;
  std::map<std::string, int> lines;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) fail(entry.first, "a key must be a name, not a list or a map");
    const std::string& key = entry.first.Scalar();
    if (!IsValidUtf8(key)) fail(entry.first, "a key is not valid UTF-8");
    const int line = entry.first.Mark().line + 1;
    const auto [first, fresh] = lines.emplace(key, line);
    if (!fresh) {
      fail(entry.first, "key '" + key + "' given twice" +
                            (first->second > 0 ? " (first at line " +
                                                     std::to_string(first->second) + ")"
                                               : ""));
    }
    CheckKeys(entry.second, file, budget, depth + 1);
  }
}

PoseRef ReadPose(const YAML::Node& node, const std::string& file, const std::string& key) {
  PoseRef pose;
  pose.line = node.Mark().line + 1;
  if (node.IsScalar()) {
    pose.keyframe = node.as<std::string>();
    return pose;
  }
  MapReader r(node, file, "'" + key + "'");
  pose.generated = true;
  r.ReadString("from", &pose.spec.from);
  pose.keyframe = pose.spec.from;
  if (r.Has("com_shift")) pose.spec.com_shift = r.Vector3(r.Get("com_shift"), "com_shift");
  r.ReadNumber("torso_pitch", &pose.spec.torso_pitch);
  r.ReadNumber("knee_bend", &pose.spec.knee_bend);
  if (r.Has("body_shift")) {
    YAML::Node shifts = r.Get("body_shift");
    if (!shifts.IsMap() || shifts.size() == 0) {
      r.Fail(shifts, "'body_shift' must map body names to [x, y, z]");
    }
    for (const auto& entry : shifts) {
      pose.spec.body_shift.push_back(
          {entry.first.as<std::string>(), r.Vector3(entry.second, "body_shift")});
    }
  }
  r.RejectUnknownKeys();
  return pose;
}

// reference_pose: a pose (nominal, initial, a keyframe or a pose spec), or a path
// {from: POSE, to: POSE, duration: T}
ReferencePoseSpec ReadReferencePose(const YAML::Node& node, const std::string& file) {
  ReferencePoseSpec reference;
  reference.line = node.Mark().line + 1;
  if (!node.IsMap() || !node["to"]) {
    reference.to = ReadPose(node, file, "reference_pose");
    return reference;
  }
  MapReader r(node, file, "'reference_pose'");
  if (r.Has("from")) reference.from = ReadPose(r.Get("from"), file, "reference_pose.from");
  reference.to = ReadPose(r.Get("to"), file, "reference_pose.to");
  if (!r.Has("duration")) r.Fail(node, "'reference_pose' with 'to' needs 'duration' (s)");
  r.ReadPositive("duration", &reference.duration);
  r.RejectUnknownKeys();
  return reference;
}

// an lqr weight: one number for every mode, or a list of `order` numbers, one per mode
void ReadWeight(MapReader& r, const std::string& key, bool positive, int order, double* scalar,
                std::vector<double>* per_mode) {
  if (!r.Has(key)) return;
  const YAML::Node node = r.Get(key);
  const std::string rule = positive ? "positive" : "not negative";
  auto check = [&](const YAML::Node& at, double value) {
    if (positive ? !(value > 0) : value < 0) r.Fail(at, "'" + key + "' must be " + rule);
    return value;
  };
  if (!node.IsSequence()) {
    *scalar = check(node, r.Number(node, key));
    per_mode->clear();
    return;
  }
  if (static_cast<int>(node.size()) != order) {
    r.Fail(node, "'" + key + "' lists " + std::to_string(node.size()) +
                     " weights; the controller's order is " + std::to_string(order));
  }
  per_mode->clear();
  for (const YAML::Node& item : node) per_mode->push_back(check(item, r.Number(item, key)));
}

ControlParameters ReadParameters(MapReader& r, int order, ControlParameters p) {
  ReadWeight(r, "q_weight", false, order, &p.q_weight, &p.q_weights);
  ReadWeight(r, "qdot_weight", false, order, &p.qdot_weight, &p.qdot_weights);
  ReadWeight(r, "r_weight", true, order, &p.r_weight, &p.r_weights);
  r.ReadNonNegative("kp", &p.kp);
  r.ReadNonNegative("kd", &p.kd);
  r.ReadNonNegative("w_u", &p.w_u);
  r.ReadPositive("w_a", &p.w_a);
  r.ReadNonNegative("w_tau", &p.w_tau);
  r.ReadPositive("w_c", &p.w_c);
  r.ReadPositive("friction", &p.friction);
  r.ReadPositive("torque_limit", &p.torque_limit);
  if (r.Has("observer_poles")) {
    YAML::Node poles = r.Get("observer_poles");
    if (!poles.IsSequence() || poles.size() != 2) {
      r.Fail(poles, "'observer_poles' must be [s1, s2]");
    }
    for (int i = 0; i < 2; ++i) {
      p.observer_poles[i] = r.Number(poles[i], "observer_poles");
      if (!(p.observer_poles[i] < 0)) r.Fail(poles[i], "'observer_poles' must be negative");
    }
  }
  return p;
}

// controller: mpc's parameters (control_defaults.h MpcParameters, linear_mpc.h)
MpcParameters ReadMpc(const YAML::Node& node, const std::string& file, MpcParameters p) {
  MapReader r(node, file, "'mpc'");
  r.ReadPositive("horizon", &p.horizon);
  r.ReadPositive("dt", &p.dt);
  if (p.horizon < p.dt) r.Fail(node, "'mpc': the horizon must be at least one stage of dt");
  if (p.horizon / p.dt > 10000) r.Fail(node, "'mpc': at most 10000 stages (horizon / dt)");
  r.ReadInt("moves", &p.moves);
  const long stages = std::lround(p.horizon / p.dt);
  if (p.moves < 1 || p.moves > stages) {
    r.Fail(node, "'mpc': 'moves' must be 1.." + std::to_string(stages) + " (horizon / dt)");
  }
  r.ReadNonNegative("cop_margin", &p.cop_margin);
  r.ReadNonNegative("min_normal_force", &p.min_normal_force);
  r.ReadBool("joint_ranges", &p.joint_ranges);
  r.ReadNonNegative("joint_margin", &p.joint_margin);
  r.ReadInt("max_iterations", &p.max_iterations);
  if (p.max_iterations < 1) r.Fail(node, "'mpc': 'max_iterations' must be at least 1");
  r.RejectUnknownKeys();
  return p;
}

ControllerSpec ReadController(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "a controller");
  ControllerSpec spec;
  spec.line = r.line();
  r.ReadString("name", &spec.name);
  if (r.Has("nominal_pose")) {
    spec.nominal_pose = ReadPose(r.Get("nominal_pose"), file, "nominal_pose");
  }
  if (r.Has("reference_pose")) {
    spec.reference_pose = ReadReferencePose(r.Get("reference_pose"), file);
  }
  if (r.Has("contacts")) {
    spec.contacts = r.Strings(r.Get("contacts"), "contacts");
    if (spec.contacts.empty()) r.Fail(r.Get("contacts"), "'contacts' must name at least one body");
  }
  r.ReadInt("order", &spec.order);
  if (spec.order < 1) r.Fail(r.Get("order"), "'order' must be at least 1");
  // its default samples (2k + 2) would be past kMaxSamples; the robot's rank bounds it more
  if (spec.order > kMaxOrder) {
    r.Fail(r.Get("order"), "'order' must be at most " + std::to_string(kMaxOrder) + ", not " +
                               std::to_string(spec.order));
  }
  r.ReadString("method", &spec.method);
  if (spec.method != "sampled" && spec.method != "analytic") {
    r.Fail(r.Get("method"), "'method' must be sampled or analytic");
  }
  r.ReadString("solver", &spec.solver);
  if (!IsQpBackend(spec.solver)) {
    r.Fail(r.Get("solver"), "'solver' must be " + QpBackendList());
  }
  spec.sampling.samples = DefaultSamples(spec.order);
  r.ReadInt("samples", &spec.sampling.samples);
  if (spec.sampling.samples > kMaxSamples) {
    r.Fail(r.Get("samples"), "'samples' must be at most " + std::to_string(kMaxSamples));
  }
  r.ReadPositive("magnitude", &spec.sampling.magnitude);
  if (r.Has("seed")) {
    int seed = 0;
    r.ReadInt("seed", &seed);
    if (seed < 0) r.Fail(r.Get("seed"), "'seed' must not be negative");
    spec.sampling.seed = static_cast<uint64_t>(seed);
  }
  spec.parameters = ReadParameters(r, spec.order, spec.parameters);
  r.ReadString("controller", &spec.parameters.controller);
  if (spec.parameters.controller != "lqr" && spec.parameters.controller != "mpc") {
    r.Fail(r.Get("controller"), "'controller' must be lqr or mpc");
  }
  if (r.Has("mpc")) {
    if (spec.parameters.controller != "mpc") r.Fail(r.Get("mpc"), "'mpc' needs controller: mpc");
    spec.parameters.mpc = ReadMpc(r.Get("mpc"), file, spec.parameters.mpc);
  }
  r.RejectUnknownKeys();
  return spec;
}

PushSpec ReadPush(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "a push");
  PushSpec push;
  push.line = r.line();
  YAML::Node body = r.Required("body");
  if (!body.IsScalar()) r.Fail(body, "'body' must be a body name");
  push.body = body.as<std::string>();
  push.start = r.Number(r.Required("start"), "start");
  push.end = r.Number(r.Required("end"), "end");
  if (push.start < 0) r.Fail(r.Get("start"), "'start' must not be negative");
  if (!(push.end > push.start)) r.Fail(r.Get("end"), "the push must end after it starts");
  // force: [x, y, z]; or horizontal, magnitude (N) or impulse (N s) at direction (degrees from
  // +x towards +y: 0 pushes forward, from the back)
  const int given = r.Has("force") + r.Has("magnitude") + r.Has("impulse");
  if (given != 1) r.Fail(node, "a push needs exactly one of 'force', 'magnitude', 'impulse'");
  if (r.Has("force")) {
    push.force = r.Vector3(r.Get("force"), "force");
    if (r.Has("direction")) r.Fail(r.Get("direction"), "'direction' goes with magnitude or impulse");
  } else {
    double direction = 0;
    r.ReadNumber("direction", &direction);
    const bool by_impulse = r.Has("impulse");
    const char* key = by_impulse ? "impulse" : "magnitude";
    double size = r.Number(r.Get(key), key);
    if (size < 0) r.Fail(r.Get(key), "'" + std::string(key) + "' must not be negative");
    if (by_impulse) size /= push.end - push.start;
    const double radians = direction * M_PI / 180;
    push.force = size * Eigen::Vector3d(std::cos(radians), std::sin(radians), 0);
  }
  if (r.Has("point")) {
    push.at_point = true;
    push.point = r.Vector3(r.Get("point"), "point");
  }
  r.RejectUnknownKeys();
  return push;
}

// every registered expectation reads its keys (scenario/expectation.h); the rest are unknown
Expectations ReadExpectations(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "'expect'");
  std::vector<std::shared_ptr<const Expectation>> all;
  for (ExpectationFactory make : ExpectationRegistry()) {
    std::unique_ptr<Expectation> expectation = make();
    expectation->Read(r);
    all.push_back(std::move(expectation));
  }
  r.RejectUnknownKeys();
  return Expectations(std::move(all));
}

SwitchingSpec ReadSwitching(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "'switching'");
  SwitchingSpec spec;
  spec.line = r.line();
  r.ReadNonNegative("lift_force", &spec.lift_force);
  r.ReadNonNegative("land_force", &spec.land_force);
  r.ReadInt("frames", &spec.frames);
  if (spec.frames < 1) r.Fail(r.Get("frames"), "'frames' must be at least 1");
  r.ReadPositive("joint_error", &spec.joint_error);
  r.ReadNonNegative("ramp_lift_below", &spec.ramp_lift_below);
  r.ReadNonNegative("ramp_land_above", &spec.ramp_land_above);
  r.ReadPositive("ramp_time", &spec.ramp_time);
  r.ReadPositive("ramp_max", &spec.ramp_max);
  if (spec.ramp_max < 1) r.Fail(r.Get("ramp_max"), "'ramp_max' must be at least 1");
  r.RejectUnknownKeys();
  return spec;
}

RenderSpec ReadRender(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "'render'");
  RenderSpec render;
  r.ReadPositive("snapshot_every", &render.snapshot_every);
  r.ReadInt("width", &render.width);
  r.ReadInt("height", &render.height);
  if (render.width < 16 || render.height < 16 || render.width > 4096 || render.height > 4096) {
    r.Fail(node, "'width' and 'height' must be within 16..4096");
  }
  r.ReadBool("video", &render.video);
  // the video's h.264 (yuv420p) halves both sides
  if (render.video) {
    for (const char* key : {"width", "height"}) {
      const int size = std::string(key) == "width" ? render.width : render.height;
      if (size % 2 != 0) {
        r.Fail(r.Has(key) ? r.Get(key) : node,
               "'" + std::string(key) + "' must be even for the video (video: true), not " +
                   std::to_string(size));
      }
    }
  }
  r.ReadInt("fps", &render.fps);
  if (render.fps != 30 && render.fps != 60) r.Fail(r.Get("fps"), "'fps' must be 30 or 60");
  r.ReadString("camera", &render.camera);
  if (r.Has("camera")) {
    render.camera_line = r.Get("camera").Mark().line + 1;
    if (render.camera.empty()) r.Fail(r.Get("camera"), "'camera' must name a camera");
  }
  r.RejectUnknownKeys();
  return render;
}

std::string Seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", seconds);
  return text;
}

// robot: an mjcf file (relative to the scenario's folder), or {generate: {KEY: VALUE}}, the
// project's humanoid for a design (model/humanoid_design.h), built here once
// a robot file's path, resolved against the scenario's folder
std::string RobotPath(const std::string& file, const std::string& path) {
  std::filesystem::path robot_path(file);
  if (robot_path.is_relative()) robot_path = std::filesystem::path(path).parent_path() / robot_path;
  return robot_path.lexically_normal().string();
}

void ReadRobot(const YAML::Node& robot, const std::string& path, Scenario* scenario) {
  if (robot.IsScalar()) {
    scenario->robot = RobotPath(robot.as<std::string>(), path);
    return;
  }
  MapReader r(robot, path,
              "'robot' (a file name, {file: ..., floor:, torso:, knees:, stand_from:} or "
              "{generate: {...}})");
  r.ReadString("torso", &scenario->roles.torso);
  r.ReadString("stand_from", &scenario->stand_from);
  if (r.Has("knees")) scenario->roles.knees = r.Strings(r.Get("knees"), "knees");
  if (r.Has("floor")) {
    const YAML::Node floor = r.Get("floor");
    const std::string mode = floor.IsScalar() ? floor.as<std::string>() : "";
    if (mode != "auto" && mode != "none") r.Fail(floor, "'floor' must be auto or none");
    scenario->floor = mode == "auto" ? FloorMode::kAuto : FloorMode::kNone;
  }
  if (r.Has("file")) {
    if (r.Has("generate")) r.Fail(robot, "'robot' takes 'file' or 'generate', not both");
    const YAML::Node file = r.Get("file");
    if (!file.IsScalar() || file.as<std::string>().empty()) r.Fail(file, "'file' must be a path");
    r.RejectUnknownKeys();
    scenario->robot = RobotPath(file.as<std::string>(), path);
    return;
  }
  if (!r.Has("generate")) r.Fail(robot, "'robot' needs 'file' or 'generate'");
  YAML::Node generate = r.Get("generate");
  r.RejectUnknownKeys();
  HumanoidDesign design;
  if (!generate.IsNull()) {
    MapReader g(generate, path, "'generate'");
    for (const DesignParameter& parameter : DesignParameters()) {
      if (g.Has(parameter.key)) {
        SetDesignParameter(&design, parameter.key,
                           g.Number(g.Get(parameter.key), parameter.key));
      }
    }
    g.RejectUnknownKeys();
  }
  try {
    scenario->robot_xml = GenerateHumanoid(design, "  generated for " + path + "\n  design: " +
                                                        DescribeDesign(design)).xml;
  } catch (const Error& e) {
    r.Fail(generate, e.what());
  }
  scenario->robot_design = design;
  scenario->robot = "generated robot (" + DescribeDesign(design) + ")";
}

// the scenario in root, read and checked
Scenario ReadScenario(const YAML::Node& root, const std::string& path) {
  MapReader r(root, path, "a scenario");
  Scenario scenario;
  scenario.path = path;
  YAML::Node name = r.Required("name");
  if (!name.IsScalar() || name.as<std::string>().empty()) r.Fail(name, "'name' must be a name");
  scenario.name = name.as<std::string>();
  for (char c : scenario.name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') {
      r.Fail(name, "'name' may hold only letters, digits, '_' and '-'");
    }
  }
  ReadRobot(r.Required("robot"), path, &scenario);
  scenario.duration = r.Number(r.Required("duration"), "duration");
  if (!(scenario.duration >= kMinDuration)) {
    r.Fail(r.Get("duration"), "'duration' must be at least 0.01 s (10 steps of 1 ms), not " +
                                  r.Get("duration").as<std::string>());
  }
  if (scenario.duration > kMaxDuration) {
    r.Fail(r.Get("duration"), "'duration' must be at most 1e5 s, not " +
                                  r.Get("duration").as<std::string>());
  }
  if (r.Has("initial_pose")) {
    scenario.initial_pose = ReadPose(r.Get("initial_pose"), path, "initial_pose");
  }
  YAML::Node controllers = r.Required("controllers");
  if (!controllers.IsSequence() || controllers.size() == 0) {
    r.Fail(controllers, "'controllers' must be a list of at least one controller");
  }
  std::set<std::string> names;
  for (const YAML::Node& node : controllers) {
    scenario.controllers.push_back(ReadController(node, path));
    if (!names.insert(scenario.controllers.back().name).second) {
      r.Fail(node, "two controllers are named '" + scenario.controllers.back().name + "'");
    }
  }
  if (r.Has("pushes")) {
    YAML::Node pushes = r.Get("pushes");
    if (!pushes.IsSequence()) r.Fail(pushes, "'pushes' must be a list");
    for (const YAML::Node& node : pushes) scenario.pushes.push_back(ReadPush(node, path));
    for (const PushSpec& push : scenario.pushes) {
      if (push.start >= scenario.duration) {
        r.FailLine(push.line, "the push starts at " + Seconds(push.start) +
                                  " s, when the run has ended (duration " +
                                  Seconds(scenario.duration) + " s)");
      }
    }
  }
  if (r.Has("switching")) scenario.switching = ReadSwitching(r.Get("switching"), path);
  if (r.Has("expect")) scenario.expect = ReadExpectations(r.Get("expect"), path);
  if (r.Has("render")) scenario.render = ReadRender(r.Get("render"), path);
  if (r.Has("actuators")) {
    const YAML::Node actuators = r.Get("actuators");
    const std::string mode = actuators.IsScalar() ? actuators.as<std::string>() : "";
    if (mode != "model" && mode != "torque") {
      r.Fail(actuators, "'actuators' must be model (as the model has them) or torque (its "
                        "position and velocity servos made motors)");
    }
    scenario.actuators = mode == "torque" ? ActuatorMode::kTorque : ActuatorMode::kModel;
  }
  r.ReadPositive("fall_height_fraction", &scenario.fall_height_fraction);
  r.ReadNonNegative("solver_check", &scenario.solver_check);
  if (scenario.fall_height_fraction >= 1) {
    r.Fail(r.Get("fall_height_fraction"), "'fall_height_fraction' must be below 1");
  }
  r.RejectUnknownKeys();
  for (const auto& expectation : scenario.expect.all()) expectation->Check(scenario);
  return scenario;
}

}  // namespace

Expectations ParseExpectations(const std::string& yaml) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error("expect: " + e.msg);
  }
  return ReadExpectations(node, "expect");
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (!IsValidUtf8(path)) {
    throw Error(path + ": the path is not valid UTF-8 (summary.json holds it)");
  }
  const std::string text = ReadInputFile(path);  // a regular file: never a wait on a FIFO
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's depth guard says "bad file", with the place it gave up
    const bool deep = e.msg == YAML::ErrorMsg::BAD_FILE && !e.mark.is_null();
    throw Error(path + (e.mark.is_null() ? "" : ":" + std::to_string(e.mark.line + 1)) + ": " +
                (deep ? "lists and maps nested too deeply" : e.msg));
  }
  long budget = kMaxNodes;
  CheckKeys(root, path, &budget);
  if (overrides.empty()) return ReadScenario(root, path);
  std::string given;
  for (const std::string& assignment : overrides) {
    try {
      ApplyOverride(root, assignment);
    } catch (const Error& e) {
      throw Error(path + ": " + e.what());
    }
    given += (given.empty() ? "" : ", ") + assignment;
  }
  // a line number may point into the override's value: the message says which were given
  try {
    Scenario scenario = ReadScenario(root, path);
    scenario.overrides = overrides;
    return scenario;
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " (with --set " + given + ")");
  }
}

}  // namespace hbal
