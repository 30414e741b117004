#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "control/qp_backends.h"
#include "model/error.h"
#include "model/humanoid_design.h"
#include "model/robot_generator.h"
#include "model/utf8.h"
#include "scenario/scenario.h"
#include "scenario/scenario_overrides.h"

namespace hbal {
namespace {

// reads one yaml map, remembering the keys it was asked for so that the rest are errors
class MapReader {
 public:
  MapReader(const YAML::Node& node, const std::string& file, const std::string& what)
      : node_(node), file_(file) {
    if (!node.IsMap()) Fail(node, what + " must be a map of keys");
  }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& message) const {
    // a node set by --set has no place in the file
    const int line = at.Mark().line + 1;
    throw Error(file_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
  }
  int line() const { return node_.Mark().line + 1; }
  [[noreturn]] void FailLine(int line, const std::string& message) const {
    throw Error(file_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
  }
  bool Has(const std::string& key) {
    known_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  YAML::Node Get(const std::string& key) {
    known_.insert(key);
    return node_[key];
  }
  YAML::Node Required(const std::string& key) {
    if (!Has(key)) Fail(node_, "missing key '" + key + "'");
    return node_[key];
  }
  double Number(const YAML::Node& value, const std::string& key) const {
    double number = 0;
    try {
      number = value.as<double>();
    } catch (const YAML::Exception&) {
      Fail(value, "'" + key + "' must be a number");
    }
    if (!std::isfinite(number)) Fail(value, "'" + key + "' must be finite, not " +
                                            value.as<std::string>());
    return number;
  }
  void ReadNumber(const std::string& key, double* out) {
    if (Has(key)) *out = Number(node_[key], key);
  }
  void ReadPositive(const std::string& key, double* out) {
    if (!Has(key)) return;
    *out = Number(node_[key], key);
    if (!(*out > 0)) Fail(node_[key], "'" + key + "' must be positive");
  }
  void ReadNonNegative(const std::string& key, double* out) {
    if (!Has(key)) return;
    *out = Number(node_[key], key);
    if (*out < 0) Fail(node_[key], "'" + key + "' must not be negative");
  }
  void ReadInt(const std::string& key, int* out) {
    if (!Has(key)) return;
    try {
      *out = node_[key].as<int>();
    } catch (const YAML::Exception&) {
      Fail(node_[key], "'" + key + "' must be an integer");
    }
  }
  void ReadBool(const std::string& key, bool* out) {
    if (!Has(key)) return;
    try {
      *out = node_[key].as<bool>();
    } catch (const YAML::Exception&) {
      Fail(node_[key], "'" + key + "' must be true or false");
    }
  }
  void ReadString(const std::string& key, std::string* out) {
    if (!Has(key)) return;
    if (!node_[key].IsScalar()) Fail(node_[key], "'" + key + "' must be a string");
    *out = node_[key].as<std::string>();
  }
  Eigen::Vector3d Vector3(const YAML::Node& value, const std::string& key) const {
    if (!value.IsSequence() || value.size() != 3) Fail(value, "'" + key + "' must be [x, y, z]");
    return Eigen::Vector3d(Number(value[0], key), Number(value[1], key), Number(value[2], key));
  }
  std::vector<std::string> Strings(const YAML::Node& value, const std::string& key) const {
    if (!value.IsSequence()) Fail(value, "'" + key + "' must be a list of names");
    std::vector<std::string> names;
    for (const YAML::Node& item : value) {
      if (!item.IsScalar()) Fail(item, "'" + key + "' must be a list of names");
      names.push_back(item.as<std::string>());
    }
    return names;
  }
  // call last: any key not asked for is an error
  void RejectUnknownKeys() const {
    for (const auto& entry : node_) {
      std::string key = entry.first.as<std::string>();
      if (!known_.count(key)) Fail(entry.first, "unknown key '" + key + "'");
    }
  }

 private:
  YAML::Node node_;
  std::string file_;
  std::set<std::string> known_;
};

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
    const int line = at.Mark().line + 1;
    throw Error(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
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
  if (r.Has("contacts")) spec.contacts = r.Strings(r.Get("contacts"), "contacts");
  if (spec.contacts.empty()) r.Fail(node, "'contacts' must name at least one body");
  r.ReadInt("order", &spec.order);
  if (spec.order < 1) r.Fail(r.Get("order"), "'order' must be at least 1");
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

Expectations ReadExpectations(const YAML::Node& node, const std::string& file) {
  MapReader r(node, file, "'expect'");
  Expectations expect;
  if (r.Has("upright")) {
    bool upright = true;
    r.ReadBool("upright", &upright);
    expect.upright = upright;
  }
  if (r.Has("capture_inside")) {
    bool inside = true;
    r.ReadBool("capture_inside", &inside);
    expect.capture_inside = inside;
  }
  auto optional = [&](const char* key, std::optional<double>* out) {
    double value = 0;
    if (!r.Has(key)) return;
    r.ReadNonNegative(key, &value);
    *out = value;
  };
  optional("q_max", &expect.q_max);
  optional("final_q_max", &expect.final_q_max);
  optional("foot_tilt_max", &expect.foot_tilt_max);
  optional("tilted_time_max", &expect.tilted_time_max);
  optional("fall_time_min", &expect.fall_time_min);
  optional("final_com_error_max", &expect.final_com_error_max);
  optional("final_joint_error_max", &expect.final_joint_error_max);
  optional("fidelity_max", &expect.fidelity_max);
  if (r.Has("switches_min")) {
    int switches = 0;
    r.ReadInt("switches_min", &switches);
    if (switches < 0) r.Fail(r.Get("switches_min"), "'switches_min' must not be negative");
    expect.switches_min = switches;
  }
  if (r.Has("forward_min")) {
    YAML::Node bodies = r.Get("forward_min");
    if (!bodies.IsMap()) r.Fail(bodies, "'forward_min' must map body names to distances");
    for (const auto& entry : bodies) {
      expect.forward_min.push_back(
          {entry.first.as<std::string>(), r.Number(entry.second, "forward_min")});
    }
  }
  if (r.Has("final_support")) {
    expect.final_support = r.Strings(r.Get("final_support"), "final_support");
  }
  r.ReadPositive("tilt_threshold", &expect.tilt_threshold);
  if (r.Has("recovered")) {
    bool recovered = true;
    r.ReadBool("recovered", &recovered);
    expect.recovered = recovered;
  }
  // a map of exactly two positive numbers, {first: a, second: b}
  auto pair = [&](const char* key, const char* first, double* a, const char* second, double* b) {
    MapReader values(r.Get(key), file, std::string("'") + key + "'");
    values.Required(first);
    values.ReadPositive(first, a);
    values.Required(second);
    values.ReadPositive(second, b);
    values.RejectUnknownKeys();
  };
  if (r.Has("q_within")) {
    Expectations::QWithin value;
    pair("q_within", "limit", &value.limit, "until", &value.until);
    expect.q_within = value;
  }
  if (r.Has("com_reached")) {
    Expectations::ComReached value;
    pair("com_reached", "within", &value.within, "by", &value.by);
    expect.com_reached = value;
  }
  if (r.Has("recovery")) {
    MapReader limits(r.Get("recovery"), file, "'recovery'");
    limits.ReadPositive("window", &expect.recovery.window);
    limits.ReadNumber("capture_margin", &expect.recovery.capture_margin);
    limits.ReadPositive("q_max", &expect.recovery.q_max);
    limits.ReadPositive("qdot_max", &expect.recovery.qdot_max);
    limits.RejectUnknownKeys();
  }
  if (r.Has("solver_agreement")) {
    // a tolerance, or false: off
    const YAML::Node value = r.Get("solver_agreement");
    bool on = true;
    if (YAML::convert<bool>::decode(value, on) && !on) {
      expect.solver_agreement.reset();
    } else {
      double tolerance = 0;
      r.ReadPositive("solver_agreement", &tolerance);
      expect.solver_agreement = tolerance;
    }
  }
  r.RejectUnknownKeys();
  return expect;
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
              "'robot' (a file name, {file: ..., floor:, torso:, knees:} or {generate: {...}})");
  r.ReadString("torso", &scenario->roles.torso);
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
  r.ReadPositive("fall_height_fraction", &scenario.fall_height_fraction);
  r.ReadNonNegative("solver_check", &scenario.solver_check);
  if (scenario.fall_height_fraction >= 1) {
    r.Fail(r.Get("fall_height_fraction"), "'fall_height_fraction' must be below 1");
  }
  r.RejectUnknownKeys();
  return scenario;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (!IsValidUtf8(path)) {
    throw Error(path + ": the path is not valid UTF-8 (summary.json holds it)");
  }
  std::error_code error;  // a path over PATH_MAX, say
  if (!std::filesystem::is_regular_file(path, error)) {
    throw Error(path + ": cannot open file" + (error ? ": " + error.message() : ""));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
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
