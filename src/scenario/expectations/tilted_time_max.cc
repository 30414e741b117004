// tilted_time_max: s, the time some contact sole of the running controller was tilted over
// tilt_threshold (rad) at most this; summary.json's tilted_time and first_tilt_time
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class TiltedTimeRecorder : public Recorder {
 public:
  explicit TiltedTimeRecorder(double threshold) : threshold_(threshold) {}
  void Step(const StepView& s, RunResult* result) override {
    const bool tilted = MaxSoleTilt(s) > threshold_;
    if (tilted) result->tilted_time += s.dt;
    if (tilted && result->first_tilt_time < 0) result->first_tilt_time = s.time;
  }

 private:
  double threshold_;
};

class TiltedTimeMax : public LimitExpectation {
 public:
  TiltedTimeMax() : LimitExpectation("tilted_time_max") {}
  void Read(MapReader& expect) override {
    LimitExpectation::Read(expect);
    expect.ReadPositive("tilt_threshold", &threshold_);
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<TiltedTimeRecorder>(threshold_);
  }
  double Value(const RunResult& result) const override { return result.tilted_time; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["tilted_time"] = result.tilted_time;
    (*summary)["first_tilt_time"] = TimeOrNull(result.first_tilt_time);
  }

 private:
  double threshold_ = kDefaultTiltThreshold;
};

}  // namespace

std::unique_ptr<Expectation> MakeTiltedTimeMaxExpectation() {
  return std::make_unique<TiltedTimeMax>();
}

}  // namespace hbal
