// benchmarks of the reduction stage.
#include <string>

#include <benchmark/benchmark.h>

#include "model/robot.h"
#include "reduction/reduced_model.h"

namespace hbal {
namespace {

std::string HumanoidPath() { return std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid.xml"; }

// a whole k-DOF model at the upright pose: τ₀, Φ₀ and its modes, Γ and Λ (eq. 10, 4n
// evaluations of eq. 7), the sampled Ĝ and Ĉ (eq. 23, N = 20 poses with ik) and A, B
void BM_DeriveModel(benchmark::State& state) {
  Robot robot = Robot::Load(HumanoidPath());
  Eigen::VectorXd qpos0 = robot.PoseQpos("upright");
  DeriveOptions options;
  options.contacts = {"left_foot", "right_foot"};
  options.order = static_cast<int>(state.range(0));
  for (auto _ : state) {
    ReducedModel model = DeriveReducedModel(robot, qpos0, options);
    benchmark::DoNotOptimize(model.A.data());
  }
}
BENCHMARK(BM_DeriveModel)->Arg(2)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hbal
