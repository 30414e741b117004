// fidelity_max: the overall normalised rms of q_full − q_reduced of the first controller's
// phase at most this (no comparison made fails). measures every phase: the reduced model
// (eq. 3) under the phase's own lqr and observer, started from the measured state when its
// controller takes over (the run steps it: StepView::q_reduced); summary.json's fidelity and
// fidelity_phases
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

// the full robot's q against the reduced model's, over one controller's phase
class FidelityMeter {
 public:
  FidelityMeter(int controller, int k) : sum_(Eigen::VectorXd::Zero(k)) {
    phase_.controller = controller;
  }
  void Add(double time, const Eigen::VectorXd& q_full, const Eigen::VectorXd& q_reduced) {
    const Eigen::VectorXd difference = q_full - q_reduced;
    sum_ += difference.cwiseAbs2();
    difference_sum_ += difference.squaredNorm();
    reduced_norm_max_ = std::max(reduced_norm_max_, q_reduced.norm());
    if (phase_.steps == 0) phase_.start = time;
    phase_.end = time;
    ++phase_.steps;
  }
  // the normalised numbers undefined when no step was compared, or the reduced model never
  // moved (from rest at its pose, undisturbed: a stand); rms whenever a step was
  PhaseFidelity Result() const {
    PhaseFidelity phase = phase_;
    if (phase.steps > 0) phase.rms = std::sqrt(difference_sum_ / phase.steps);
    if (phase.steps == 0) {
      phase.undefined_reason = "no controlled step";
    } else if (reduced_norm_max_ <= 1e-9) {
      phase.undefined_reason = "the reduced model did not move (at rest at its pose, undisturbed)";
    } else {
      phase.normalised_rms = (sum_ / phase.steps).cwiseSqrt() / reduced_norm_max_;
      phase.overall = std::sqrt(difference_sum_ / phase.steps) / reduced_norm_max_;
    }
    return phase;
  }

 private:
  PhaseFidelity phase_;
  Eigen::VectorXd sum_;
  double difference_sum_ = 0, reduced_norm_max_ = 0;
};

class FidelityRecorder : public Recorder {
 public:
  void Start(const RunStart& start, RunResult*) override {
    meter_.emplace(0, start.setup.models[0].k);
  }
  void Step(const StepView& s, RunResult*) override {
    if (s.controlled) meter_->Add(s.time, s.control.y, s.q_reduced);
  }
  void Switch(const SwitchView& to, RunResult*) override {
    phases_.push_back(meter_->Result());
    meter_.emplace(to.controller, to.model.k);
  }
  // the first phase is the run's headline fidelity
  void End(const RunEnd&, RunResult* result) override {
    phases_.push_back(meter_->Result());
    result->fidelity_phases = phases_;
    result->fidelity_rms = phases_[0].rms;
    if (phases_[0].overall < 0) return;
    result->fidelity = phases_[0].normalised_rms;
    result->fidelity_overall = phases_[0].overall;
  }

 private:
  std::optional<FidelityMeter> meter_;
  std::vector<PhaseFidelity> phases_;
};

class FidelityMax : public Expectation {
 public:
  void Read(MapReader& expect) override { limit_ = ReadOptionalLimit(expect, "fidelity_max"); }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FidelityRecorder>();
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!limit_) return;
    // no comparison made (no controlled step) fails: there is nothing to vouch for
    const double fidelity = result.fidelity_overall;
    out->push_back({"fidelity_max", fidelity, *limit_, fidelity >= 0 && fidelity <= *limit_});
  }
  void Summarise(const Scenario& scenario, const RunResult& result,
                 nlohmann::json* summary) const override {
    nlohmann::json& json = *summary;
    if (result.fidelity.size() > 0) {
      json["fidelity"] = {
          {"normalised_rms", std::vector<double>(result.fidelity.begin(), result.fidelity.end())},
          {"overall", result.fidelity_overall},
          {"rms", result.fidelity_rms},
          {"definition",
           "the first controller's phase: rms over its controlled steps of q_full - q_reduced, "
           "over max_t |q_reduced(t)|; rms: the same not normalised; every phase in "
           "fidelity_phases"}};
    } else if (result.fidelity_rms >= 0) {
      // the reduced model never moved: the robot's own |q| is the whole difference
      json["fidelity"] = {{"normalised_rms", nullptr},
                          {"overall", nullptr},
                          {"rms", result.fidelity_rms},
                          {"undefined_reason", result.fidelity_phases[0].undefined_reason}};
    } else {
      json["fidelity"] = nullptr;  // no controlled step (fidelity_phases says so)
    }
    json["fidelity_phases"] = nlohmann::json::array();
    for (const PhaseFidelity& phase : result.fidelity_phases) {
      nlohmann::json entry = {{"controller", scenario.controllers[phase.controller].name},
                              {"start", RoundedSeconds(phase.start)},
                              {"end", RoundedSeconds(phase.end)},
                              {"steps", phase.steps},
                              {"normalised_rms", nullptr},
                              {"overall", nullptr}};
      if (phase.rms >= 0) entry["rms"] = phase.rms;
      if (phase.overall >= 0) {
        entry["normalised_rms"] =
            std::vector<double>(phase.normalised_rms.begin(), phase.normalised_rms.end());
        entry["overall"] = phase.overall;
      } else {
        entry["undefined_reason"] = phase.undefined_reason;
      }
      json["fidelity_phases"].push_back(entry);
    }
  }

 private:
  std::optional<double> limit_;
};

}  // namespace

std::unique_ptr<Expectation> MakeFidelityMaxExpectation() {
  return std::make_unique<FidelityMax>();
}

}  // namespace hbal
