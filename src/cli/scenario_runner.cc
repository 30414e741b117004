#include "cli/scenario_runner.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/models_figure.h"
#include "model/error.h"
#include "model/robot.h"
#include "render/scenario_recorder.h"
#include "scenario/scenario.h"

namespace hbal {
namespace {

// a bar on a terminal, a line every simulated second otherwise
class Progress {
 public:
  explicit Progress(std::string name) : name_(std::move(name)), terminal_(isatty(2)) {}
  void Update(double time, double duration) {
    if (terminal_) {
      const int width = 40;
      const int filled = static_cast<int>(width * time / duration + 0.5);
      std::fprintf(stderr, "\r%s [%s%s] %5.2f / %.2f s", name_.c_str(),
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                   time, duration);
      std::fflush(stderr);
    } else if (time + 1e-9 >= next_line_) {
      std::fprintf(stderr, "%s: %.1f / %.1f s\n", name_.c_str(), time, duration);
      next_line_ += 1.0;
    }
  }
  void Finish() {
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  std::string name_;
  bool terminal_;
  double next_line_ = 1.0;
};

// debian's python3 has python3-matplotlib; a python earlier on PATH (pyenv) may not
void Plot(const std::string& out) {
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = std::string(python) + " '" + HBAL_TOOLS_DIR + "/plot_run.py' '" +
                              out + "' > '" + out + "/plot.log' 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "hbal: warning: plots failed, see %s/plot.log\n", out.c_str());
  }
}

// models.png for a run of several controllers, titled "P1: NAME" ...; a warning on failure
void PlotModels(const Scenario& scenario, const RunResult& result, const std::string& out) {
  std::vector<std::string> titles;
  for (size_t i = 0; i < result.models.size() && i < scenario.controllers.size(); ++i) {
    titles.push_back("P" + std::to_string(i + 1) + ": " + scenario.controllers[i].name);
  }
  try {
    RenderModelsFigure(Robot::Load(scenario.robot), result.models, titles, out + "/models.png",
                       out + "/plot.log");
  } catch (const Error& e) {
    std::fprintf(stderr, "hbal: warning: models.png failed: %s\n", e.what());
  }
}

}  // namespace

RunOutcome RunScenarioFile(const RunRequest& request) {
  Scenario scenario = LoadScenario(request.scenario, request.overrides);
  RunOutcome outcome;
  outcome.name = scenario.name;
  outcome.out = request.out.empty()
                    ? request.out_root + "/" + scenario.name + request.out_suffix
                    : request.out;
  std::error_code error;
  const bool existed = std::filesystem::exists(outcome.out);
  std::filesystem::create_directories(outcome.out, error);
  if (error) throw Error(outcome.out + ": cannot create folder: " + error.message());

  RunCallbacks callbacks;
  Progress progress(scenario.name);
  if (request.progress) {
    callbacks.on_progress = [&](double time, double duration) { progress.Update(time, duration); };
  }
  // the recorder renders from a model of its own: the run's model lives inside RunScenario
  std::unique_ptr<Robot> render_robot;
  std::unique_ptr<ScenarioRecorder> recorder;
  if (request.render) {
    render_robot = std::make_unique<Robot>(Robot::Load(scenario.robot));
    recorder = std::make_unique<ScenarioRecorder>(render_robot->model(), scenario.render,
                                                  outcome.out, render_robot->model()->opt.timestep);
    callbacks.on_step = [&](double time, const mjModel* m, const mjData* d,
                            const std::vector<PushArrow>& pushes) {
      recorder->OnStep(time, m, d, pushes);
    };
  }
  try {
    outcome.result = RunScenario(scenario, callbacks);
  } catch (const Error&) {
    // a scenario that could not start leaves nothing behind
    recorder.reset();
    if (!existed) std::filesystem::remove_all(outcome.out, error);
    throw;
  }
  if (request.progress) progress.Finish();
  if (recorder) outcome.recorded = recorder->Finish();
  outcome.expectations = EvaluateExpectations(scenario, outcome.result);
  outcome.passed = AllPassed(outcome.expectations);
  WriteTrajectoryCsv(outcome.result.trajectory, outcome.out + "/trajectory.csv");
  WriteSummary(scenario, outcome.result, outcome.expectations, outcome.out + "/summary.json");
  if (request.plots) Plot(outcome.out);
  // a picture: with the plots, or with hbal check --render
  if ((request.plots || request.render) && outcome.result.models.size() > 1) {
    PlotModels(scenario, outcome.result, outcome.out);
  }
  return outcome;
}

}  // namespace hbal
