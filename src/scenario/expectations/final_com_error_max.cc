// final_com_error_max: m, the com at the end within this of the com at the last controller's
// nominal pose; summary.json's final_com_error
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class FinalComErrorRecorder : public Recorder {
 public:
  void End(const RunEnd& end, RunResult* result) override {
    if (!end.final_state) return;
    // the setup's com at the last controller's nominal pose
    result->final_com_error =
        (Eigen::Map<const Eigen::Vector3d>(end.d->subtree_com) - end.setup.nominal_coms.back())
            .norm();
  }
};

class FinalComErrorMax : public LimitExpectation {
 public:
  FinalComErrorMax() : LimitExpectation("final_com_error_max") {}
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FinalComErrorRecorder>();
  }
  double Value(const RunResult& result) const override { return result.final_com_error; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["final_com_error"] = result.final_com_error;
  }
};

}  // namespace

std::unique_ptr<Expectation> MakeFinalComErrorMaxExpectation() {
  return std::make_unique<FinalComErrorMax>();
}

}  // namespace hbal
