// the expectation seam: an expectation defined here, outside src/, and registered by one line
// is read from a scenario's expect:, measures the run, is judged after the built-in ones and
// writes its summary.json field (docs/code_map.md, "An expectation").
#include <algorithm>
#include <any>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "scenario/expectation.h"
#include "scenario/report.h"
#include "scenario/simulation.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

// pelvis_height_min: m, the root body never lower than this; summary.json's pelvis_height_min
class PelvisHeightRecorder : public Recorder {
 public:
  void Start(const RunStart& start, RunResult*) override { root_ = start.setup.root_body; }
  void Step(const StepView& s, RunResult*) override {
    lowest_ = std::min(lowest_, s.d->xpos[3 * root_ + 2]);
  }
  void End(const RunEnd&, RunResult* result) override {
    result->measured["pelvis_height_min"] = lowest_;
  }

 private:
  int root_ = 0;
  double lowest_ = std::numeric_limits<double>::infinity();
};

class PelvisHeightMin : public Expectation {
 public:
  void Read(MapReader& expect) override { min_ = ReadOptionalLimit(expect, "pelvis_height_min"); }
  std::unique_ptr<Recorder> MakeRecorder() const override {
    return std::make_unique<PelvisHeightRecorder>();
  }
  void Judge(const Scenario&, const RunResult& result,
             std::vector<ExpectationResult>* out) const override {
    if (!min_) return;
    const double lowest = std::any_cast<double>(result.measured.at("pelvis_height_min"));
    out->push_back({"pelvis_height_min", lowest, *min_, lowest >= *min_});
  }
  void Summarise(const Scenario&, const RunResult& result, nlohmann::json* summary) const override {
    auto it = result.measured.find("pelvis_height_min");
    if (it != result.measured.end())
      (*summary)["pelvis_height_min"] = std::any_cast<double>(it->second);
  }

 private:
  std::optional<double> min_;
};

std::unique_ptr<Expectation> MakePelvisHeightMin() { return std::make_unique<PelvisHeightMin>(); }

// the one registration line
const bool kRegistered = (RegisterExpectation(&MakePelvisHeightMin), true);

std::string Write(const testing::ScopedTempDir& folder, const std::string& name,
                  const std::string& expect) {
  return folder.Write(name + ".yaml", "name: " + name + "\nrobot: " + testing::HumanoidPath() +
                                          "\nduration: 0.2\ncontrollers:\n  - {order: 2}\n" +
                                          expect);
}

TEST(ExpectationRegistryTest, AnExpectationFromOutsideIsReadMeasuredJudgedAndSummarised) {
  ASSERT_TRUE(kRegistered);
  const testing::ScopedTempDir folder("expectation_registry");
  const Scenario scenario =
      LoadScenario(Write(folder, "pelvis", "expect:\n  q_max: 0.5\n  pelvis_height_min: 0.5\n"));
  const RunResult result = RunScenario(scenario);
  const std::vector<ExpectationResult> verdicts = EvaluateExpectations(scenario, result);
  // after every built-in one: upright, q_max, (solver_agreement), then this
  ASSERT_GE(verdicts.size(), 3u);
  EXPECT_EQ(verdicts.front().name, "upright");
  const ExpectationResult& mine = verdicts.back();
  EXPECT_EQ(mine.name, "pelvis_height_min");
  EXPECT_EQ(mine.limit, 0.5);
  // standing 0.2 s: the pelvis stays near its start (robot A's is about 0.9 m up)
  EXPECT_GT(mine.value, 0.5);
  EXPECT_TRUE(mine.passed);
  const std::string path = folder.path() + "/summary.json";
  WriteSummary(scenario, result, verdicts, path);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(path));
  EXPECT_EQ(summary["pelvis_height_min"].get<double>(), mine.value);
  EXPECT_EQ(summary["expectations"].back()["name"], "pelvis_height_min");
  EXPECT_TRUE(summary["passed"].get<bool>());
}

TEST(ExpectationRegistryTest, ItsBadValueIsOneLineAtItsPlace) {
  ASSERT_TRUE(kRegistered);
  const testing::ScopedTempDir folder("expectation_registry");
  const std::string file = Write(folder, "bad", "expect:\n  pelvis_height_min: -1\n");
  try {
    LoadScenario(file);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), file + ":7: 'pelvis_height_min' must not be negative");
  }
  // a key no expectation reads stays an error
  const std::string unknown = Write(folder, "unknown", "expect:\n  pelvis_height_max: 1\n");
  try {
    LoadScenario(unknown);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), unknown + ":7: unknown key 'pelvis_height_max'");
  }
}

}  // namespace
}  // namespace hbal
