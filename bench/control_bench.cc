// benchmarks of the controller: one tick and the torque qp alone, per backend, on the states and
// problems of the first 0.3 s of the shoulder push; every problem is visited equally often.
#include <string>

#include <benchmark/benchmark.h>

#include "../tests/allocation_count.h"
#include "shoulder_push.h"

namespace hbal {
namespace {

// passes over the 300 recorded steps per repetition
int Passes(const std::string& solver) { return solver == "ipopt" ? 1 : 10; }

// BalanceController::Step (observer, lqr, constrained dynamics, the qp) on the recorded states
// in order, warm-starting from the previous tick
void BM_ControllerTick(benchmark::State& state, const std::string& solver) {
  BenchController bench = MakeBenchController(solver);
  PushReplay replay(bench);
  ControlStep step;
  const long allocations = AllocationCount();
  for (auto _ : state) {
    bench.controller->Step(replay.Next(), /*forwarded=*/false, &step);
    benchmark::DoNotOptimize(step.tau.data());
  }
  state.counters["failed_solves"] = bench.controller->failed_solves();
  // heap allocations per tick (malloc, calloc, realloc; the timing loop's own are none)
  state.counters["allocations"] =
      static_cast<double>(AllocationCount() - allocations) / state.iterations();
}
// the same states through mj_step1 (what mj_step computes first), and then, with share, the
// tick reading its dynamics from that data as the run loop runs it (src/scenario/simulation.cc:
// into a ControlStep it keeps): the tick's own cost is the difference of the two
// (tools/bench.sh; pausing the timer around mj_step1 costs microseconds of its own on this
// guest)
void BM_MjStep1Then(benchmark::State& state, bool tick) {
  BenchController bench = MakeBenchController("active_set");
  PushReplay replay(bench);
  const mjModel* m = bench.robot.model();
  ControlStep step;
  const long allocations = AllocationCount();
  for (auto _ : state) {
    mjData* d = replay.Next();
    mj_step1(m, d);
    if (tick) {
      bench.controller->Step(d, /*forwarded=*/true, &step);
      benchmark::DoNotOptimize(step.tau.data());
    }
  }
  state.counters["failed_solves"] = bench.controller->failed_solves();
  // heap allocations per step (mj_step1 makes none: mujoco's own stack)
  state.counters["allocations"] =
      static_cast<double>(AllocationCount() - allocations) / state.iterations();
}
BENCHMARK_CAPTURE(BM_MjStep1Then, nothing, false)
    ->Iterations(300 * Passes("active_set"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MjStep1Then, shared_tick, true)
    ->Iterations(300 * Passes("active_set"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerTick, active_set, std::string("active_set"))
    ->Iterations(300 * Passes("active_set"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerTick, ipopt, std::string("ipopt"))
    ->Iterations(300 * Passes("ipopt"))
    ->Unit(benchmark::kMicrosecond);

// the backend alone on the recorded qps in sequence, warm-started, per qp: what the controller
// solves (the condensed qp over the corner forces), or the full qp over (θ̈, τ, f) of Formulate
void BM_TorqueQp(benchmark::State& state, const std::string& solver, bool full) {
  const std::vector<LoggedQp>& qps = ShoulderPush().qps;
  std::unique_ptr<QpSolver> backend = MakeBenchSolver(solver);
  size_t i = 0;
  int failed = 0;
  for (auto _ : state) {
    QpSolution solution = backend->Solve(full ? qps[i].qp : qps[i].solved);
    failed += solution.status != QpStatus::kSolved;
    benchmark::DoNotOptimize(solution.x.data());
    i = (i + 1) % qps.size();
  }
  state.counters["failed_solves"] = failed;
  state.counters["variables"] = (full ? qps[0].qp : qps[0].solved).variables();
}
BENCHMARK_CAPTURE(BM_TorqueQp, active_set, std::string("active_set"), false)
    ->Iterations(300 * Passes("active_set"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TorqueQp, ipopt, std::string("ipopt"), false)
    ->Iterations(300 * Passes("ipopt"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TorqueQp, active_set_full, std::string("active_set"), true)
    ->Iterations(300 * Passes("active_set"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TorqueQp, ipopt_full, std::string("ipopt"), true)
    ->Iterations(300 * Passes("ipopt"))
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hbal
