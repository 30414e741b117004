// final_q_max: |q| at the end at most this; summary.json's final_q
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class FinalQRecorder : public Recorder {
 public:
  void Step(const StepView& s, RunResult* result) override { result->final_q = s.control.y.norm(); }
};

class FinalQMax : public LimitExpectation {
 public:
  FinalQMax() : LimitExpectation("final_q_max") {}
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FinalQRecorder>();
  }
  double Value(const RunResult& result) const override { return result.final_q; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["final_q"] = result.final_q;
  }
};

}  // namespace

std::unique_ptr<Expectation> MakeFinalQMaxExpectation() { return std::make_unique<FinalQMax>(); }

}  // namespace hbal
