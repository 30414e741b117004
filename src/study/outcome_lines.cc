#include "study/outcome_lines.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "scenario/report.h"

namespace hbal {
namespace {

// printf into a string
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof(text), format, args);
  va_end(args);
  return text;
}

// the model's bounds on the actuators' forces that the controllers held, the first few
std::string TorqueBoundsLine(const RunResult& r) {
  std::string active = r.torque_bounds.empty() ? " none" : "";
  for (size_t i = 0; i < r.torque_bounds.size() && i < 4; ++i) {
    const TorqueBoundEvent& e = r.torque_bounds[i];
    active += Format("%s %s %s %.4g from %.3f s (%.3f s)", i ? "," : "", e.actuator.c_str(),
                     e.upper ? "upper" : "lower", e.bound, e.first_time, e.seconds);
  }
  if (r.torque_bounds.size() > 4) {
    active += ", " + std::to_string(r.torque_bounds.size() - 4) + " more";
  }
  return Format("  torque bounds of %d actuators, held at one:%s", r.bounded_actuators,
                active.c_str());
}

// the unmodelled joint-limit forces, the first few in the order they were reached
std::string JointLimitsLine(const RunResult& r) {
  std::string limits = r.joint_limits.empty() ? " none" : "";
  for (size_t i = 0; i < r.joint_limits.size() && i < 4; ++i) {
    const JointLimitEvent& e = r.joint_limits[i];
    limits += Format("%s %s from %.3f s (%.3f s, %.0f N·m)", i ? "," : "", e.joint.c_str(),
                     e.first_time, e.seconds, e.max_torque);
  }
  if (r.joint_limits.size() > 4) {
    limits += ", " + std::to_string(r.joint_limits.size() - 4) + " more";
  }
  return "  joint limits reached while controlled:" + limits;
}

std::string CapturePointLine(const RunResult& r) {
  std::string line = Format("  capture point: closest to the support polygon's edge %.1f mm %s "
                            "at %.3f s",
                            1e3 * std::abs(r.capture_margin_min),
                            r.capture_margin_min < 0 ? "outside" : "inside",
                            r.capture_margin_min_time);
  if (r.capture_outside_time >= 0) {
    return line + Format("; first outside at %.3f s", r.capture_outside_time);
  }
  return line + "; never outside";
}

}  // namespace

std::vector<std::string> OutcomeLines(const RunOutcome& outcome) {
  const RunResult& r = outcome.result;
  std::vector<std::string> lines;
  lines.push_back(outcome.name + ": " + (outcome.passed ? "passed" : "FAILED"));
  if (!r.contacts_found.empty()) lines.push_back("  contacts found: " + r.contacts_found);
  if (r.fell) lines.push_back(Format("  fell at %.3f s: %s", r.fall_time, r.fall_reason.c_str()));
  for (const ExpectationResult& e : outcome.expectations) {
    lines.push_back(Format("  %-16s %-4s value %.6g, limit %.6g", e.name.c_str(),
                           e.passed ? "ok" : "FAIL", e.value, e.limit));
  }
  lines.push_back(Format("  qp solves %d, failed %d; control %.0f us, mj_step %.0f us (medians); "
                         "realtime factor %.3f",
                         r.solves, r.failed_solves, r.timing.control_us.Median(),
                         r.timing.step_us.Median(),
                         r.timing.wall_seconds > 0 ? r.simulated / r.timing.wall_seconds : 0.0));
  const SolverCheckResult& c = r.solver_check;
  if (!c.us.empty()) {
    lines.push_back(Format("  %s on %zu of them: %.0f us median, %d failed, objectives agree to "
                           "%.1e",
                           c.solvers.size() == 1 ? c.solvers[0].c_str() : "the other backend",
                           c.us.size(), Median(c.us), c.failed, c.max_objective_difference));
  }
  lines.push_back(JointLimitsLine(r));
  lines.push_back(Format("  largest torque while controlled: %.1f N·m at %s, %.3f s", r.torque_max,
                         r.torque_max_actuator.c_str(), r.torque_max_time));
  if (!r.motors_made.empty()) {
    lines.push_back(Format("  servos made motors (actuators: torque): %zu", r.motors_made.size()));
  }
  if (r.bounded_actuators > 0) lines.push_back(TorqueBoundsLine(r));
  lines.push_back(CapturePointLine(r));
  for (const PushBound& bound : r.push_bounds) {
    if (!bound.bound_force) continue;
    // %.4g past a billion newtons: a push of 1e308 N is not 309 digits
    const bool huge = bound.force >= 1e9;
    lines.push_back(huge ? Format("  push at %s: %.4g N, ankle-strategy bound %.1f N (%.4g of it)",
                                  bound.body.c_str(), bound.force, *bound.bound_force,
                                  bound.force / *bound.bound_force)
                         : Format("  push at %s: %.0f N, ankle-strategy bound %.1f N (%.2f of it)",
                                  bound.body.c_str(), bound.force, *bound.bound_force,
                                  bound.force / *bound.bound_force));
  }
  return lines;
}

}  // namespace hbal
