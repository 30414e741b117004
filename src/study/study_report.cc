#include "study/study_report.h"

#include <cstdio>
#include <filesystem>

#include "model/util/output_file.h"
#include "render/report_page.h"

namespace hbal {
namespace {

// a point's page: its run's report.html, or for a bisection the latest survived run's, else
// its folder (a point not run yet has none)
std::string PointLink(const std::string& out, const nlohmann::json& folder) {
  if (!folder.is_string()) return "";
  const std::string relative = folder.get<std::string>();
  std::error_code error;
  if (std::filesystem::exists(out + "/" + relative + "/report.html", error)) {
    return relative + "/report.html";
  }
  return std::filesystem::is_directory(out + "/" + relative, error) ? relative + "/" : "";
}

}  // namespace

std::string CellText(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number()) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.6g", value.get<double>());
    return text;
  }
  return value.dump();
}

void WriteStudyReport(const Study& study, const std::vector<std::string>& columns,
                      const nlohmann::json& rows, const std::string& out) {
  ReportTable table;
  table.title = "study " + study.name;
  table.lines.push_back("study file " + study.path + " · " + std::to_string(rows.size()) +
                        " points · results.csv and results.json beside this page");
  std::error_code error;
  if (std::filesystem::exists(out + "/figure.png", error)) table.figures.push_back("figure.png");
  for (const std::string& column : columns) {
    if (column != "folder") table.columns.push_back(column);
  }
  for (const nlohmann::json& row : rows) {
    std::vector<std::string> cells;
    for (const std::string& column : columns) {
      if (column != "folder") cells.push_back(CellText(row.value(column, nlohmann::json())));
    }
    table.cells.push_back(cells);
    table.row_links.push_back(PointLink(out, row.value("folder", nlohmann::json())));
  }
  WriteFileAtomically(out + "/report.html", ReportTablePage(table));
}

}  // namespace hbal
