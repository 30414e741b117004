// helpers of the render tests: the humanoid at a keyframe, camera projection, pixel tests.
#ifndef HBAL_TESTS_RENDER_RENDER_TEST_UTIL_H_
#define HBAL_TESTS_RENDER_RENDER_TEST_UTIL_H_

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "model/robot.h"
#include "render/image.h"
#include "test_paths.h"

namespace hbal::testing {

// the humanoid in robot.data() at keyframe `upright`, after mj_forward
inline Robot UprightHumanoid() {
  Robot robot = Robot::Load(HumanoidPath());
  const int key = mj_name2id(robot.model(), mjOBJ_KEY, "upright");
  mj_resetDataKeyframe(robot.model(), robot.data(), key);
  mj_forward(robot.model(), robot.data());
  return robot;
}

// pixel (x right, y down from the top) of a world point seen by fixed camera `camera`
// in an image of width x height; mujoco's camera looks along -z with y up
inline Eigen::Vector2d Project(const mjModel* m, const mjData* d, const std::string& camera,
                               int width, int height, const Eigen::Vector3d& point) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  const Eigen::Vector3d eye(d->cam_xpos + 3 * id);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> axes(d->cam_xmat + 9 * id);
  const Eigen::Vector3d p = axes.transpose() * (point - eye);
  const double f = 0.5 * height / std::tan(0.5 * m->cam_fovy[id] * M_PI / 180.0);
  return {0.5 * width + f * p.x() / -p.z(), 0.5 * height - f * p.y() / -p.z()};
}

// distance of pixel q from the segment a-b
inline double SegmentDistance(const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (q - (a + t * ab)).norm();
}

inline bool Differs(const Image& a, const Image& b, int x, int y) {
  const std::size_t o = a.Offset(x, y);
  return a.rgb[o] != b.rgb[o] || a.rgb[o + 1] != b.rgb[o + 1] || a.rgb[o + 2] != b.rgb[o + 2];
}
inline bool IsRed(const Image& a, int x, int y) {
  const unsigned char* p = &a.rgb[a.Offset(x, y)];
  return p[0] > 100 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
}
inline bool IsWhite(const Image& a, int x, int y) {
  const unsigned char* p = &a.rgb[a.Offset(x, y)];
  return std::min({p[0], p[1], p[2]}) > 180;
}
// the trunk material is orange (0.9 0.5 0.15): red > green > blue with a clear gap
inline bool IsOrange(const Image& a, int x, int y) {
  const unsigned char* p = &a.rgb[a.Offset(x, y)];
  return p[0] > p[1] + 30 && p[1] > p[2] + 30;
}
// the head material is skin (0.95 0.78 0.62): bright, red > green > blue
inline bool IsSkin(const Image& a, int x, int y) {
  const unsigned char* p = &a.rgb[a.Offset(x, y)];
  return p[0] > 150 && p[0] > p[1] + 10 && p[1] > p[2] + 10;
}

}  // namespace hbal::testing

#endif  // HBAL_TESTS_RENDER_RENDER_TEST_UTIL_H_
