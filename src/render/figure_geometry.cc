#include "render/figure_geometry.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/subprocess.h"
#include "render/tools_dir.h"

namespace hbal {
namespace {

constexpr double kMetresPerUnit = 0.4;  // a line for an element of 1

}  // namespace

std::vector<double> Point(const double* p) { return {p[0], p[1], p[2]}; }

nlohmann::json SkeletonSegments(const mjModel* m, const mjData* d) {
  nlohmann::json segments = nlohmann::json::array();
  for (int b = 2; b < m->nbody; ++b) {
    segments.push_back({Point(d->xpos + 3 * m->body_parentid[b]), Point(d->xpos + 3 * b)});
  }
  return segments;
}

void AddModeLines(const mjModel* m, const mjData* d, const Eigen::VectorXd& mode,
                  nlohmann::json* panel) {
  for (int j = 0; j < m->njnt; ++j) {
    const int dof = m->jnt_dofadr[j];
    const double* anchor = d->xanchor + 3 * j;
    if (m->jnt_type[j] == mjJNT_FREE) {
      // linear components along the world axes (green), angular about the root's axes (red)
      const double* rotation = d->xmat + 9 * m->jnt_bodyid[j];
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> linear = Point(anchor), angular = Point(anchor);
        linear[axis] += kMetresPerUnit * mode[dof + axis];
        for (int r = 0; r < 3; ++r) {
          angular[r] += kMetresPerUnit * mode[dof + 3 + axis] * rotation[3 * r + axis];
        }
        (*panel)["green"].push_back({Point(anchor), linear});
        (*panel)["red"].push_back({Point(anchor), angular});
      }
    } else if (m->jnt_type[j] == mjJNT_HINGE) {
      std::vector<double> end = Point(anchor);
      for (int r = 0; r < 3; ++r) end[r] += kMetresPerUnit * mode[dof] * d->xaxis[3 * j + r];
      (*panel)["red"].push_back({Point(anchor), end});
    }
  }
}

void DrawFigure(const std::string& script, const nlohmann::json& figure, const std::string& png,
                const std::string& log) {
  CheckReplaceable(png);  // the script replaces it: only a regular file or a new name
  const std::vector<std::string> argv = PythonCommand(script, {"", png});
  // the geometry in a registered temporary beside the png, removed whatever happens
  AtomicFile json(png + ".json");
  const std::string text = figure.dump();
  if (std::fwrite(text.data(), 1, text.size(), json.stream()) != text.size() ||
      std::fflush(json.stream()) != 0) {
    throw Error(png + ": cannot write the figure's geometry (" + std::strerror(errno) + ")");
  }
  std::vector<std::string> command = argv;
  command[2] = json.temporary();
  SubprocessOptions options;
  options.stdout_file = log;
  options.stderr_file = log;
  const ExitStatus status = Subprocess(command, options).Wait();
  if (!status.ok()) {
    throw Error(png + ": the figure could not be drawn (tools/" + script + " " +
                status.Describe() + ")");
  }
}

}  // namespace hbal
