// q_within: {limit, until}: |q| ≤ limit at every t < until, what a working controller achieves
// before a fall it cannot prevent. measures when |q| first exceeded the limit; summary.json's
// q_exceed_time (null: never, or no q_within)
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class QExceedRecorder : public Recorder {
 public:
  explicit QExceedRecorder(double limit) : limit_(limit) {}
  void Step(const StepView& s, RunResult* result) override {
    if (s.control.y.norm() > limit_ && result->q_exceed_time < 0) result->q_exceed_time = s.time;
  }

 private:
  double limit_;
};

class QWithin : public Expectation {
 public:
  void Read(MapReader& expect) override {
    given_ = ReadPositivePair(expect, "q_within", "limit", &limit_, "until", &until_);
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return given_ ? std::make_unique<QExceedRecorder>(limit_) : nullptr;
  }
  void Judge(const Scenario& scenario, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!given_) return;
    // no exceedance counts as the whole duration
    const double held = result.q_exceed_time >= 0 ? result.q_exceed_time : scenario.duration;
    out->push_back({"q_within", held, until_, held >= until_});
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["q_exceed_time"] = TimeOrNull(result.q_exceed_time);
  }

 private:
  bool given_ = false;
  double limit_ = 0, until_ = 0;
};

}  // namespace

std::unique_ptr<Expectation> MakeQWithinExpectation() { return std::make_unique<QWithin>(); }

}  // namespace hbal
