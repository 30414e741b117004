// the switching rules of paper IV-C-3: when to go from one controller to the next, judged by
// the measured contact forces and the joint error, and the W_c ramp that brings the forces there.
#ifndef HBAL_SCENARIO_CONTROLLER_SEQUENCE_H_
#define HBAL_SCENARIO_CONTROLLER_SEQUENCE_H_

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenario/scenario.h"

namespace hbal {

// what the next controller changes: fewer contacts (feet to lift), more (feet to land), or the
// same set (a pose change)
enum class SwitchKind { kLift, kLand, kPose };

struct SwitchEvent {
  double time = 0;  // s, the step after which the next controller runs
  int from = 0, to = 0;
  SwitchKind kind = SwitchKind::kPose;
};

const char* SwitchKindName(SwitchKind kind);

class ControllerSequence {
 public:
  // contacts: each controller's contact body ids, in order. throws Error naming the controllers
  // (by index) when consecutive sets both gain and lose a body
  ControllerSequence(std::vector<std::vector<int>> contacts, SwitchingSpec spec, double dt);

  // one step at `time` with the measured vertical force of a body (N) and Σ (θ ⊖ θ₀)² over the
  // hinges against the current controller's nominal pose: updates the ramp and switches when
  // the condition for the next controller has held; true when it switched
  bool Update(double time, const std::function<double(int body)>& fz, double joint_error_sq);

  int current() const { return current_; }
  // the multiple of its own W_c for each contact of the current controller (1: no ramp)
  const Eigen::VectorXd& weight_scale() const { return scale_; }
  const std::vector<SwitchEvent>& switches() const { return switches_; }
  SwitchKind next_kind() const { return kinds_[current_]; }
  bool finished() const { return current_ + 1 == static_cast<int>(contacts_.size()); }

 private:
  void Enter(int index);

  std::vector<std::vector<int>> contacts_;
  std::vector<SwitchKind> kinds_;                // from controller i to i + 1
  std::vector<std::vector<int>> changing_;       // the bodies lifted or landed from i to i + 1
  SwitchingSpec spec_;
  double growth_;                                // W_c multiple per step while rising
  int current_ = 0;
  int frames_held_ = 0;
  std::vector<bool> rising_;                     // per contact of the current controller
  Eigen::VectorXd scale_;
  std::vector<SwitchEvent> switches_;
};

}  // namespace hbal

#endif  // HBAL_SCENARIO_CONTROLLER_SEQUENCE_H_
