// recovered: never fell, and over the last recovery.window s of the run controlled throughout,
// |q| and |q̇| under recovery's limits and every contact sole within tilt_threshold, and at the
// end the capture point inside the support polygon by recovery.capture_margin (false: not so).
// measures that end window; summary.json's end_window. hbal limit's "survived" is the same
// predicate (report.h, Recovered)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "scenario/expectation.h"
#include "scenario/report.h"

namespace hbal {
namespace {

// the defaults: measured on robot A's nine standing scenarios (docs/results.md, "Checks that
// see a broken controller"): at most |q| 0.020 and |q̇| 0.037 over the last 0.5 s, capture
// margin at least 0.081 m at the end; a run 0.15 s before its fall has |q| > 0.5
struct Limits {
  double window = 0.5;           // s
  double capture_margin = 0.01;  // m
  double q_max = 0.05;           // |q| over the window
  double qdot_max = 0.1;         // |q̇| over the window, 1/s
  double tilt_threshold = kDefaultTiltThreshold;
};

// the last window of the run: |q|, |q̇|, the soles' tilt and the capture point's margin
class EndWindowRecorder : public Recorder {
 public:
  explicit EndWindowRecorder(double window) : window_(window) {}
  void Start(const RunStart& start, RunResult* result) override {
    steps_ = start.steps;
    // the last steps, at least one
    window_steps_ = std::clamp(std::lround(window_ / start.dt), 1L, std::max(1L, steps_));
    result->end_window.window = window_steps_ * start.dt;
  }
  void Step(const StepView& s, RunResult* result) override {
    if (s.step < steps_ - window_steps_) return;
    const bool first = s.step == steps_ - window_steps_;
    EndWindow* window = &result->end_window;
    const double tilt = MaxSoleTilt(s);
    const double qdot =
        (s.model.U.transpose() * Eigen::Map<const Eigen::VectorXd>(s.d->qvel, s.m->nv)).norm();
    const double q = s.control.y.norm();
    window->q_max = first ? q : std::max(window->q_max, q);
    window->qdot_max = first ? qdot : std::max(window->qdot_max, qdot);
    window->tilt_max = first ? tilt : std::max(window->tilt_max, tilt);
    window->controlled = (first || window->controlled) && s.controlled;
    window->capture_margin = s.capture.margin;
  }

 private:
  double window_;
  long steps_ = 0, window_steps_ = 1;
};

class RecoveredExpectation : public Expectation {
 public:
  void Read(MapReader& expect) override {
    expect.ReadPositive("tilt_threshold", &limits_.tilt_threshold);
    recovered_ = ReadOptionalBool(expect, "recovered");
    if (expect.Has("recovery")) {
      MapReader limits(expect.Get("recovery"), expect.file(), "'recovery'");
      limits.ReadPositive("window", &limits_.window);
      if (limits.Has("window")) {
        const int line = limits.Get("window").Mark().line + 1;  // 0: set by --set
        window_at_ = expect.file() + (line > 0 ? ":" + std::to_string(line) : "");
      }
      limits.ReadNumber("capture_margin", &limits_.capture_margin);
      limits.ReadPositive("q_max", &limits_.q_max);
      limits.ReadPositive("qdot_max", &limits_.qdot_max);
      limits.RejectUnknownKeys();
    }
  }
  // a window given longer than the run was clamped to it, silently (issue 34); the default
  // 0.5 s still is, for a shorter run
  void Check(const Scenario& scenario) const override {
    if (!window_at_.empty() && limits_.window > scenario.duration) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    ": 'recovery.window' of %g s is longer than the run (duration %g s)",
                    limits_.window, scenario.duration);
      throw Error(window_at_ + text);
    }
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<EndWindowRecorder>(limits_.window);
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (recovered_) out->push_back(AsExpected("recovered", Holds(result), *recovered_));
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    const EndWindow& end = result.end_window;
    (*summary)["end_window"] = {{"seconds", RoundedSeconds(end.window)},
                                {"controlled", end.controlled},
                                {"q_max", end.q_max},
                                {"qdot_max", end.qdot_max},
                                {"tilt_max", end.tilt_max},
                                {"capture_margin", end.capture_margin},
                                {"recovered", Holds(result)}};
  }

  bool Holds(const RunResult& result) const {
    const EndWindow& end = result.end_window;
    return !result.fell && end.controlled && end.capture_margin >= limits_.capture_margin &&
           end.tilt_max <= limits_.tilt_threshold && end.q_max <= limits_.q_max &&
           end.qdot_max <= limits_.qdot_max;
  }

 private:
  std::optional<bool> recovered_;
  Limits limits_;
  std::string window_at_;  // FILE:LINE of a recovery.window given
};

}  // namespace

std::unique_ptr<Expectation> MakeRecoveredExpectation() {
  return std::make_unique<RecoveredExpectation>();
}

bool Recovered(const Expectations& expect, const RunResult& result) {
  for (const auto& e : expect.all()) {
    if (auto* recovered = dynamic_cast<const RecoveredExpectation*>(e.get())) {
      return recovered->Holds(result);
    }
  }
  return RecoveredExpectation().Holds(result);  // not registered: the defaults
}

}  // namespace hbal
