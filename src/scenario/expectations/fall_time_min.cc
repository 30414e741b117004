// fall_time_min: s, a fall, if any, comes no earlier than this (no fall: the whole duration)
#include "scenario/expectation.h"

namespace hbal {
namespace {

class FallTimeMin : public Expectation {
 public:
  void Read(MapReader& expect) override { min_ = ReadOptionalLimit(expect, "fall_time_min"); }
  void Judge(const Scenario& scenario, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!min_) return;
    const double fall_time = result.fell ? result.fall_time : scenario.duration;
    out->push_back({"fall_time_min", fall_time, *min_, fall_time >= *min_});
  }

 private:
  std::optional<double> min_;
};

}  // namespace

std::unique_ptr<Expectation> MakeFallTimeMinExpectation() {
  return std::make_unique<FallTimeMin>();
}

}  // namespace hbal
