#include "scenario/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "scenario/expectation.h"
#include "scenario/run_recorders.h"

namespace hbal {
namespace {

nlohmann::json ModelSummary(const ReducedModel& model) {
  nlohmann::json json;
  json["k"] = model.k;
  json["contacts"] = model.contacts;
  json["rank"] = model.rank;
  // J_C's rows at the nominal pose, and the independent ones Φ is made from
  json["constraints"] = {{"rows", model.constraints},
                         {"independent", model.independent_constraints}};
  json["Sigma"] = std::vector<double>(model.Sigma.begin(), model.Sigma.end());
  json["G_relative_difference"] = model.G_relative_difference;
  return json;
}

}  // namespace

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const RunResult& result) {
  std::vector<ExpectationResult> out;
  for (const auto& expectation : scenario.expect.all()) {
    expectation->Judge(scenario, result, &out);
  }
  return out;
}

bool AllPassed(const std::vector<ExpectationResult>& expectations) {
  return std::all_of(expectations.begin(), expectations.end(),
                     [](const ExpectationResult& e) { return e.passed; });
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  auto at = values.begin() + static_cast<long>(q * (values.size() - 1) + 0.5);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

std::string SummaryJson(const Scenario& scenario, const RunResult& result,
                        const std::vector<ExpectationResult>& expectations) {
  nlohmann::json json;
  json["name"] = scenario.name;
  json["scenario"] = scenario.path;
  json["overrides"] = scenario.overrides;
  json["robot"] = scenario.robot;
  json["mujoco_version"] = mj_versionString();  // the library the run used
  if (scenario.robot_design) {
    const HumanoidDesign& d = *scenario.robot_design;
    json["robot_design"] = {{"height", d.height},          {"mass", d.mass},
                            {"foot_length", d.FootLength()}, {"foot_width", d.FootWidth()},
                            {"heel", d.Heel()},              {"stance", d.Stance()},
                            {"knee_bend", d.knee_bend}};
  }
  json["passed"] = AllPassed(expectations);
  json["fell"] = result.fell;
  json["fall_time"] = result.fell ? nlohmann::json(result.fall_time) : nlohmann::json(nullptr);
  json["fall_reason"] = result.fall_reason;
  json["duration"] = scenario.duration;
  // a controller that names no contacts stands on the model's feet, found from its tree
  json["contacts_found"] = nullptr;
  if (!result.contacts_found.empty()) json["contacts_found"] = result.contacts_found;
  json["simulated"] = result.simulated;
  json["expectations"] = nlohmann::json::array();
  for (const ExpectationResult& e : expectations) {
    json["expectations"].push_back(
        {{"name", e.name}, {"value", e.value}, {"limit", e.limit}, {"passed", e.passed}});
  }
  json["models"] = nlohmann::json::array();
  for (const ReducedModel& model : result.models) json["models"].push_back(ModelSummary(model));
  // what the run measured (run_recorders.h) and its expectations (scenario/expectations/)
  for (const auto& measurement : RunMeasurements()) {
    measurement->Summarise(scenario, result, &json);
  }
  for (const auto& expectation : scenario.expect.all()) {
    expectation->Summarise(scenario, result, &json);
  }
  return json.dump(2) + "\n";
}

void WriteSummary(const Scenario& scenario, const RunResult& result,
                  const std::vector<ExpectationResult>& expectations, const std::string& path) {
  WriteFileAtomically(path, SummaryJson(scenario, result, expectations));
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path) : file_(path) {}

void TrajectoryCsvWriter::Header(const std::vector<std::string>& columns) {
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fputs(i ? "," : "", file_.stream());
    std::fputs(columns[i].c_str(), file_.stream());
  }
  std::fputc('\n', file_.stream());
}

void TrajectoryCsvWriter::Row(const std::vector<double>& row) {
  for (size_t i = 0; i < row.size(); ++i) {
    std::fprintf(file_.stream(), i ? ",%.9g" : "%.9g", row[i]);
  }
  std::fputc('\n', file_.stream());
}

void WriteTrajectoryCsv(const Trajectory& trajectory, const std::string& path) {
  TrajectoryCsvWriter writer(path);
  writer.Header(trajectory.columns);
  for (const std::vector<double>& row : trajectory.rows) writer.Row(row);
  writer.Commit();
}

}  // namespace hbal
