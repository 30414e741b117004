// the renderer's pictures against a frame of the renderer before issue 21 (4x multisampled, one
// thread): tests/render/reference_frame.png, the humanoid at upright after mj_forward seen by
// the side camera at 320 x 240 with a 200 N push arrow at the right shoulder, the contact-force
// lines and the time text, made by the old OffscreenRenderer::Render from this state.
// what changed on purpose: no multisampling (2.5x cheaper in software, docs/speed.md), so the
// pixels along edges are no longer blended with the background; and a 1024 shadow map instead of
// the model's 2048 (~10 % of a frame's cpu), so the shadows' edges move by a pixel in places;
// and the floor drawn as 40 x 40 quads instead of 200 x 200 (~40 % of a frame's cpu), which moves
// only its specular highlights (a few pixels by 1-2 levels: none of the figures below changed).
// every other pixel is the same.
#include <algorithm>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "render/offscreen_renderer.h"
#include "render/png_io.h"
#include "render_test_util.h"

namespace hbal {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// the reference's state and overlay
Overlay ReferenceOverlay(const mjModel* m, const mjData* d) {
  Overlay overlay;
  overlay.text = "t = 0.15 s";
  const int chest = mj_name2id(m, mjOBJ_BODY, "chest");
  const Eigen::Vector3d point =
      Eigen::Vector3d(d->xpos + 3 * chest) + Eigen::Vector3d(0, -0.17, 0.325);
  overlay.pushes.push_back({point - 0.002 * Eigen::Vector3d(200, 0, 0), point});
  return overlay;
}

// the largest channel difference of pixel (x, y)
int Difference(const Image& a, const Image& b, int x, int y) {
  const std::size_t o = a.Offset(x, y);
  int most = 0;
  for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a.rgb[o + c]) - b.rgb[o + c]));
  return most;
}

// whether pixel (x, y) of a lies outside the colours around (x, y) in b (its 3 x 3 neighbourhood,
// per channel) by more than slack: an edge moved by a pixel, or blended, stays inside; a line,
// arrow, shadow or letter that is missing, added or displaced does not
bool OutsideNeighbourhood(const Image& a, const Image& b, int x, int y, int slack) {
  const std::size_t p = a.Offset(x, y);
  for (int c = 0; c < 3; ++c) {
    int low = 255, high = 0;
    for (int v = std::max(0, y - 1); v <= std::min(b.height - 1, y + 1); ++v) {
      for (int u = std::max(0, x - 1); u <= std::min(b.width - 1, x + 1); ++u) {
        low = std::min(low, int(b.rgb[b.Offset(u, v) + c]));
        high = std::max(high, int(b.rgb[b.Offset(u, v) + c]));
      }
    }
    if (a.rgb[p + c] < low - slack || a.rgb[p + c] > high + slack) return true;
  }
  return false;
}

TEST(ReferenceFrameTest, OnlyTheEdgesDifferFromTheOldRenderersFrame) {
  Robot robot = testing::UprightHumanoid();
  const Image reference = ReadPng(testing::RepoPath("tests/render/reference_frame.png"));
  ASSERT_EQ(reference.width, kWidth);
  ASSERT_EQ(reference.height, kHeight);
  OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "side");
  Overlay overlay = ReferenceOverlay(robot.model(), robot.data());
  const Image image = renderer.Render(robot.data(), overlay);
  long differ = 0, far = 0, outside = 0;
  double sum = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int d = Difference(image, reference, x, y);
      sum += d;
      differ += d > 0;
      far += d > 32;
      // 32 levels: a lit edge a pixel over meets shading beyond the 3 x 3 colours
      outside += OutsideNeighbourhood(image, reference, x, y, 32) ||
                 OutsideNeighbourhood(reference, image, x, y, 32);
    }
  }
  const double pixels = double(kWidth) * kHeight;
  std::printf("differ %.4f, by more than 32 levels %.4f, outside %ld, mean %.3f\n",
              differ / pixels, far / pixels, outside, sum / pixels);
  // measured: 2.0 % of the pixels differ, 0.40 % by more than 32 levels, 5 outside their
  // neighbourhood, a mean difference of 0.33 levels (with the 2048 shadow map: 2.0 %, 0.38 %, 5,
  // 0.31; a 512 one: 2.0 %, 0.42 %, 7, 0.34). without the push arrow 116 pixels are outside,
  // without the contact-force lines 121: 20 catches a missing line, arrow or shadow
  EXPECT_LT(differ / pixels, 0.04);
  EXPECT_LT(far / pixels, 0.008);
  EXPECT_LT(outside, 20);
  EXPECT_LT(sum / pixels, 0.6);
}

}  // namespace
}  // namespace hbal
