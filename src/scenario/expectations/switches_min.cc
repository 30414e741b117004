// switches_min: at least this many controller switches made, in order (paper IV-C-3; the run's
// ControllerSequence makes them); summary.json's switches and phases
#include <nlohmann/json.hpp>

#include "scenario/expectation.h"

namespace hbal {
namespace {

class SwitchesMin : public Expectation {
 public:
  void Read(MapReader& expect) override {
    if (!expect.Has("switches_min")) return;
    int switches = 0;
    expect.ReadInt("switches_min", &switches);
    if (switches < 0) {
      expect.Fail(expect.Get("switches_min"), "'switches_min' must not be negative");
    }
    min_ = switches;
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!min_) return;
    const int made = static_cast<int>(result.switches.size());
    out->push_back(
        {"switches_min", static_cast<double>(made), static_cast<double>(*min_), made >= *min_});
  }
  void Summarise(const Scenario& scenario, const RunResult& result,
                 nlohmann::json* summary) const override {
    nlohmann::json& json = *summary;
    json["switches"] = nlohmann::json::array();
    for (const SwitchEvent& event : result.switches) {
      json["switches"].push_back({{"time", RoundedSeconds(event.time)},
                                  {"from", scenario.controllers[event.from].name},
                                  {"to", scenario.controllers[event.to].name},
                                  {"kind", SwitchKindName(event.kind)}});
    }
    // each controller's time in charge: from its first step to the switch away (or the end)
    json["phases"] = nlohmann::json::array();
    for (size_t i = 0; i < result.models.size(); ++i) {
      nlohmann::json phase = {{"controller", scenario.controllers[i].name},
                              {"contacts", result.models[i].contacts},
                              {"start", nullptr},
                              {"end", nullptr}};
      if (i == 0) phase["start"] = 0.0;
      for (const SwitchEvent& event : result.switches) {
        const double next = RoundedSeconds(event.time + result.timestep);
        if (event.to == static_cast<int>(i)) phase["start"] = next;
        if (event.from == static_cast<int>(i)) phase["end"] = next;
      }
      if (!phase["start"].is_null() && phase["end"].is_null()) {
        phase["end"] = RoundedSeconds(result.simulated);
      }
      json["phases"].push_back(phase);
    }
  }

 private:
  std::optional<int> min_;
};

}  // namespace

std::unique_ptr<Expectation> MakeSwitchesMinExpectation() {
  return std::make_unique<SwitchesMin>();
}

}  // namespace hbal
