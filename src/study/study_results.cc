#include "study/study_results.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/subprocess.h"
#include "render/tools_dir.h"
#include "study/study_points.h"
#include "study/study_report.h"

namespace hbal {
namespace {

// a csv field: quoted when it holds a comma, a quote or a line break
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string CsvValue(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

std::vector<std::string> Columns(const Study& study, const StudyPoint& first) {
  std::vector<std::string> columns = {"point"};
  for (const auto& label : first.labels) columns.push_back(label.first);
  if (study.bisect) {
    columns.insert(columns.end(), {"limit", "limit_fails", "limit_note"});
  } else {
    columns.push_back("passed");
    columns.insert(columns.end(), study.record.begin(), study.record.end());
  }
  columns.insert(columns.end(), {"folder", "error"});
  return columns;
}

// one row: the labels, then the record's values by column
nlohmann::json Row(const Study& study, const StudyPoint& point, const nlohmann::json& record) {
  nlohmann::json row = {{"point", point.index}};
  for (const auto& [name, value] : point.labels) row[name] = value;
  if (record.is_null()) return row;
  if (study.bisect) {
    for (const char* key : {"limit", "limit_fails", "limit_note"}) {
      row[key] = record.value(key, nlohmann::json(nullptr));
    }
  } else {
    row["passed"] = record.value("passed", nlohmann::json(nullptr));
    for (const std::string& path : study.record) {
      row[path] = record.contains("values") ? record["values"].value(path, nlohmann::json())
                                            : nlohmann::json(nullptr);
    }
  }
  row["folder"] = record["folder"];
  row["error"] = record["error"];
  return row;
}

nlohmann::json FigureJson(const StudyFigure& f) {
  return {{"type", f.type},   {"x", f.x},          {"y", f.y},
          {"angle", f.angle}, {"series", f.series}, {"value", f.value},
          {"label", f.label}, {"scale", f.scale},
          {"mark", f.mark ? nlohmann::json(*f.mark) : nlohmann::json(nullptr)},
          {"title", f.title}};
}

void DrawFigure(const std::string& out) {
  std::string reason;
  try {
    SubprocessOptions options;
    options.stdout_file = out + "/plot.log";
    options.stderr_file = out + "/plot.log";
    const ExitStatus status =
        Subprocess(PythonCommand("plot_study.py", {out + "/results.json", out + "/figure.png"}),
                   options)
            .Wait();
    if (!status.ok()) reason = "tools/plot_study.py " + status.Describe();
  } catch (const Error& e) {
    reason = e.what();
  }
  if (!reason.empty()) {
    std::fprintf(stderr, "hbal: warning: the study's figure failed (%s), see %s/plot.log\n",
                 reason.c_str(), out.c_str());
  }
}

}  // namespace

StudyCollection CollectStudy(const Study& study, const std::vector<StudyPoint>& points,
                             const std::string& out, bool figure) {
  StudyCollection collection;
  const std::vector<std::string> columns = Columns(study, points.front());
  nlohmann::json rows = nlohmann::json::array();
  std::string csv;
  for (size_t c = 0; c < columns.size(); ++c) csv += (c ? "," : "") + CsvField(columns[c]);
  csv += "\n";
  for (const StudyPoint& point : points) {
    const nlohmann::json record = ReadPointRecord(point, out);
    if (record.is_null()) {
      collection.missing.push_back(point.index);
    } else if (!record["error"].is_null()) {
      collection.failed.push_back(point.index);
    } else {
      ++collection.done;
    }
    const nlohmann::json row = Row(study, point, record);
    for (size_t c = 0; c < columns.size(); ++c) {
      csv += (c ? "," : "") + CsvField(CsvValue(row.value(columns[c], nlohmann::json())));
    }
    csv += "\n";
    rows.push_back(row);
  }
  const nlohmann::json results = {{"study", study.name},        {"file", study.path},
                                  {"columns", columns},         {"rows", rows},
                                  {"figure", FigureJson(study.figure)},
                                  {"missing", collection.missing},
                                  {"failed", collection.failed}};
  WriteFileAtomically(out + "/results.csv", csv);
  WriteFileAtomically(out + "/results.json", results.dump(1) + "\n");
  if (figure && study.figure.type != "none" && collection.done > 0) DrawFigure(out);
  WriteStudyReport(study, columns, rows, out);
  return collection;
}

}  // namespace hbal
