// upright: never fell (false: must fall). judged whether asked or not: a scenario that does
// not say expects the robot upright. the fall itself is the run's (fell, fall_time).
#include "scenario/expectation.h"

namespace hbal {
namespace {

class Upright : public Expectation {
 public:
  void Read(MapReader& expect) override { upright_ = ReadOptionalBool(expect, "upright"); }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    out->push_back(AsExpected("upright", !result.fell, upright_.value_or(true)));
  }

 private:
  std::optional<bool> upright_;
};

}  // namespace

std::unique_ptr<Expectation> MakeUprightExpectation() { return std::make_unique<Upright>(); }

}  // namespace hbal
