// the paper's controller parameters (IV-C), all defaults in one place.
#ifndef HBAL_CONTROL_CONTROL_DEFAULTS_H_
#define HBAL_CONTROL_CONTROL_DEFAULTS_H_

#include <limits>
#include <vector>

namespace hbal {

struct ControlParameters {
  double q_weight = 100;         // Q diagonal for q
  double qdot_weight = 1e-3;     // Q diagonal for q̇
  double r_weight = 1e-2;        // R diagonal
  // per mode, one entry each, in place of the scalar above when not empty
  std::vector<double> q_weights, qdot_weights, r_weights;
  double kp = 16;                // eq. (31), 1/s²
  double kd = 8;                 // eq. (31), 1/s
  double w_u = 1;                // W_u, eq. (30)
  double w_a = 1;                // W_a, eq. (32)
  double w_tau = 0;              // W_τ, eq. (29)
  double w_c = 1e-3;             // W_c, eq. (29)
  double friction = 1;           // μ of the friction pyramid
  double torque_limit = std::numeric_limits<double>::infinity();  // |τ| bound, N·m
  double observer_poles[2] = {-40, -60};  // continuous-time observer poles, 1/s
};

}  // namespace hbal

#endif  // HBAL_CONTROL_CONTROL_DEFAULTS_H_
