#include "study/run_folder.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "model/robot.h"
#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/models_figure.h"
#include "render/scenario_recorder.h"
#include "render/subprocess.h"
#include "render/tools_dir.h"
#include "scenario/run_setup.h"
#include "scenario/scenario.h"
#include "study/output_folder.h"
#include "study/run_report.h"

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

// the figures tools/plot_run.py draws
const char* const kPlotFiles[] = {"q.png", "q_fidelity.png", "forces.png", "com.png",
                                  "joints.png"};

bool DrawsModels(const RunRequest& request, const Scenario& scenario) {
  return (request.plots || request.render) && scenario.controllers.size() > 1;
}

// every file of the run that has a fixed name, for the manifest before any is written; the
// recorder names its own (snapshots, filmstrip, video) as it writes them
std::vector<std::string> FixedFiles(const RunRequest& request, const Scenario& scenario,
                                    const OutputFolder& folder) {
  std::vector<std::string> files = {folder.File("summary.json"), folder.File("report.html")};
  if (request.trajectory) files.push_back(folder.File("trajectory.csv"));
  if (request.plots) {
    for (const char* plot : kPlotFiles) files.push_back(folder.File(plot));
  }
  if (DrawsModels(request, scenario)) files.push_back(folder.File("models.png"));
  if (request.plots || DrawsModels(request, scenario)) files.push_back(folder.File("plot.log"));
  if (request.render) files.push_back(folder.File("snapshots/"));
  if (!scenario.robot_xml.empty()) files.push_back(folder.File("robot.xml"));
  return files;
}

// tools/plot_run.py OUT (absolute: nothing a script could read as an option), its output
// appended to log; "" or why it failed, with the script's last line (a full disk, say)
std::string Plot(const std::string& out, const std::string& log) {
  try {
    SubprocessOptions options;
    options.stdout_file = log;
    options.stderr_file = log;
    const std::string folder = std::filesystem::absolute(out).string();
    const ExitStatus status = Subprocess(PythonCommand("plot_run.py", {folder}), options).Wait();
    if (status.ok()) return "";
    const std::string last = LastLine(log);
    return "tools/plot_run.py " + status.Describe() + (last.empty() ? "" : ": " + last);
  } catch (const Error& e) {
    return e.what();
  }
}

