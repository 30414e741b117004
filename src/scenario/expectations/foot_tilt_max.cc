// foot_tilt_max: rad, the largest tilt of the running controller's contact soles over the run
// at most this; summary.json's foot_tilt_max
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class FootTiltRecorder : public Recorder {
 public:
  void Step(const StepView& s, RunResult* result) override {
    result->foot_tilt_max = std::max(result->foot_tilt_max, MaxSoleTilt(s));
  }
};

class FootTiltMax : public LimitExpectation {
 public:
  FootTiltMax() : LimitExpectation("foot_tilt_max") {}
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FootTiltRecorder>();
  }
  double Value(const RunResult& result) const override { return result.foot_tilt_max; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["foot_tilt_max"] = result.foot_tilt_max;
  }
};

}  // namespace

std::unique_ptr<Expectation> MakeFootTiltMaxExpectation() {
  return std::make_unique<FootTiltMax>();
}

}  // namespace hbal
