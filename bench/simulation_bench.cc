// benchmarks of the simulation: one mj_step of the robot, and the closed-loop real-time factor
// of the shoulder push (3 s) with and without rendering.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "../tests/temp_dir.h"
#include "model/robot.h"
#include "render/scenario_recorder.h"
#include "scenario/run_setup.h"
#include "scenario/simulation.h"
#include "shoulder_push.h"

namespace hbal {
namespace {

// the robot standing at upright under its holding torques τ₀ (from rest every 300 steps)
void BM_MjStep(benchmark::State& state) {
  BenchController bench = MakeBenchController("active_set");
  MjDataPtr data = bench.robot.MakeData();
  mjData* d = data.get();
  const mjModel* m = bench.robot.model();
  int i = 0;
  for (auto _ : state) {
    if (i++ % 300 == 0) {
      mj_resetData(m, d);
      mju_copy(d->qpos, bench.model.qpos0.data(), m->nq);
      mju_copy(d->ctrl, bench.model.tau0.data(), m->nu);
    }
    mj_step(m, d);
  }
}
BENCHMARK(BM_MjStep)->Unit(benchmark::kMicrosecond);

// the whole run as hbal run does it (model derivation included), simulated over wall seconds;
// with rendering, the snapshots, filmstrip and video of scenarios/push_shoulder_k5.yaml
void BM_ShoulderPushRealtime(benchmark::State& state, bool render) {
  InstallMujocoHooks();
  Scenario scenario = LoadScenario(SourcePath("scenarios/push_shoulder_k5.yaml"));
  scenario.solver_check = 0;  // the run as it controls, without the other backend's cross-check
  // the pictures go to a fresh folder, removed with them when the benchmark ends
  const testing::ScopedTempDir temp("bench_render");
  const std::string folder = temp.path();
  double simulated = 0, wall = 0, render_busy = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<Robot> render_robot;
    std::unique_ptr<ScenarioRecorder> recorder;
    RunCallbacks callbacks;
    if (render) {
      std::filesystem::create_directories(folder);
      render_robot = std::make_unique<Robot>(Robot::Load(scenario.robot));
      recorder = std::make_unique<ScenarioRecorder>(render_robot->model(), scenario.render,
                                                    folder, render_robot->model()->opt.timestep);
      callbacks.on_step = [&](double time, const mjModel* m, const mjData* d,
                              const std::vector<PushArrow>& pushes) {
        recorder->OnStep(time, m, d, pushes);
      };
    }
    RunResult result = RunScenario(scenario, callbacks);
    if (recorder) render_busy += recorder->Finish().render_seconds;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
    simulated += result.simulated;
    wall += seconds;
  }
  if (render) std::filesystem::remove_all(folder);
  state.counters["realtime_factor"] = simulated / wall;
  // the share of the wall time the render thread was drawing, writing or encoding
  if (render) state.counters["render_busy"] = render_busy / wall;
}
BENCHMARK_CAPTURE(BM_ShoulderPushRealtime, no_render, false)
    ->Iterations(1)
    ->Repetitions(5)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShoulderPushRealtime, render, true)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// the unrendered run's ceiling: the shoulder push's own 3000 physics steps alone, as the run
// loop calls them (mj_step1, the torques and the push, mj_step2), with the torques and push
// forces its controller applied replayed from one recorded run: no controller, recorders or
// set-up. replay_deviation: the largest |qpos − the run's| over the steps (0: the same
// trajectory, so the same contacts and the same work for mujoco's constraint solver)
void BM_ShoulderPushPhysics(benchmark::State& state) {
  InstallMujocoHooks();
  Scenario scenario = LoadScenario(SourcePath("scenarios/push_shoulder_k5.yaml"));
  scenario.solver_check = 0;
  std::vector<Eigen::VectorXd> ctrl, xfrc, qpos;
  RunCallbacks callbacks;
  callbacks.on_step = [&](double, const mjModel* m, const mjData* d,
                          const std::vector<PushArrow>&) {
    ctrl.push_back(Eigen::Map<const Eigen::VectorXd>(d->ctrl, m->nu));
    xfrc.push_back(Eigen::Map<const Eigen::VectorXd>(d->xfrc_applied, 6 * m->nbody));
    qpos.push_back(Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
  };
  const RunResult run = RunScenario(scenario, callbacks);
  const RunSetup setup = BuildRunSetup(scenario);
  const mjModel* m = setup.robot.model();
  MjDataPtr data = setup.robot.MakeData();
  mjData* d = data.get();
  const int steps = static_cast<int>(ctrl.size());
  double deviation = 0, wall = 0;
  for (auto _ : state) {
    mj_resetData(m, d);
    mju_copy(d->qpos, setup.initial_qpos.data(), m->nq);
    mj_forward(m, d);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) {
      mj_step1(m, d);
      mju_copy(d->ctrl, ctrl[i].data(), m->nu);
      mju_copy(d->xfrc_applied, xfrc[i].data(), 6 * m->nbody);
      mj_step2(m, d);
      deviation = std::max(deviation, (Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq) -
                                       qpos[i]).cwiseAbs().maxCoeff());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
    wall += seconds;
  }
  state.counters["realtime_factor"] = run.simulated * state.iterations() / wall;
  state.counters["replay_deviation"] = deviation;
  // the run's controller ticks: every step until the fall (after it the robot is passive)
  const double controlled = run.fell ? run.fall_time : run.simulated;
  state.counters["ticks"] = std::round(controlled / run.timestep);
  state.counters["simulated"] = run.simulated;
}
BENCHMARK(BM_ShoulderPushPhysics)
    ->Iterations(1)
    ->Repetitions(5)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hbal
