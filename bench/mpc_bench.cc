// one controller tick with u* from the mpc (controller: mpc, issue 20) against the lqr's tick,
// in the same run, on the states of the first 0.3 s of the shoulder push (shoulder_push.h); and
// the mpc's qp alone on the observer's estimates of those states.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "control/linear_mpc.h"
#include "qp/active_set_qp_solver.h"
#include "shoulder_push.h"

namespace hbal {
namespace {

constexpr int kPasses = 10;  // over the 300 recorded steps per repetition

// the scenario's controller on a robot of its own, u* from `controller` (lqr or mpc)
BenchController MakeController(const std::string& controller) {
  BenchController bench = MakeBenchController("active_set");
  ControlParameters parameters = ShoulderPush().scenario.controllers[0].parameters;
  parameters.controller = controller;
  bench.controller = std::make_unique<BalanceController>(
      bench.robot, bench.model, parameters, std::make_unique<ActiveSetQpSolver>());
  return bench;
}

// BalanceController::Step on the recorded states in order: the observer, u* (−Kx̂ or the mpc's
// solve, warm-started from the tick before), the constrained dynamics and the torque qp
void BM_Tick(benchmark::State& state, const std::string& controller) {
  BenchController bench = MakeController(controller);
  PushReplay replay(bench);
  for (auto _ : state) {
    ControlStep step = bench.controller->Step(replay.Next());
    benchmark::DoNotOptimize(step.tau.data());
  }
  state.counters["failed_solves"] = bench.controller->failed_solves();
  state.counters["mpc_fallbacks"] = bench.controller->mpc_fallbacks();
}
BENCHMARK_CAPTURE(BM_Tick, lqr, std::string("lqr"))
    ->Iterations(300 * kPasses)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Tick, mpc, std::string("mpc"))
    ->Iterations(300 * kPasses)
    ->Unit(benchmark::kMicrosecond);

// LinearMpc::Solve alone on the observer's x̂ of the recorded steps, in order
void BM_MpcSolve(benchmark::State& state) {
  const RecordedPush& push = ShoulderPush();
  BenchController bench = MakeController("mpc");
  MjDataPtr data = bench.robot.MakeData();
  mjData* d = data.get();
  const mjModel* m = bench.robot.model();
  std::vector<Eigen::VectorXd> estimates;
  mju_copy(d->qpos, push.qpos[0].data(), m->nq);
  bench.controller->Reset(d);
  for (size_t i = 0; i < push.qpos.size(); ++i) {
    mju_copy(d->qpos, push.qpos[i].data(), m->nq);
    mju_copy(d->qvel, push.qvel[i].data(), m->nv);
    estimates.push_back(bench.controller->Step(d).x_hat);
  }
  // one of its own (its own warm start), as the controller's
  const ControlParameters& p = ShoulderPush().scenario.controllers[0].parameters;
  LinearMpc mpc(bench.model.A, bench.model.B, bench.controller->lqr(),
                LqrInputWeight(p, bench.model.k), bench.controller->mpc()->limits(), p.mpc);
  size_t i = 0;
  int iterations = 0, active_max = 0;
  for (auto _ : state) {
    const MpcStep step = mpc.Solve(estimates[i]);
    benchmark::DoNotOptimize(step.u.data());
    iterations += step.iterations;
    active_max = std::max(active_max, step.active);
    i = (i + 1) % estimates.size();
  }
  state.counters["fallbacks"] = mpc.fallbacks();
  state.counters["iterations_mean"] =
      static_cast<double>(iterations) / static_cast<double>(state.iterations());
  state.counters["active_max"] = active_max;
  state.counters["variables"] = mpc.qp().variables();
  state.counters["rows"] = static_cast<double>(mpc.qp().A_in.rows());
}
BENCHMARK(BM_MpcSolve)->Iterations(300 * kPasses)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hbal
