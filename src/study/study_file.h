// a study: one or more scenarios run over axes of --set values (their cartesian product, or an
// explicit list of points), what to record from each run's summary.json, an optional bisection
// per point, and the figure that shows the results. read from a yaml file.
#ifndef HBAL_STUDY_STUDY_FILE_H_
#define HBAL_STUDY_STUDY_FILE_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hbal {

struct StudyAxis {
  std::string name;        // its column in the results
  std::string assignment;  // KEY=TEMPLATE: {} the axis value, {NAME} another axis's value
  std::vector<std::string> values;  // yaml text
};

// hbal limit's search at every point: KEY=TEMPLATE, {} the searched value
struct StudyBisection {
  std::string assignment;
  double low = 0, high = 0, tolerance = 1;
};

struct StudyFigure {
  std::string type = "none";  // line (x), heatmap (x, y), polar (angle in degrees), none
  std::string x, y, angle;    // axis names
  std::string series;         // an axis: one curve per value (line, polar)
  std::string value;          // the plotted column: a recorded path or "limit"
  std::string label;          // the value's axis label
  double scale = 1;           // the value is multiplied by this for the figure (N to N s, ...)
  std::optional<double> mark; // a reference line (the paper's 200 N x 0.1 s, ...)
  std::string title;
};

struct StudySlurm {
  std::string partition;   // "" : the cluster's default
  std::string time = "00:30:00";
  int chunk = 4;           // points per array task
};

struct Study {
  std::string path;
  std::string name;
  std::vector<std::string> scenarios;  // resolved against the study's folder
  std::vector<std::string> sets;       // KEY=VALUE applied to every run first
  std::vector<StudyAxis> axes;         // cartesian product, the last varying fastest
  // or explicit points: each a list of (KEY, VALUE) set in order
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  std::vector<std::string> record;     // summary.json paths, a.b.0.c
  std::optional<StudyBisection> bisect;
  StudyFigure figure;
  StudySlurm slurm;
};

struct StudyPoint {
  int index = 0;
  std::string scenario;
  std::vector<std::pair<std::string, std::string>> labels;  // column name, value
  std::vector<std::string> sets;  // every --set of its run, in order
  std::string bisect;             // the bisection's KEY=TEMPLATE with {NAME} filled, or ""
};

// throws Error "FILE:LINE: message" for a broken file, an unknown key or an impossible value
Study LoadStudy(const std::string& path);

// every point of the study in a fixed order (scenarios, then the axes, the last fastest)
std::vector<StudyPoint> ExpandStudy(const Study& study);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_FILE_H_
