#include "scenario/controller_sequence.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "model/util/error.h"

namespace hbal {
namespace {

// the members of a not in b
std::vector<int> Minus(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  for (int body : a) {
    if (std::find(b.begin(), b.end(), body) == b.end()) out.push_back(body);
  }
  return out;
}

}  // namespace

const char* SwitchKindName(SwitchKind kind) {
  switch (kind) {
    case SwitchKind::kLift:
      return "lift";
    case SwitchKind::kLand:
      return "land";
    case SwitchKind::kPose:
      return "pose";
  }
  return "?";
}

ControllerSequence::ControllerSequence(std::vector<std::vector<int>> contacts,
                                       SwitchingSpec spec, double dt)
    : contacts_(std::move(contacts)),
      spec_(spec),
      growth_(std::pow(10.0, dt / spec.ramp_time)) {
  if (contacts_.empty()) throw Error("a controller sequence needs a controller");
  for (size_t i = 0; i + 1 < contacts_.size(); ++i) {
    std::vector<int> lifted = Minus(contacts_[i], contacts_[i + 1]);
    std::vector<int> landed = Minus(contacts_[i + 1], contacts_[i]);
    if (!lifted.empty() && !landed.empty()) {
      throw Error("controllers " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
                  " both lift and land a contact; put a controller between them");
    }
    kinds_.push_back(!lifted.empty()   ? SwitchKind::kLift
                     : !landed.empty() ? SwitchKind::kLand
                                       : SwitchKind::kPose);
    changing_.push_back(lifted.empty() ? landed : lifted);
  }
  kinds_.push_back(SwitchKind::kPose);  // after the last: nothing
  changing_.emplace_back();
  Enter(0);
}

void ControllerSequence::Enter(int index) {
  current_ = index;
  frames_held_ = 0;
  rising_.assign(contacts_[index].size(), false);
  scale_ = Eigen::VectorXd::Ones(contacts_[index].size());
}

bool ControllerSequence::Update(double time, const std::function<double(int body)>& fz,
                                double joint_error_sq) {
  if (finished()) return false;
  const std::vector<int>& contacts = contacts_[current_];
  const std::vector<int>& changing = changing_[current_];
  bool condition = false;
  switch (kinds_[current_]) {
    case SwitchKind::kLift:
      // the feet to lift: each one's W_c starts rising once it carries less than
      // ramp_lift_below, and keeps rising until the switch
      for (size_t c = 0; c < contacts.size(); ++c) {
        const bool lifting =
            std::find(changing.begin(), changing.end(), contacts[c]) != changing.end();
        if (lifting && fz(contacts[c]) < spec_.ramp_lift_below) rising_[c] = true;
      }
      condition = std::all_of(changing.begin(), changing.end(),
                              [&](int body) { return fz(body) < spec_.lift_force; });
      break;
    case SwitchKind::kLand:
      // the feet already down: their W_c start rising once a landing foot carries more than
      // ramp_land_above, and keep rising until the switch
      if (std::any_of(changing.begin(), changing.end(),
                      [&](int body) { return fz(body) > spec_.ramp_land_above; })) {
        std::fill(rising_.begin(), rising_.end(), true);
      }
      condition = std::all_of(changing.begin(), changing.end(),
                              [&](int body) { return fz(body) > spec_.land_force; });
      break;
    case SwitchKind::kPose:
      condition = joint_error_sq < spec_.joint_error;
      break;
  }
  for (size_t c = 0; c < contacts.size(); ++c) {
    if (rising_[c]) scale_[c] = std::min(scale_[c] * growth_, spec_.ramp_max);
  }
  // force conditions must hold for `frames` consecutive steps, the joint error once
  frames_held_ = condition ? frames_held_ + 1 : 0;
  const int needed = kinds_[current_] == SwitchKind::kPose ? 1 : spec_.frames;
  if (frames_held_ < needed) return false;
  switches_.push_back({time, current_, current_ + 1, kinds_[current_]});
  Enter(current_ + 1);
  return true;
}

}  // namespace hbal
