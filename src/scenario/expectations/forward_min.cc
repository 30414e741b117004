// forward_min: {BODY: m}: each body ends at least this far forward (+x) of where it started.
// measures the feet (every controller's contact bodies) and the bodies named; summary.json's
// forward_motion
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "scenario/expectation.h"

namespace hbal {
namespace {

// the feet, then the bodies named that are not feet
class ForwardRecorder : public Recorder {
 public:
  explicit ForwardRecorder(std::vector<std::string> named) : named_(std::move(named)) {}
  void Start(const RunStart& start, RunResult*) override {
    const RunSetup& setup = start.setup;
    bodies_ = setup.foot_list;
    for (const std::string& name : named_) {
      try {
        const int id = setup.robot.BodyId(name);
        if (!setup.feet.count(id)) bodies_.push_back(id);
      } catch (const Error& e) {
        throw Error(start.scenario.path + ": expect: forward_min: " + e.what());
      }
    }
    for (int body : bodies_) start_x_.push_back(start.d->xpos[3 * body]);
  }
  void End(const RunEnd& end, RunResult* result) override {
    if (!end.final_state) return;
    for (size_t i = 0; i < bodies_.size(); ++i) {
      result->forward_motion.emplace_back(end.setup.robot.BodyName(bodies_[i]),
                                          end.d->xpos[3 * bodies_[i]] - start_x_[i]);
    }
  }

 private:
  std::vector<std::string> named_;
  std::vector<int> bodies_;
  std::vector<double> start_x_;
};

class ForwardMin : public Expectation {
 public:
  void Read(MapReader& expect) override {
    if (!expect.Has("forward_min")) return;
    YAML::Node bodies = expect.Get("forward_min");
    if (!bodies.IsMap()) expect.Fail(bodies, "'forward_min' must map body names to distances");
    for (const auto& entry : bodies) {
      min_.push_back({entry.first.as<std::string>(), expect.Number(entry.second, "forward_min")});
    }
  }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    std::vector<std::string> named;
    for (const auto& entry : min_) named.push_back(entry.first);
    return std::make_unique<ForwardRecorder>(std::move(named));
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    for (const auto& [body, distance] : min_) {
      for (const auto& [name, moved] : result.forward_motion) {
        if (name == body) {
          out->push_back({"forward_min " + body, moved, distance, moved >= distance});
        }
      }
    }
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    (*summary)["forward_motion"] = nlohmann::json::object();
    for (const auto& [body, moved] : result.forward_motion) {
      (*summary)["forward_motion"][body] = moved;
    }
  }

 private:
  std::vector<std::pair<std::string, double>> min_;  // body, m
};

}  // namespace

std::unique_ptr<Expectation> MakeForwardMinExpectation() { return std::make_unique<ForwardMin>(); }

}  // namespace hbal
