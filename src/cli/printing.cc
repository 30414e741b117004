#include "cli/printing.h"

#include <cmath>
#include <cstdio>

#include "scenario/report.h"

namespace hbal {
namespace {

// the model's bounds on the actuators' forces that the controllers held, the first few
void PrintTorqueBounds(const RunResult& r) {
  std::string active = r.torque_bounds.empty() ? " none" : "";
  for (size_t i = 0; i < r.torque_bounds.size() && i < 4; ++i) {
    const TorqueBoundEvent& e = r.torque_bounds[i];
    char text[160];
    std::snprintf(text, sizeof(text), "%s %s %s %.4g from %.3f s (%.3f s)", i ? "," : "",
                  e.actuator.c_str(), e.upper ? "upper" : "lower", e.bound, e.first_time,
                  e.seconds);
    active += text;
  }
  if (r.torque_bounds.size() > 4) {
    active += ", " + std::to_string(r.torque_bounds.size() - 4) + " more";
  }
  std::printf("  torque bounds of %d actuators, held at one:%s\n", r.bounded_actuators,
              active.c_str());
}

}  // namespace

void PrintOutcome(const RunOutcome& outcome) {
  const RunResult& r = outcome.result;
  std::printf("%s: %s\n", outcome.name.c_str(), outcome.passed ? "passed" : "FAILED");
  if (!r.contacts_found.empty()) std::printf("  contacts found: %s\n", r.contacts_found.c_str());
  if (r.fell) std::printf("  fell at %.3f s: %s\n", r.fall_time, r.fall_reason.c_str());
  for (const ExpectationResult& e : outcome.expectations) {
    std::printf("  %-16s %-4s value %.6g, limit %.6g\n", e.name.c_str(),
                e.passed ? "ok" : "FAIL", e.value, e.limit);
  }
  std::printf("  qp solves %d, failed %d; control %.0f us, mj_step %.0f us (medians); "
              "realtime factor %.3f\n",
              r.solves, r.failed_solves, r.timing.control_us.Median(), r.timing.step_us.Median(),
              r.timing.wall_seconds > 0 ? r.simulated / r.timing.wall_seconds : 0.0);
  const SolverCheckResult& c = r.solver_check;
  if (!c.us.empty()) {
    std::printf("  %s on %zu of them: %.0f us median, %d failed, objectives agree to %.1e\n",
                c.solvers.size() == 1 ? c.solvers[0].c_str() : "the other backend", c.us.size(),
                Median(c.us), c.failed, c.max_objective_difference);
  }
  // the unmodelled joint-limit forces, the first few in the order they were reached
  std::string limits = r.joint_limits.empty() ? " none" : "";
  for (size_t i = 0; i < r.joint_limits.size() && i < 4; ++i) {
    const JointLimitEvent& e = r.joint_limits[i];
    char text[128];
    std::snprintf(text, sizeof(text), "%s %s from %.3f s (%.3f s, %.0f N·m)", i ? "," : "",
                  e.joint.c_str(), e.first_time, e.seconds, e.max_torque);
    limits += text;
  }
  if (r.joint_limits.size() > 4) {
    limits += ", " + std::to_string(r.joint_limits.size() - 4) + " more";
  }
  std::printf("  joint limits reached while controlled:%s\n", limits.c_str());
  std::printf("  largest torque while controlled: %.1f N·m at %s, %.3f s\n", r.torque_max,
              r.torque_max_actuator.c_str(), r.torque_max_time);
  if (!r.motors_made.empty()) {
    std::printf("  servos made motors (actuators: torque): %zu\n", r.motors_made.size());
  }
  if (r.bounded_actuators > 0) PrintTorqueBounds(r);
  std::printf("  capture point: closest to the support polygon's edge %.1f mm %s at %.3f s",
              1e3 * std::abs(r.capture_margin_min),
              r.capture_margin_min < 0 ? "outside" : "inside", r.capture_margin_min_time);
  if (r.capture_outside_time >= 0) {
    std::printf("; first outside at %.3f s\n", r.capture_outside_time);
  } else {
    std::printf("; never outside\n");
  }
  for (size_t i = 0; i < r.push_bounds.size(); ++i) {
    const PushBound& bound = r.push_bounds[i];
    if (!bound.bound_force) continue;
    // %.4g past a billion newtons: a push of 1e308 N is not 309 digits
    const bool huge = bound.force >= 1e9;
    std::printf(huge ? "  push at %s: %.4g N, ankle-strategy bound %.1f N (%.4g of it)\n"
                     : "  push at %s: %.0f N, ankle-strategy bound %.1f N (%.2f of it)\n",
                bound.body.c_str(), bound.force, *bound.bound_force,
                bound.force / *bound.bound_force);
  }
  std::printf("  output in %s\n", outcome.out.c_str());
}

bool PrintCheckTable(const std::vector<RunOutcome>& outcomes) {
  std::printf("%-28s %-7s %-5s %9s %9s %8s %7s %9s\n", "scenario", "result", "fell", "q_max",
              "final_q", "tilt", "failed", "realtime");
  bool all = true;
  for (const RunOutcome& o : outcomes) {
    const RunResult& r = o.result;
    std::printf("%-28s %-7s %-5s %9.4g %9.4g %8.4f %7d %9.3f\n", o.name.c_str(),
                o.passed ? "passed" : "FAILED", r.fell ? "yes" : "no", r.q_max, r.final_q,
                r.foot_tilt_max, r.failed_solves,
                r.timing.wall_seconds > 0 ? r.simulated / r.timing.wall_seconds : 0.0);
    for (const ExpectationResult& e : o.expectations) {
      if (!e.passed) {
        std::printf("  %s: %s = %.6g, limit %.6g\n", o.name.c_str(), e.name.c_str(), e.value,
                    e.limit);
      }
    }
    all = all && o.passed;
  }
  return all;
}

std::string TimeOrDash(double seconds) {
  if (seconds < 0) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", seconds);
  return text;
}

}  // namespace hbal
