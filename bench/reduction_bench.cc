// benchmarks of the reduction stage.
#include <string>

#include <benchmark/benchmark.h>

#include "model/robot.h"
#include "reduction/derive_workspace.h"
#include "reduction/reduced_model.h"

namespace hbal {
namespace {

std::string HumanoidPath() { return std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid.xml"; }

// a whole k-DOF model at the upright pose: τ₀, Φ₀ and its modes, Γ Û and Λ Û (eq. 10 along the
// modes, 4k evaluations of eq. 7), the sampled Ĝ and Ĉ (eq. 23, N = 20 poses with ik) and A, B;
// on range(1) threads of a workspace made once (tools/bench.sh runs 1 on one core, 2 on two)
void BM_DeriveModel(benchmark::State& state) {
  Robot robot = Robot::Load(HumanoidPath());
  Eigen::VectorXd qpos0 = robot.PoseQpos("upright");
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = static_cast<int>(state.range(0));
  DeriveWorkspace workspace(robot, static_cast<int>(state.range(1)));
  for (auto _ : state) {
    ReducedModel model = DeriveReducedModel(robot, qpos0, options, &workspace);
    benchmark::DoNotOptimize(model.A.data());
  }
}
BENCHMARK(BM_DeriveModel)
    ->ArgNames({"k", "threads"})
    ->Args({2, 1})
    ->Args({5, 1})
    ->Args({5, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hbal
