#include "study/study_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "scenario/map_reader.h"

namespace hbal {
namespace {

constexpr int kMaxPoints = 100000;

// a map of the study, its keys checked first: each one of `known` ("unknown key 'K' in WHAT")
MapReader StudyMap(const std::string& file, const YAML::Node& node, const std::string& what,
                   const std::vector<std::string>& known) {
  MapReader r(node, file, what);
  r.Allow(known);
  r.RejectUnknownKeys(" in " + what);
  return r;
}

// a value as the yaml text --set reads back: scalars as written, lists and maps in flow style
std::string YamlText(const YAML::Node& node) {
  if (node.IsScalar()) return node.as<std::string>();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// a list of non-empty strings
std::vector<std::string> Texts(const MapReader& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence()) r.Fail(node, "'" + key + "' must be a list");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) out.push_back(r.NonEmptyString(item, key));
  return out;
}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

// KEY or KEY=TEMPLATE: KEY alone stands for KEY={}
std::string Assignment(const MapReader& r, const YAML::Node& node) {
  const std::string text = r.NonEmptyString(node, "set");
  const size_t equals = text.find('=');
  if (equals == 0) r.Fail(node, "'set' needs a key before '='");
  return equals == std::string::npos ? text + "={}" : text;
}

StudyAxis ReadAxis(const std::string& file, const YAML::Node& node) {
  MapReader r = StudyMap(file, node, "an axis", {"name", "set", "values", "range"});
  StudyAxis axis;
  if (!r.Has("set")) r.Fail(node, "an axis needs 'set' (KEY or KEY=TEMPLATE)");
  axis.assignment = Assignment(r, r.Get("set"));
  axis.name = r.Has("name") ? r.NonEmptyString(r.Get("name"), "name")
                            : axis.assignment.substr(0, axis.assignment.find('='));
  if (r.Has("values") == r.Has("range")) {
    r.Fail(node, "an axis needs exactly one of 'values' and 'range'");
  }
  if (r.Has("values")) {
    const YAML::Node values = r.Get("values");
    if (!values.IsSequence() || values.size() == 0) {
      r.Fail(values, "'values' must be a non-empty list");
    }
    for (const YAML::Node& value : values) axis.values.push_back(YamlText(value));
    return axis;
  }
  const YAML::Node range = r.Get("range");
  MapReader g = StudyMap(file, range, "'range'", {"from", "to", "step"});
  for (const char* key : {"from", "to", "step"}) {
    if (!g.Has(key)) g.Fail(range, "'range' needs '" + std::string(key) + "'");
  }
  const double from = g.Number(g.Get("from"), "from"), to = g.Number(g.Get("to"), "to");
  const double step = g.Number(g.Get("step"), "step");
  if (!(step > 0) || to < from) g.Fail(range, "'range' needs from <= to and step > 0");
  if ((to - from) / step > kMaxPoints) g.Fail(range, "'range' has too many values");
  // the count first: no accumulated rounding
  const long count = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) axis.values.push_back(FormatNumber(from + i * step));
  return axis;
}

StudyBisection ReadBisection(const std::string& file, const YAML::Node& node) {
  MapReader r = StudyMap(file, node, "'bisect'", {"set", "low", "high", "tolerance"});
  StudyBisection b;
  for (const char* key : {"set", "low", "high"}) {
    if (!r.Has(key)) r.Fail(node, "'bisect' needs '" + std::string(key) + "'");
  }
  b.assignment = Assignment(r, r.Get("set"));
  b.low = r.Number(r.Get("low"), "low");
  b.high = r.Number(r.Get("high"), "high");
  r.ReadNumber("tolerance", &b.tolerance);
  if (!(b.low < b.high)) r.Fail(node, "'bisect' needs low < high");
  if (!(b.tolerance > 0)) r.Fail(r.Get("tolerance"), "'tolerance' must be positive");
  return b;
}

StudyFigure ReadFigure(const std::string& file, const YAML::Node& node) {
  MapReader r =
      StudyMap(file, node, "'figure'",
               {"type", "x", "y", "angle", "series", "value", "label", "scale", "mark", "title"});
  StudyFigure f;
  if (!r.Has("type")) r.Fail(node, "'figure' needs 'type' (line, heatmap, polar or none)");
  f.type = r.NonEmptyString(r.Get("type"), "type");
  if (f.type != "line" && f.type != "heatmap" && f.type != "polar" && f.type != "none") {
    r.Fail(r.Get("type"), "'type' must be line, heatmap, polar or none");
  }
  auto text = [&](const char* key, std::string* out) {
    if (r.Has(key)) *out = r.NonEmptyString(r.Get(key), key);
  };
  text("x", &f.x);
  text("y", &f.y);
  text("angle", &f.angle);
  text("series", &f.series);
  text("value", &f.value);
  text("label", &f.label);
  text("title", &f.title);
  r.ReadNumber("scale", &f.scale);
  if (r.Has("mark")) f.mark = r.Number(r.Get("mark"), "mark");
  return f;
}

