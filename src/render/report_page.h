// a run's report.html and a study's: one self-contained page each (its script and style inside
// it, the pictures by relative links), read from the file system with no network.
#ifndef HBAL_RENDER_REPORT_PAGE_H_
#define HBAL_RENDER_REPORT_PAGE_H_

#include <string>
#include <utility>
#include <vector>

namespace hbal {

// in the head of every page: what marks a file as hbal's to replace
inline constexpr const char* kReportGenerator = "<meta name=\"generator\" content=\"hbal\">";

struct ReportRow {
  std::string name;
  double value = 0, limit = 0;
  bool passed = false;
};

// a run's page: what it ran, its verdict, the console summary, its pictures and the series the
// page draws (q, com and capture point, foot forces) under one time cursor with the video
struct RunReport {
  std::string name, scenario, robot, mujoco_version;
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::string yaml;                    // the scenario file's text
  bool passed = false;
  std::vector<ReportRow> expectations;
  std::vector<std::string> console;    // the console summary's lines
  double duration = 0;                 // s, the scenario's
  std::string video, filmstrip;        // relative paths; empty: none
  std::vector<std::string> plots;      // relative paths of the plots
  std::vector<std::pair<std::string, std::string>> links;  // (relative path, what it is)
  // the trajectory's columns and rows, decimated to what a screen shows
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, double>> pushes;  // s: each push's start and end
  std::vector<double> switches;                   // s: each controller switch
};

std::string RunReportPage(const RunReport& report);

// a table of pages (a study's points, hbal check's runs): sortable by any column, each row
// linking its page
struct ReportTable {
  std::string title;
  std::vector<std::string> figures;  // relative paths of its figures
  std::vector<std::string> lines;    // text above the table
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> cells;  // per row; numbers sort as numbers
  std::vector<std::string> row_links;           // per row, relative (empty: none)
};

std::string ReportTablePage(const ReportTable& table);

}  // namespace hbal

#endif  // HBAL_RENDER_REPORT_PAGE_H_
