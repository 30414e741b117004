// capture_inside: the com's capture point never left the support polygon while controlled
// (false: it did). measures the smallest margin and when ξ first left; summary.json's
// capture_point. the run computes ξ every step (measurements.h, MeasureCapturePoint).
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class CaptureRecorder : public Recorder {
 public:
  void Step(const StepView& s, RunResult* result) override {
    if (!s.controlled) return;
    if (s.step == 0 || s.capture.margin < result->capture_margin_min) {
      result->capture_margin_min = s.capture.margin;
      result->capture_margin_min_time = s.time;
    }
    if (s.capture.margin < 0 && result->capture_outside_time < 0) {
      result->capture_outside_time = s.time;
    }
  }
};

class CaptureInside : public Expectation {
 public:
  void Read(MapReader& expect) override { inside_ = ReadOptionalBool(expect, "capture_inside"); }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<CaptureRecorder>();
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (inside_) {
      out->push_back(AsExpected("capture_inside", result.capture_outside_time < 0, *inside_));
    }
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["capture_point"] = {
        {"omega", result.capture_omega},
        {"min_margin", result.capture_margin_min},
        {"min_margin_time", RoundedSeconds(result.capture_margin_min_time)},
        {"first_outside_time", TimeOrNull(result.capture_outside_time)}};
  }

 private:
  std::optional<bool> inside_;
};

}  // namespace

std::unique_ptr<Expectation> MakeCaptureInsideExpectation() {
  return std::make_unique<CaptureInside>();
}

}  // namespace hbal
