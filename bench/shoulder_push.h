// the first 0.3 s of the paper's shoulder push (scenarios/push_shoulder_k5.yaml), recorded once
// for the controller and qp benchmarks: the states the controller saw and the qps it solved.
#ifndef HBAL_BENCH_SHOULDER_PUSH_H_
#define HBAL_BENCH_SHOULDER_PUSH_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/balance_controller.h"
#include "control/torque_optimization.h"
#include "model/robot.h"
#include "qp/qp.h"
#include "reduction/reduced_model.h"
#include "scenario/scenario.h"

namespace hbal {

std::string SourcePath(const std::string& relative);

struct RecordedPush {
  Scenario scenario;                         // the shoulder push, cut to 0.3 s
  std::vector<Eigen::VectorXd> qpos, qvel;   // the state at every step
  std::vector<LoggedQp> qps;                 // the torque optimisation of every step
};

// recorded on first use (the active-set backend), then shared
const RecordedPush& ShoulderPush();

// the scenario's controller on a robot of its own, with the named backend
struct BenchController {
  Robot robot;
  ReducedModel model;
  std::unique_ptr<BalanceController> controller;
};
BenchController MakeBenchController(const std::string& solver);

// the recorded states fed to a bench controller in order, on an mjData of their own: the
// controller's observer reset at the first, then each Next() the following one, wrapping round
class PushReplay {
 public:
  explicit PushReplay(BenchController& bench);
  // qpos and qvel of the next recorded step (forward stages not done)
  mjData* Next();

 private:
  const RecordedPush& push_;
  const mjModel* m_;
  MjDataPtr data_;
  int step_ = 0;
};

std::unique_ptr<QpSolver> MakeBenchSolver(const std::string& name);

}  // namespace hbal

#endif  // HBAL_BENCH_SHOULDER_PUSH_H_
