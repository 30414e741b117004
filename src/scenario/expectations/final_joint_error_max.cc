// final_joint_error_max: rad, the largest |θ ⊖ θ_ref| of a hinge at the end (θ_ref: the last
// controller's nominal pose) at most this; summary.json's final_joint_error
#include <nlohmann/json.hpp>

#include "model/tangent.h"
#include "scenario/expectation.h"

namespace hbal {
namespace {

class FinalJointErrorRecorder : public Recorder {
 public:
  void End(const RunEnd& end, RunResult* result) override {
    if (!end.final_state) return;
    const mjModel* m = end.m;
    const Eigen::VectorXd error = PoseDifference(
        m, result->models.back().qpos0, Eigen::Map<const Eigen::VectorXd>(end.d->qpos, m->nq));
    result->final_joint_error = error.tail(m->nv - 6).cwiseAbs().maxCoeff();
  }
};

class FinalJointErrorMax : public LimitExpectation {
 public:
  FinalJointErrorMax() : LimitExpectation("final_joint_error_max") {}
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FinalJointErrorRecorder>();
  }
  double Value(const RunResult& result) const override { return result.final_joint_error; }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["final_joint_error"] = result.final_joint_error;
  }
};

}  // namespace

std::unique_ptr<Expectation> MakeFinalJointErrorMaxExpectation() {
  return std::make_unique<FinalJointErrorMax>();
}

}  // namespace hbal
