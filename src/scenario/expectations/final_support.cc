// final_support: [BODY, ...]: each of these contact bodies carries more than
// switching.land_force at the end. measures every foot's vertical force at the last step;
// summary.json's final_fz
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "scenario/expectation.h"

namespace hbal {
namespace {

class FinalForceRecorder : public Recorder {
 public:
  explicit FinalForceRecorder(std::vector<std::string> named) : named_(std::move(named)) {}
  // the bodies named must be contact bodies
  void Start(const RunStart& start, RunResult*) override {
    for (const std::string& body : named_) {
      int id = -1;
      try {
        id = start.setup.robot.BodyId(body);
      } catch (const Error& e) {
        throw Error(start.scenario.path + ": expect: final_support: " + e.what());
      }
      if (!start.setup.feet.count(id)) {
        throw Error(start.scenario.path + ": expect: final_support: '" + body +
                    "' is no controller's contact body");
      }
    }
  }
  void End(const RunEnd& end, RunResult* result) override {
    if (!end.final_state) return;
    const std::vector<int>& feet = end.setup.foot_list;
    for (size_t b = 0; b < feet.size() && b < end.forces.fz.size(); ++b) {
      result->final_fz.emplace_back(end.setup.robot.BodyName(feet[b]), end.forces.fz[b]);
    }
  }

 private:
  std::vector<std::string> named_;
};

class FinalSupport : public Expectation {
 public:
  void Read(MapReader& expect) override {
    if (expect.Has("final_support")) {
      bodies_ = expect.Strings(expect.Get("final_support"), "final_support");
    }
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<FinalForceRecorder>(bodies_);
  }
  void Judge(const Scenario& scenario, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    const double land_force = scenario.switching.land_force;
    for (const std::string& body : bodies_) {
      for (const auto& [name, fz] : result.final_fz) {
        if (name == body) {
          out->push_back({"final_support " + body, fz, land_force, fz > land_force});
        }
      }
    }
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["final_fz"] = nlohmann::json::object();
    for (const auto& [body, fz] : result.final_fz) (*summary)["final_fz"][body] = fz;
  }

 private:
  std::vector<std::string> bodies_;
};

}  // namespace

std::unique_ptr<Expectation> MakeFinalSupportExpectation() {
  return std::make_unique<FinalSupport>();
}

}  // namespace hbal