StudySlurm ReadSlurm(const std::string& file, const YAML::Node& node) {
  MapReader r = StudyMap(file, node, "'slurm'", {"partition", "time", "chunk"});
  StudySlurm s;
  if (r.Has("partition")) s.partition = r.NonEmptyString(r.Get("partition"), "partition");
  if (r.Has("time")) s.time = r.NonEmptyString(r.Get("time"), "time");
  if (r.Has("chunk")) {
    const double chunk = r.Number(r.Get("chunk"), "chunk");
    if (chunk < 1 || chunk != std::floor(chunk) || chunk > kMaxPoints) {
      r.Fail(r.Get("chunk"), "'chunk' must be a whole number of points, at least 1");
    }
    s.chunk = static_cast<int>(chunk);
  }
  return s;
}

// {NAME} placeholders of a template: each must name an axis (or "scenario")
void CheckPlaceholders(const std::string& file, const YAML::Node& at, const std::string& text,
                       const std::set<std::string>& names) {
  for (size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    const size_t close = text.find('}', open);
    if (close == std::string::npos) break;
    const std::string name = text.substr(open + 1, close - open - 1);
    // yaml flow maps ({a: 1}) hold ':' or ','; {} is the value itself
    if (name.empty() || name.find_first_of(":, ") != std::string::npos) continue;
    if (!names.count(name)) FailAtNode(file, at, "'{" + name + "}' names no axis");
  }
}

// every {NAME} replaced by that label's value
std::string Fill(std::string text, const std::vector<std::pair<std::string, std::string>>& labels) {
  for (const auto& [name, value] : labels) {
    const std::string placeholder = "{" + name + "}";
    for (size_t at = text.find(placeholder); at != std::string::npos;
         at = text.find(placeholder, at + value.size())) {
      text.replace(at, placeholder.size(), value);
    }
  }
  return text;
}

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

Study LoadStudy(const std::string& path) {
  const std::string text = ReadInputFile(path);  // a regular file: never a wait on a FIFO
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const MapReader r = StudyMap(path, root, "a study",
                               {"name", "scenario", "scenarios", "set", "axes", "points", "record",
                                "bisect", "figure", "slurm"});
  Study study;
  study.path = path;
  if (!root["name"]) r.Fail(root, "missing key 'name'");
  study.name = r.NonEmptyString(root["name"], "name");
  for (char c : study.name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') {
      r.Fail(root["name"], "'name' may hold only letters, digits, '_' and '-'");
    }
  }
  if (root["scenario"].IsDefined() == root["scenarios"].IsDefined()) {
    r.Fail(root, "a study needs exactly one of 'scenario' and 'scenarios'");
  }
  std::vector<std::string> scenarios =
      root["scenario"] ? std::vector<std::string>{r.NonEmptyString(root["scenario"], "scenario")}
                       : Texts(r, root["scenarios"], "scenarios");
  if (scenarios.empty()) r.Fail(root["scenarios"], "'scenarios' must not be empty");
  // absolute: a point's record names its scenario the same from any working folder (a local
  // run, a slurm task, --collect)
  const std::filesystem::path folder =
      std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  for (const std::string& s : scenarios) {
    std::filesystem::path p(s);
    study.scenarios.push_back((p.is_relative() ? folder / p : p).lexically_normal().string());
  }
  if (root["set"]) study.sets = Texts(r, root["set"], "set");
  std::set<std::string> names;
  if (study.scenarios.size() > 1) names.insert("scenario");
  if (root["axes"]) {
    if (!root["axes"].IsSequence()) r.Fail(root["axes"], "'axes' must be a list");
    for (const YAML::Node& node : root["axes"]) {
      study.axes.push_back(ReadAxis(path, node));
      if (!names.insert(study.axes.back().name).second) {
        r.Fail(node, "two axes are named '" + study.axes.back().name + "'");
      }
    }
  }
  if (root["points"]) {
    if (root["axes"]) r.Fail(root["points"], "give 'axes' or 'points', not both");
    if (!root["points"].IsSequence()) r.Fail(root["points"], "'points' must be a list");
    for (const YAML::Node& node : root["points"]) {
      if (!node.IsMap() || node.size() == 0) r.Fail(node, "a point must map keys to values");
      std::vector<std::pair<std::string, std::string>> point;
      for (const auto& entry : node) {
        point.emplace_back(entry.first.as<std::string>(), YamlText(entry.second));
        names.insert(point.back().first);
      }
      study.points.push_back(point);
    }
  }
  for (const StudyAxis& axis : study.axes) {
    CheckPlaceholders(path, root["axes"], axis.assignment, names);
  }
  if (root["record"]) study.record = Texts(r, root["record"], "record");
  if (root["bisect"]) {
    study.bisect = ReadBisection(path, root["bisect"]);
    CheckPlaceholders(path, root["bisect"], study.bisect->assignment, names);
  }
  if (root["figure"]) {
    study.figure = ReadFigure(path, root["figure"]);
    for (const std::string* axis : {&study.figure.x, &study.figure.y, &study.figure.angle,
                                    &study.figure.series}) {
      if (!axis->empty() && !names.count(*axis)) {
        r.Fail(root["figure"], "the figure's axis '" + *axis + "' is no axis of the study");
      }
    }
  }
  if (root["slurm"]) study.slurm = ReadSlurm(path, root["slurm"]);
  long count = static_cast<long>(study.scenarios.size()) *
               std::max<long>(1, static_cast<long>(study.points.size()));
  for (const StudyAxis& axis : study.axes) {
    count *= static_cast<long>(axis.values.size());
    if (count > kMaxPoints) r.Fail(root["axes"], "more than 100000 points");
  }
  return study;
}

