#include "study/study_points.h"

#include <cstdio>
#include <filesystem>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/output_file.h"
#include "study/limit.h"
#include "study/run_folder.h"

namespace hbal {
namespace {

// summary.json's value at a dot path ("capture_point.min_margin", "final_fz.0.1"), or null
nlohmann::json AtPath(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = path.find('.', start);
    const std::string step = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (node->is_object() && node->contains(step)) {
      node = &(*node)[step];
    } else if (node->is_array() && !step.empty() &&
               step.find_first_not_of("0123456789") == std::string::npos &&
               std::stoul(step) < node->size()) {
      node = &(*node)[std::stoul(step)];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return *node;
}

nlohmann::json ReadJson(const std::string& path) {
  const std::string text = ReadInputFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not valid json: " + e.what());
  }
}

void WriteRecord(const std::string& out, int index, const nlohmann::json& record) {
  WriteFileAtomically(PointRecordPath(out, index), record.dump(1) + "\n");
}

// the point's run, or its bisection, into the record
void Measure(const Study& study, const StudyPoint& point, const std::string& folder,
             nlohmann::json* record) {
  if (!study.bisect) {
    RunRequest run;
    run.scenario = point.scenario;
    run.overrides = point.sets;
    run.out = folder;
    run.render = run.plots = run.progress = run.trajectory = false;
    const RunOutcome outcome = RunScenarioFile(run);
    const nlohmann::json summary = ReadJson(outcome.out + "/summary.json");
    (*record)["passed"] = outcome.passed;
    for (const std::string& path : study.record) (*record)["values"][path] = AtPath(summary, path);
    return;
  }
  LimitRequest limit;
  limit.scenario = point.scenario;
  limit.assignment = point.bisect;
  limit.low = study.bisect->low;
  limit.high = study.bisect->high;
  limit.tolerance = study.bisect->tolerance;
  limit.overrides = point.sets;
  limit.out_root = folder;
  limit.trajectories = false;
  const LimitResult result = FindLimit(limit);
  // below LOW: the largest survived is unknown (null); above HIGH: at least HIGH
  (*record)["limit"] = result.low_fails ? nlohmann::json(nullptr) : nlohmann::json(result.survived);
  (*record)["limit_fails"] =
      result.high_survives ? nlohmann::json(nullptr) : nlohmann::json(result.fails);
  (*record)["limit_note"] = result.low_fails       ? "fails at low"
                            : result.high_survives ? "survives high"
                                                   : "";
}

}  // namespace

std::string PointFolder(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "points/%05d", index);
  return name;
}

std::string PointRecordPath(const std::string& out, int index) {
  return out + "/" + PointFolder(index) + ".json";
}

nlohmann::json PointDefinition(const StudyPoint& point) {
  nlohmann::json labels = nlohmann::json::array();
  for (const auto& [name, value] : point.labels) labels.push_back({name, value});
  return {{"scenario", point.scenario}, {"labels", labels}, {"sets", point.sets},
          {"bisect", point.bisect}};
}

void RunStudyPoint(const Study& study, const StudyPoint& point, const std::string& out) {
  nlohmann::json record = {{"index", point.index}, {"definition", PointDefinition(point)},
                           {"folder", PointFolder(point.index)}, {"error", nullptr}};
  std::filesystem::create_directories(out + "/points");
  try {
    Measure(study, point, out + "/" + PointFolder(point.index), &record);
  } catch (const Error& e) {
    record["error"] = e.what();
  }
  WriteRecord(out, point.index, record);
}

nlohmann::json ReadPointRecord(const StudyPoint& point, const std::string& out) {
  const std::string path = PointRecordPath(out, point.index);
  if (!std::filesystem::exists(path)) return nullptr;
  nlohmann::json record;
  try {
    record = ReadJson(path);
  } catch (const Error&) {
    return nullptr;  // unreadable: run it again
  }
  if (!record.contains("definition") || record["definition"] != PointDefinition(point)) {
    return nullptr;
  }
  return record;
}

void WritePointError(const StudyPoint& point, const std::string& out, const std::string& error) {
  std::filesystem::create_directories(out + "/points");
  WriteRecord(out, point.index,
              {{"index", point.index}, {"definition", PointDefinition(point)},
               {"folder", PointFolder(point.index)}, {"error", error}});
}

}  // namespace hbal
