// com_reached: {within, by}: the com within `within` m of the running controller's nominal com
// by `by` s. measures, while controlled, the closest the com came and when it first came within;
// summary.json's com_error_min and com_reached_time (null: never, or no com_reached)
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class ComErrorRecorder : public Recorder {
 public:
  explicit ComErrorRecorder(std::optional<double> within) : within_(within) {}
  void Start(const RunStart& start, RunResult*) override {
    nominal_coms_ = &start.setup.nominal_coms;
  }
  // d after mj_step2: its kinematics hold subtree_com
  void Step(const StepView& s, RunResult* result) override {
    if (!s.controlled) return;
    const double error =
        (Eigen::Map<const Eigen::Vector3d>(s.d->subtree_com) - (*nominal_coms_)[s.controller])
            .norm();
    if (result->com_error_min < 0 || error < result->com_error_min) result->com_error_min = error;
    if (within_ && error <= *within_ && result->com_reached_time < 0) {
      result->com_reached_time = s.time;
    }
  }

 private:
  std::optional<double> within_;
  const std::vector<Eigen::Vector3d>* nominal_coms_ = nullptr;
};

class ComReached : public Expectation {
 public:
  void Read(MapReader& expect) override {
    given_ = ReadPositivePair(expect, "com_reached", "within", &within_, "by", &by_);
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<ComErrorRecorder>(given_ ? std::optional(within_) : std::nullopt);
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!given_) return;
    const double at = result.com_reached_time;
    out->push_back({"com_reached", at, by_, at >= 0 && at <= by_});
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["com_error_min"] = result.com_error_min;
    (*summary)["com_reached_time"] = TimeOrNull(result.com_reached_time);
  }

 private:
  bool given_ = false;
  double within_ = 0, by_ = 0;
};

}  // namespace

std::unique_ptr<Expectation> MakeComReachedExpectation() { return std::make_unique<ComReached>(); }

}  // namespace hbal
