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
    MjDataPtr nominal = end.setup.robot.MakeData();
    mju_copy(nominal->qpos, result->models.back().qpos0.data(), end.m->nq);
    mj_kinematics(end.m, nominal.get());
    mj_comPos(end.m, nominal.get());
    result->final_com_error = (Eigen::Map<const Eigen::Vector3d>(end.d->subtree_com) -
                               Eigen::Map<const Eigen::Vector3d>(nominal->subtree_com))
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
