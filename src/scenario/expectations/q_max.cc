// q_max: the largest |q| over the run (reduced coordinates of the running controller's model)
// at most this; summary.json's q_max
#include <algorithm>

#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class QMaxRecorder : public Recorder {
 public:
  void Step(const StepView& s, RunResult* result) override {
    result->q_max = std::max(result->q_max, s.control.y.norm());
  }
};

class QMax : public LimitExpectation {
 public:
  QMax() : LimitExpectation("q_max") {}
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<QMaxRecorder>();
  }
  double Value(const RunResult& result) const override { return result.q_max; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["q_max"] = result.q_max;
  }
};

}  // namespace

std::unique_ptr<Expectation> MakeQMaxExpectation() { return std::make_unique<QMax>(); }

}  // namespace hbal