// models.png for a run of several controllers, titled "P1: NAME" ...; "" or why it failed
std::string PlotModels(const Scenario& scenario, const RunResult& result, const std::string& out,
                       const std::string& log) {
  std::vector<std::string> titles;
  for (size_t i = 0; i < result.models.size() && i < scenario.controllers.size(); ++i) {
    titles.push_back("P" + std::to_string(i + 1) + ": " + scenario.controllers[i].name);
  }
  try {
    RenderModelsFigure(LoadScenarioRobot(scenario).robot, result.models, titles,
                       out + "/models.png", log);
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

}  // namespace

RunOutcome RunScenarioFile(const RunRequest& request) {
  Scenario scenario = LoadScenario(request.scenario, request.overrides);
  RunOutcome outcome;
  outcome.name = scenario.name;
  outcome.expect = scenario.expect;
  // what can fail before the run, before its folder is made: the plot script found, and the
  // robot the recorder renders from (its own model: the run's lives inside RunScenario)
  if (request.plots) ToolScript("plot_run.py");
  std::unique_ptr<Robot> render_robot;
  if (request.render) render_robot = std::make_unique<Robot>(LoadScenarioRobot(scenario).robot);
  // locked for this run's life; the previous run's files removed
  OutputFolder folder(request.out.empty()
                          ? request.out_root + "/" + scenario.name + request.out_suffix
                          : request.out);
  outcome.out = folder.path();

  RunCallbacks callbacks;
  // a robot without a floor gets one (robot: {floor: auto}, the default): say so, when the run
  // has loaded it (loading it here too cost a second compile of the model)
  callbacks.on_robot_loaded = [&scenario](bool floor_added) {
    if (floor_added) {
      std::printf("%s: floor added: %s has no floor (robot: {floor: none} refuses one)\n",
                  scenario.name.c_str(), scenario.robot.c_str());
    }
  };
  Progress progress(scenario.name);
  if (request.progress) {
    callbacks.on_progress = [&](double time, double duration) { progress.Update(time, duration); };
  }
  std::unique_ptr<TrajectoryCsvWriter> trajectory;
  ReportSeries series(scenario.duration);
  std::unique_ptr<ScenarioRecorder> recorder;
  try {
    folder.List(FixedFiles(request, scenario, folder));
    // a generated robot is kept beside its run: hbal info, derive and a renderer can open it
    if (!scenario.robot_xml.empty()) {
      WriteFileAtomically(folder.File("robot.xml"), scenario.robot_xml);
    }
    // trajectory.csv streams to its temporary as the run goes: memory bounded in duration
    callbacks.keep_trajectory = false;
    if (request.trajectory) {
      trajectory = std::make_unique<TrajectoryCsvWriter>(folder.File("trajectory.csv"));
    }
    // the report's series, decimated, whether or not trajectory.csv is kept
    callbacks.on_columns = [&](const std::vector<std::string>& c) {
      series.Columns(c);
      if (trajectory) trajectory->Header(c);
    };
    callbacks.on_row = [&](const std::vector<double>& row) {
      series.Row(row);
      if (trajectory) trajectory->Row(row);
    };
    if (render_robot) {
      try {
        recorder = std::make_unique<ScenarioRecorder>(
            render_robot->model(), scenario.render, outcome.out,
            render_robot->model()->opt.timestep,
            [&folder](const std::string& path) { folder.List({path}); });
      } catch (const Error& e) {
        // an unknown camera: where the scenario names it
        const int line = scenario.render.camera_line;
        throw Error(scenario.path + (line > 0 ? ":" + std::to_string(line) : "") + ": render: " +
                    e.what());
      }
      callbacks.on_step = [&](double time, const mjModel* m, const mjData* d,
                              const std::vector<PushArrow>& pushes) {
        recorder->OnStep(time, m, d, pushes);
      };
    }
    outcome.result = RunScenario(scenario, callbacks);
  } catch (const Error&) {
    // a scenario that could not start leaves nothing behind
    recorder.reset();
    trajectory.reset();
    std::error_code error;
    if (folder.created()) std::filesystem::remove_all(outcome.out, error);
    if (!folder.created()) folder.Finish();
    throw;
  }
  if (request.progress) progress.Finish();
  if (recorder) outcome.recorded = recorder->Finish();
  outcome.expectations = EvaluateExpectations(scenario, outcome.result);
  outcome.passed = AllPassed(outcome.expectations);
  if (trajectory) trajectory->Commit();
  WriteSummary(scenario, outcome.result, outcome.expectations, outcome.out + "/summary.json");
  // a picture: with the plots, or with hbal check --render; the scripts' output in plot.log
  const bool models = DrawsModels(request, scenario) && outcome.result.models.size() > 1;
  if (request.plots || models) {
    // a plot that fails (a full disk, a broken script) fails the run: its folder lacks it
    AtomicFile log(folder.File("plot.log"));
    std::string failed;
    if (request.plots) failed = Plot(outcome.out, log.temporary());
    if (failed.empty() && models) {
      failed = PlotModels(scenario, outcome.result, outcome.out, log.temporary());
    }
    log.Commit();
    if (!failed.empty()) {
      folder.Finish();
      throw Error(outcome.out + ": plots failed: " + failed + " (see plot.log)");
    }
  }
  std::vector<std::string> plots;
  if (request.plots) plots.assign(std::begin(kPlotFiles), std::end(kPlotFiles));
  if (models) plots.push_back("models.png");
  WriteRunReport(scenario, outcome, series, plots, request.trajectory,
                 folder.File("report.html"));
  folder.Finish();
  return outcome;
}

}  // namespace hbal