namespace {

// the scenario column: the file's stem, with its folder when two files share a stem
std::string ScenarioLabel(const Study& study, const std::string& scenario) {
  int same = 0;
  for (const std::string& other : study.scenarios) same += Stem(other) == Stem(scenario);
  if (same == 1) return Stem(scenario);
  const std::filesystem::path path(scenario);
  return path.parent_path().filename().string() + "/" + Stem(scenario);
}

}  // namespace

std::vector<StudyPoint> ExpandStudy(const Study& study) {
  std::vector<StudyPoint> points;
  for (const std::string& scenario : study.scenarios) {
    std::vector<std::pair<std::string, std::string>> base;
    if (study.scenarios.size() > 1) base.emplace_back("scenario", ScenarioLabel(study, scenario));
    auto add = [&](std::vector<std::pair<std::string, std::string>> labels,
                   std::vector<std::string> sets) {
      StudyPoint p;
      p.index = static_cast<int>(points.size());
      p.scenario = scenario;
      p.sets = study.sets;
      p.sets.insert(p.sets.end(), sets.begin(), sets.end());
      if (study.bisect) p.bisect = Fill(study.bisect->assignment, labels);
      p.labels = std::move(labels);
      points.push_back(std::move(p));
    };
    if (!study.points.empty()) {
      for (const auto& point : study.points) {
        auto labels = base;
        std::vector<std::string> sets;
        for (const auto& [key, value] : point) {
          labels.emplace_back(key, value);
          sets.push_back(key + "=" + value);
        }
        add(labels, sets);
      }
      continue;
    }
    // the cartesian product, the last axis fastest
    std::vector<size_t> at(study.axes.size(), 0);
    while (true) {
      auto labels = base;
      for (size_t a = 0; a < study.axes.size(); ++a) {
        labels.emplace_back(study.axes[a].name, study.axes[a].values[at[a]]);
      }
      std::vector<std::string> sets;
      for (size_t a = 0; a < study.axes.size(); ++a) {
        const std::string& assignment = study.axes[a].assignment;
        const size_t equals = assignment.find('=');
        std::string value_template = Fill(assignment.substr(equals + 1), labels);
        const std::string& value = study.axes[a].values[at[a]];
        for (size_t p = value_template.find("{}"); p != std::string::npos;
             p = value_template.find("{}", p + value.size())) {
          value_template.replace(p, 2, value);
        }
        sets.push_back(assignment.substr(0, equals + 1) + value_template);
      }
      add(labels, sets);
      size_t a = study.axes.size();
      while (a > 0 && ++at[a - 1] == study.axes[a - 1].values.size()) at[--a] = 0;
      if (a == 0) break;
    }
  }
  return points;
}

}  // namespace hbal
