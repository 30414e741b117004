#include "study/check_runs.h"

#include <cstdio>
#include <filesystem>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/output_file.h"
#include "render/report_page.h"

namespace hbal {
namespace {

// an index.html is replaced only when hbal wrote it (its generator line in the head)
void RequireOurs(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, error))) return;
  const std::string refuse = ": exists and hbal did not write it: give another --out-root";
  std::string text;
  try {
    text = ReadInputFile(path);  // a regular file only, never a wait on a fifo
  } catch (const Error& e) {
    throw Error(path + refuse + " (" + e.what() + ")");
  }
  if (std::filesystem::is_symlink(path, error) ||
      text.substr(0, 1024).find(kReportGenerator) == std::string::npos) {
    throw Error(path + refuse);
  }
}

std::string Cell(const char* format, double value) {
  char text[40];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

}  // namespace

std::vector<RunOutcome> RunCheck(const CheckRequest& request) {
  const std::string index = request.out_root + "/index.html";
  RequireOurs(index);
  std::vector<RunOutcome> outcomes;
  for (const std::string& file : request.scenarios) {
    RunRequest run;
    run.scenario = file;
    run.overrides = request.overrides;
    run.render = request.render;
    run.plots = false;
    run.progress = false;
    run.out_root = request.out_root;
    outcomes.push_back(RunScenarioFile(run));
  }
  ReportTable table;
  table.title = "hbal check";
  table.lines.push_back(std::to_string(outcomes.size()) + " runs into " + request.out_root);
  table.columns = {"scenario", "result", "fell", "q_max", "final_q", "tilt", "failed",
                   "realtime"};
  for (const RunOutcome& o : outcomes) {
    const RunResult& r = o.result;
    table.cells.push_back({o.name, o.passed ? "passed" : "FAILED", r.fell ? "yes" : "no",
                           Cell("%.4g", r.q_max), Cell("%.4g", r.final_q),
                           Cell("%.4f", r.foot_tilt_max), std::to_string(r.failed_solves),
                           Cell("%.3f", r.timing.wall_seconds > 0
                                            ? r.simulated / r.timing.wall_seconds
                                            : 0.0)});
    table.row_links.push_back(
        std::filesystem::path(o.out + "/report.html").lexically_relative(request.out_root)
            .generic_string());
  }
  RequireOurs(index);  // again: the runs took a while
  WriteFileAtomically(index, ReportTablePage(table));
  return outcomes;
}

}  // namespace hbal
