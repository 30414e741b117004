// one input of each fuzz target, shared by the libFuzzer targets (tests/fuzz/*_fuzz.cc) and
// by the gtest that replays the corpora and regressions in the normal build
// (tests/scenario/fuzz_regressions_test.cc). a run either returns or throws hbal::Error; any
// other exception escapes to the caller.
#ifndef HBAL_TESTS_FUZZ_FUZZ_INPUTS_H_
#define HBAL_TESTS_FUZZ_FUZZ_INPUTS_H_

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "model/robot.h"
#include "model/util/error.h"
#include "reduction/model_io.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal::fuzz {

// the loader resolves robot: against the file's folder; the fuzz build links
// fuzz_work/mjcf to the repository's mjcf/, so a temporary in fuzz_work/scenarios sees
// ../mjcf/humanoid.xml (the loader does not open it; a later check might)
class TemporaryFile {
 public:
  TemporaryFile(const std::string& folder, const std::string& stem, const std::string& suffix,
                std::string_view bytes)
      : path_(folder + "/" + stem + "_" + std::to_string(getpid()) + suffix) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "fuzz: cannot write %s\n", path_.c_str());
      std::abort();
    }
  }
  ~TemporaryFile() { std::remove(path_.c_str()); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// a scenario with every section, two controllers and a push: the base of an override input
// that gives none of its own
inline const char kOverrideBase[] = R"(name: fuzz_base
robot: ../mjcf/humanoid.xml
duration: 2.0
initial_pose: upright
controllers:
  - name: stand
    nominal_pose: {from: upright, com_shift: [0, 0.02, 0]}
    contacts: [left_foot, right_foot]
    order: 2
    q_weight: [1, 2]
    observer_poles: [-20, -30]
  - name: lean
    nominal_pose: upright
    contacts: [left_foot]
    order: 5
    method: analytic
    solver: ipopt
pushes:
  - {body: chest, force: [200, 0, 0], start: 0.1, end: 0.2, point: [0, 0, 0.1]}
switching: {lift_force: 30, frames: 10, ramp_max: 100}
expect:
  upright: true
  fall_time_min: 1.0
  forward_min: {left_foot: 0.1}
  final_support: [left_foot]
render: {snapshot_every: 0.2, width: 64, height: 48, video: false, fps: 30, camera: side}
)";

// an override input: KEY=VALUE lines, then an empty line, then the base yaml; without an
// empty line (or with nothing after it) every line is an override of kOverrideBase
struct OverrideInput {
  std::vector<std::string> overrides;
  std::string base;
};

inline OverrideInput SplitOverrideInput(std::string_view bytes) {
  OverrideInput input;
  size_t blank = bytes.find("\n\n");
  std::string_view lines = bytes.substr(0, blank);
  if (blank != std::string_view::npos) input.base = std::string(bytes.substr(blank + 2));
  if (input.base.empty()) input.base = kOverrideBase;
  while (!lines.empty()) {
    size_t end = lines.find('\n');
    input.overrides.emplace_back(lines.substr(0, end));
    lines = end == std::string_view::npos ? std::string_view() : lines.substr(end + 1);
  }
  return input;
}

// what a scenario that loads must satisfy (scenario.h, README "Scenario format"); a broken
// one is a finding too, as a crash
inline void CheckLoaded(const Scenario& s) {
  bool ok = s.duration > 0 && std::isfinite(s.duration) && !s.controllers.empty() &&
            !s.name.empty() && s.render.width >= 16 && s.render.width <= 4096 &&
            s.render.height >= 16 && s.render.height <= 4096 &&
            s.fall_height_fraction > 0 && s.fall_height_fraction < 1 && s.solver_check >= 0;
  // (contacts may be left out: the model's feet are found, issue 33)
  for (const ControllerSpec& c : s.controllers) ok = ok && c.order >= 1;
  for (const PushSpec& p : s.pushes) {
    ok = ok && p.start >= 0 && p.end > p.start && std::isfinite(p.end) && p.force.allFinite();
  }
  if (!ok) {
    std::fprintf(stderr, "fuzz: %s loaded but breaks the loader's own rules\n", s.path.c_str());
    std::abort();
  }
}

// what one input did: loaded, or threw hbal::Error with this message
struct Outcome {
  bool loaded = false;
  std::string error;
};

inline Outcome RunScenarioLoader(std::string_view bytes, const std::string& folder) {
  TemporaryFile file(folder, "scenario", ".yaml", bytes);
  try {
    CheckLoaded(LoadScenario(file.path()));
    return {true, ""};
  } catch (const Error& e) {
    return {false, e.what()};
  }
}

inline Outcome RunScenarioOverrides(std::string_view bytes, const std::string& folder) {
  OverrideInput input = SplitOverrideInput(bytes);
  TemporaryFile file(folder, "overrides", ".yaml", input.base);
  try {
    CheckLoaded(LoadScenario(file.path(), input.overrides));
    return {true, ""};
  } catch (const Error& e) {
    return {false, e.what()};
  }
}

inline Outcome RunModelIo(std::string_view bytes, const std::string& folder) {
  TemporaryFile file(folder, "model", ".json", bytes);
  try {
    LoadReducedModel(file.path());
    return {true, ""};
  } catch (const Error& e) {
    return {false, e.what()};
  }
}

// an mjcf text loaded, a controller made for it (order 2 on its bodies named *foot, at its
// first keyframe) and 10 steps run under it, as `hbal run` does. skipped (not loaded, no error)
// when the model is one no run takes that long to step: a timestep outside [0.1, 10] ms, over
// 100 dof, or no body named *foot
inline Outcome RunMjcfStep(std::string_view bytes, const std::string& folder) {
  TemporaryFile file(folder, "robot", ".xml", bytes);
  try {
    Robot robot = Robot::Load(file.path(), LoadOptions{false});
    const mjModel* m = robot.model();
    if (!(m->opt.timestep >= 1e-4 && m->opt.timestep <= 1e-2) || m->nv > 100) return {};
    Scenario scenario;
    scenario.path = file.path();
    scenario.name = "fuzz_mjcf";
    scenario.robot = file.path();
    scenario.duration = 10 * m->opt.timestep;
    scenario.solver_check = 0;  // the other backend's timing: not this target's
    ControllerSpec controller;
    controller.order = 2;
    controller.sampling.samples = DefaultSamples(2);
    controller.contacts.clear();
    for (const std::string& name : robot.BodyNames()) {
      if (name.size() >= 4 && name.compare(name.size() - 4, 4, "foot") == 0) {
        controller.contacts.push_back(name);
      }
    }
    if (controller.contacts.empty()) return {};
    const std::vector<std::string> keys = robot.KeyframeNames();
    controller.nominal_pose.keyframe = keys.empty() ? "default" : keys[0];
    scenario.initial_pose = controller.nominal_pose;
    scenario.controllers = {controller};
    RunCallbacks callbacks;
    callbacks.keep_trajectory = false;
    const RunResult result = RunScenario(scenario, callbacks);
    if (!(std::abs(result.timestep - m->opt.timestep) == 0)) {
      std::fprintf(stderr, "fuzz: the run's timestep is not the model's\n");
      std::abort();
    }
    return {true, ""};
  } catch (const Error& e) {
    return {false, e.what()};
  }
}

}  // namespace hbal::fuzz

#endif  // HBAL_TESTS_FUZZ_FUZZ_INPUTS_H_
