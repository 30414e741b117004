// benchmarks of the model and dynamics stage.
#include <string>

#include <benchmark/benchmark.h>

#include "../tests/allocation_count.h"

#include "model/constrained_dynamics.h"
#include "model/robot.h"

namespace hbal {
namespace {

std::string HumanoidPath() { return std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid.xml"; }

// Φ at the upright pose with both feet down (eq. 7): mujoco's position stage, M, J_C, two
// cholesky solves
void BM_PhiAtOnePose(benchmark::State& state) {
  Robot robot = Robot::Load(HumanoidPath());
  std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  Eigen::VectorXd qpos = robot.PoseQpos("upright");
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(robot.nv());
  const long allocations = AllocationCount();
  for (auto _ : state) {
    ConstrainedDynamics dyn = ComputeConstrainedDynamics(robot.model(), robot.data(), qpos, qvel,
                                                         feet, DynamicsTerms::kPhiOnly);
    benchmark::DoNotOptimize(dyn.Phi.data());
  }
  state.counters["allocations"] =
      static_cast<double>(AllocationCount() - allocations) / state.iterations();
}
BENCHMARK(BM_PhiAtOnePose)->Unit(benchmark::kMicrosecond);

// all of eqs. (4)-(7) with a non-zero velocity
void BM_FullConstrainedDynamics(benchmark::State& state) {
  Robot robot = Robot::Load(HumanoidPath());
  std::vector<int> feet = robot.BodyIds({"left_foot", "right_foot"});
  Eigen::VectorXd qpos = robot.PoseQpos("upright");
  Eigen::VectorXd qvel = Eigen::VectorXd::Constant(robot.nv(), 0.1);
  for (auto _ : state) {
    ConstrainedDynamics dyn =
        ComputeConstrainedDynamics(robot.model(), robot.data(), qpos, qvel, feet);
    benchmark::DoNotOptimize(dyn.phi.data());
  }
}
BENCHMARK(BM_FullConstrainedDynamics)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hbal
