#include "study/run_report.h"

#include <cmath>
#include <filesystem>
#include <regex>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/output_file.h"
#include "render/report_page.h"
#include "study/outcome_lines.h"

namespace hbal {
namespace {

// the scenario file's text, or a line saying why it cannot be shown (a generated robot's run
// still has its scenario file: the page never fails for it)
std::string ScenarioText(const std::string& path) {
  try {
    return ReadInputFile(path);
  } catch (const Error& e) {
    return std::string("(") + e.what() + ")";
  }
}

// a path of the run's folder relative to it
std::string Relative(const std::string& path, const std::string& folder) {
  return std::filesystem::path(path).lexically_relative(folder).generic_string();
}

}  // namespace

void ReportSeries::Columns(const std::vector<std::string>& columns) {
  static const std::regex drawn("time|q[0-9]+|com_x|com_y|xi_x|xi_y|fz_.*");
  for (size_t i = 0; i < columns.size(); ++i) {
    if (!std::regex_match(columns[i], drawn)) continue;
    kept_.push_back(static_cast<int>(i));
    columns_.push_back(columns[i]);
  }
}

void ReportSeries::Row(const std::vector<double>& full) {
  if (full.empty() || kept_.empty()) return;
  std::vector<double> row;
  row.reserve(kept_.size());
  for (int i : kept_) row.push_back(i < static_cast<int>(full.size()) ? full[i] : NAN);
  const bool spaced = rows_.empty() || row[0] >= anchor_ + spacing_;
  if (provisional_) {
    rows_.back() = row;
  } else {
    rows_.push_back(row);
  }
  provisional_ = !spaced;
  if (spaced) anchor_ = row[0];
}

void WriteRunReport(const Scenario& scenario, const RunOutcome& outcome,
                    const ReportSeries& series, const std::vector<std::string>& plots,
                    bool trajectory, const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  RunReport report;
  report.name = scenario.name;
  report.scenario = scenario.path;
  report.robot = scenario.robot;
  report.mujoco_version = mj_versionString();
  report.overrides = scenario.overrides;
  report.yaml = ScenarioText(scenario.path);
  report.passed = outcome.passed;
  for (const ExpectationResult& e : outcome.expectations) {
    report.expectations.push_back({e.name, e.value, e.limit, e.passed});
  }
  report.console = OutcomeLines(outcome);
  report.duration = scenario.duration;
  const RecorderOutput& recorded = outcome.recorded;
  if (!recorded.video.empty()) report.video = Relative(recorded.video, folder);
  if (!recorded.filmstrip.empty()) report.filmstrip = Relative(recorded.filmstrip, folder);
  report.plots = plots;
  report.links.push_back({"summary.json", "the verdict and every measurement"});
  if (trajectory) report.links.push_back({"trajectory.csv", "every step's state"});
  if (!recorded.snapshots.empty()) report.links.push_back({"snapshots/", "the frames"});
  report.columns = series.columns();
  report.rows = series.rows();
  for (const PushSpec& push : scenario.pushes) report.pushes.emplace_back(push.start, push.end);
  for (const SwitchEvent& event : outcome.result.switches) report.switches.push_back(event.time);
  WriteFileAtomically(path, RunReportPage(report));
}

}  // namespace hbal
