// the ankle-strategy limit of a push: how hard a horizontal push a standing robot can take
// before its centre of mass passes over the edge of its support polygon.
#ifndef HBAL_MODEL_TIP_BOUND_H_
#define HBAL_MODEL_TIP_BOUND_H_

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace hbal {

// the robot taken as one rigid body at qpos, pivoting on the support polygon's edge ahead of the
// push: the centre of pressure on that edge from the push's start, which is the most an ankle
// strategy can do (moving the upper body, a hip strategy, can do more). it survives while the
// com stays behind the edge; after the push, by its energy about the edge.
struct TipBound {
  double impulse = 0;        // largest instantaneous impulse, N·s: sqrt(2 J E) / lever
  double force = 0;          // largest force held for the duration, N
  double edge_distance = 0;  // com to the pivot edge, horizontally, m
  double lever = 0;          // height of the push point over the pivot, m
  double inertia = 0;        // J about the pivot edge, kg·m²
  double barrier = 0;        // E: the potential energy that lifts the com over the edge, J
};

// push at `point` in body's frame (its com when empty), along the horizontal `direction`
// (world, normalised here), held for `duration` s; throws Error when the com is outside the
// support polygon. uses d as scratch. the pivot is integrated by rk4 in steps of at most
// max_step s (100 at least, 10⁶ at most): a human-sized robot pivots on a time scale sqrt(J / (m g ρ)) of
// ~0.3 s, so at 1 ms the force found moves by less than its bisection's 1e-9 relative tolerance
TipBound ComputeTipBound(const mjModel* m, mjData* d, const Eigen::VectorXd& qpos,
                         const std::vector<int>& contact_bodies, int body,
                         const std::optional<Eigen::Vector3d>& point,
                         const Eigen::Vector2d& direction, double duration,
                         double max_step = 1e-3);

}  // namespace hbal

#endif  // HBAL_MODEL_TIP_BOUND_H_
