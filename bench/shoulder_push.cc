#include "shoulder_push.h"

#include "qp/active_set_qp_solver.h"
#include "qp/ipopt_qp_solver.h"
#include "scenario/simulation.h"

namespace hbal {

std::string SourcePath(const std::string& relative) {
  return std::string(HBAL_SOURCE_DIR) + "/" + relative;
}

const RecordedPush& ShoulderPush() {
  static const RecordedPush* recorded = [] {
    auto* push = new RecordedPush;
    push->scenario = LoadScenario(SourcePath("scenarios/push_shoulder_k5.yaml"));
    push->scenario.duration = 0.3;
    push->scenario.solver_check = 0;
    RunCallbacks callbacks;
    callbacks.qp_log = &push->qps;
    callbacks.on_step = [push](double, const mjModel* m, const mjData* d,
                               const std::vector<PushArrow>&) {
      push->qpos.push_back(Eigen::Map<const Eigen::VectorXd>(d->qpos, m->nq));
      push->qvel.push_back(Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv));
    };
    RunScenario(push->scenario, callbacks);
    return push;
  }();
  return *recorded;
}

std::unique_ptr<QpSolver> MakeBenchSolver(const std::string& name) {
  if (name == "ipopt") return std::make_unique<IpoptQpSolver>();
  return std::make_unique<ActiveSetQpSolver>();
}

BenchController MakeBenchController(const std::string& solver) {
  const ControllerSpec& spec = ShoulderPush().scenario.controllers[0];
  BenchController out{Robot::Load(ShoulderPush().scenario.robot), {}, nullptr};
  DeriveOptions options;
  options.contacts = spec.contacts;
  options.order = spec.order;
  options.sampling = spec.sampling;
  out.model = DeriveReducedModel(out.robot, out.robot.PoseQpos(spec.nominal_pose.keyframe),
                                 options);
  out.controller = std::make_unique<BalanceController>(out.robot, out.model, spec.parameters,
                                                       MakeBenchSolver(solver));
  return out;
}

PushReplay::PushReplay(BenchController& bench)
    : push_(ShoulderPush()), m_(bench.robot.model()), data_(bench.robot.MakeData()) {
  mju_copy(data_->qpos, push_.qpos[0].data(), m_->nq);
  bench.controller->Reset(data_.get());
}

mjData* PushReplay::Next() {
  mju_copy(data_->qpos, push_.qpos[step_].data(), m_->nq);
  mju_copy(data_->qvel, push_.qvel[step_].data(), m_->nv);
  step_ = (step_ + 1) % static_cast<int>(push_.qpos.size());
  return data_.get();
}

}  // namespace hbal
