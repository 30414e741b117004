#include "render/offscreen_renderer.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "render/scene_decor.h"
#include "render_test_util.h"
#include "test_paths.h"

namespace hbal {
namespace {

using testing::Differs;
using testing::IsOrange;
using testing::IsRed;
using testing::IsSkin;
using testing::IsWhite;
using testing::Project;
using testing::SegmentDistance;

// small images keep the software renderer fast; the model's offscreen buffer is 640x480
constexpr int kWidth = 320;
constexpr int kHeight = 240;

Overlay Bare() {
  Overlay overlay;
  overlay.contact_forces = false;
  return overlay;
}

int CountOrange(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += IsOrange(image, x, y);
  }
  return n;
}

TEST(OffscreenRendererTest, UnknownCameraThrowsListingTheValidNames) {
  Robot robot = testing::UprightHumanoid();
  try {
    OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "top");
    FAIL() << "no error for an unknown camera";
  } catch (const Error& e) {
    const std::string message = e.what();
    for (const char* name : {"'top'", "side", "front", "free"}) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
}

TEST(OffscreenRendererTest, RenderingTheSameStateTwiceGivesTheSameBytes) {
  // the pixel-difference tests below rely on a deterministic software renderer
  Robot robot = testing::UprightHumanoid();
  OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "side");
  const Image first = renderer.Render(robot.data(), Overlay());
  const Image second = renderer.Render(robot.data(), Overlay());
  ASSERT_EQ(first.width, kWidth);
  ASSERT_EQ(first.height, kHeight);
  ASSERT_EQ(first.rgb.size(), 3u * kWidth * kHeight);
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST(OffscreenRendererTest, SideViewShowsTheRobotWhereTheCameraProjectsIt) {
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  OffscreenRenderer renderer(m, kWidth, kHeight, "side");
  const Image image = renderer.Render(d, Bare());

  // not a uniform image: the luminance spread is far above a blank frame's 0
  double mean = 0, square = 0;
  for (unsigned char c : image.rgb) mean += c, square += double(c) * c;
  mean /= image.rgb.size();
  EXPECT_GT(std::sqrt(square / image.rgb.size() - mean * mean), 20.0);

  // the head's centre projects onto skin-coloured pixels; this also checks that rows run
  // top to bottom (flipped, the point would land on the floor)
  const int head = mj_name2id(m, mjOBJ_GEOM, "head");
  const Eigen::Vector2d px =
      Project(m, d, "side", kWidth, kHeight, Eigen::Vector3d(d->geom_xpos + 3 * head));
  ASSERT_TRUE(px.x() >= 0 && px.x() < kWidth && px.y() >= 0 && px.y() < kHeight) << px;
  EXPECT_TRUE(IsSkin(image, int(px.x()), int(px.y()))) << px.transpose();
  // the sky above the head and the floor below the feet are not skin: the robot's pixels
  // differ from the background
  EXPECT_FALSE(IsSkin(image, int(px.x()), 2));
  EXPECT_FALSE(IsSkin(image, int(px.x()), kHeight - 3));
  // the chest box is 0.19 x 0.35 m seen from 3 m: a few hundred orange pixels at 320x240
  EXPECT_GT(CountOrange(image), 300);
}

TEST(OffscreenRendererTest, SideAndFrontCamerasFrameEveryBody) {
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  for (const char* camera : {"side", "front"}) {
    for (int b = 1; b < m->nbody; ++b) {
      const Eigen::Vector2d px =
          Project(m, d, camera, kWidth, kHeight, Eigen::Vector3d(d->xpos + 3 * b));
      // a 10 % margin keeps every body, not just its origin, inside the image
      EXPECT_TRUE(px.x() > 0.1 * kWidth && px.x() < 0.9 * kWidth && px.y() > 0.1 * kHeight &&
                  px.y() < 0.9 * kHeight)
          << camera << " " << mj_id2name(m, mjOBJ_BODY, b) << " at " << px.transpose();
    }
  }
  // seen from the front, the arms hang beside the chest: its centre is orange
  OffscreenRenderer front(m, kWidth, kHeight, "front");
  const Image image = front.Render(d, Bare());
  const int chest = mj_name2id(m, mjOBJ_GEOM, "chest");
  const Eigen::Vector2d px =
      Project(m, d, "front", kWidth, kHeight, Eigen::Vector3d(d->geom_xpos + 3 * chest));
  EXPECT_TRUE(IsOrange(image, int(px.x()), int(px.y()))) << px.transpose();
  EXPECT_GT(CountOrange(image), 300);
}

TEST(OffscreenRendererTest, NoCameraNamedTakesTheModelsSideCamera) {
  Robot robot = testing::UprightHumanoid();
  const SceneBuilder builder(robot.model(), "");
  EXPECT_EQ(builder.camera().type, mjCAMERA_FIXED);
  EXPECT_EQ(builder.camera().fixedcamid, mj_name2id(robot.model(), mjOBJ_CAMERA, "side"));
}

TEST(OffscreenRendererTest, AModelWithoutASideCameraGetsASideViewOfTheRobot) {
  // robot A with its cameras taken out, as most published models come
  std::ifstream file(testing::HumanoidPath());
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  for (size_t at = xml.find("<camera "); at != std::string::npos; at = xml.find("<camera ")) {
    xml.erase(at, xml.find("/>", at) + 2 - at);
  }
  Robot robot = Robot::FromXml(xml, testing::HumanoidPath());
  const mjModel* m = robot.model();
  ASSERT_EQ(m->ncam, 0);
  mj_resetDataKeyframe(m, robot.data(), mj_name2id(m, mjOBJ_KEY, "upright"));
  mj_forward(m, robot.data());
  const SceneBuilder builder(m, "");
  // tracking the pelvis from the left, 10° from above, twice the robot's 1.6 m height away
  // (its geoms' span at qpos0: 1.60-1.7 m with the sole boxes and the head's sphere)
  EXPECT_EQ(builder.camera().type, mjCAMERA_TRACKING);
  EXPECT_EQ(builder.camera().trackbodyid, mj_name2id(m, mjOBJ_BODY, "pelvis"));
  EXPECT_EQ(builder.camera().azimuth, 90);
  EXPECT_NEAR(builder.camera().distance, 3.3, 0.2);
  // the whole robot in the picture, the camera on its com: the chest's orange about the
  // middle (0.25 m above the com: 9 % of the image's height up), the head's skin inside it
  OffscreenRenderer renderer(m, kWidth, kHeight, "");
  const Image image = renderer.Render(robot.data(), Bare());
  double x_sum = 0, y_sum = 0;
  int count = 0, skin = 0, top = kHeight;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (IsOrange(image, x, y)) x_sum += x, y_sum += y, ++count;
      if (IsSkin(image, x, y)) ++skin, top = std::min(top, y);
    }
  }
  EXPECT_GT(count, 300);
  EXPECT_NEAR(x_sum / std::max(count, 1), kWidth / 2, 0.1 * kWidth);
  EXPECT_NEAR(y_sum / std::max(count, 1), kHeight / 2, 0.2 * kHeight);
  EXPECT_GT(skin, 50);
  EXPECT_GT(top, 0.05 * kHeight);  // the head's top is in the picture
}

TEST(OffscreenRendererTest, FreeCameraSeesTheRobot) {
  Robot robot = testing::UprightHumanoid();
  OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "free");
  EXPECT_GT(CountOrange(renderer.Render(robot.data(), Bare())), 300);
}

TEST(OffscreenRendererTest, PushArrowAddsRedPixelsAlongItsShaft) {
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  OffscreenRenderer renderer(m, kWidth, kHeight, "side");
  const Image before = renderer.Render(d, Bare());
  Overlay overlay = Bare();
  // a push from behind at chest height, ending 0.15 m behind the chest
  const Arrow push{Eigen::Vector3d(-0.65, 0, 1.15), Eigen::Vector3d(-0.15, 0, 1.15)};
  overlay.pushes.push_back(push);
  const Image after = renderer.Render(d, overlay);

  const Eigen::Vector2d a = Project(m, d, "side", kWidth, kHeight, push.from);
  const Eigen::Vector2d b = Project(m, d, "side", kWidth, kHeight, push.to);
  int near_changed = 0, near_red = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      // the 0.02 m shaft and 0.04 m head are under 4 px wide at 320x240 from 3 m: 6 px
      // around the projected segment holds the arrow; its shadow and mirror image fall
      // on the floor, far outside that band
      if (!Differs(before, after, x, y) || SegmentDistance({x, y}, a, b) > 6) continue;
      ++near_changed;
      near_red += IsRed(after, x, y);
    }
  }
  // 0.5 m long: about 40 px long, at least 2 px wide
  EXPECT_GT(near_changed, 60);
  // lit red: shading and anti-aliased edges may spoil a fifth of the pixels
  EXPECT_GT(near_red, 0.8 * near_changed) << near_red << " of " << near_changed;
}

TEST(OffscreenRendererTest, ContactForceLinesAddWhitePixelsAtTheFeet) {
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  ASSERT_GT(d->ncon, 0);
  OffscreenRenderer renderer(m, kWidth, kHeight, "front");
  const Image before = renderer.Render(d, Bare());
  const Image after = renderer.Render(d, Overlay());

  // projected line of each contact: the point and the point raised by its force
  const double scale = Overlay().force_scale;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lines;
  for (int i = 0; i < d->ncon; ++i) {
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    const Eigen::Vector3d p(d->contact[i].pos);
    const Eigen::Vector3d top = p + Eigen::Vector3d(0, 0, scale * f[0]);
    lines.emplace_back(Project(m, d, "front", kWidth, kHeight, p),
                       Project(m, d, "front", kWidth, kHeight, top));
  }
  int white = 0, near_white = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!Differs(before, after, x, y) || !IsWhite(after, x, y)) continue;
      ++white;
      double distance = 1e9;
      for (const auto& [p, q] : lines) distance = std::min(distance, SegmentDistance({x, y}, p, q));
      // lines are 3 px wide, and the force is nearly vertical (friction is 13 % of normal)
      near_white += distance <= 4;
    }
  }
  // 8 sole corners, 20-70 N each at 2 mm/N: lines of 3-10 px, partly inside the shoes
  EXPECT_GT(near_white, 30);
  // the new white pixels are where the lines project; the other changed pixels are the lines'
  // grey anti-aliased edges and their mirror image in the floor, never white
  EXPECT_GT(near_white, 0.9 * white) << near_white << " of " << white;
}

TEST(OffscreenRendererTest, TextOverlayChangesOnlyTheTopLeftCorner) {
  Robot robot = testing::UprightHumanoid();
  OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "side");
  const Image before = renderer.Render(robot.data(), Bare());
  Overlay overlay = Bare();
  overlay.text = "t = 0.40 s";
  const Image after = renderer.Render(robot.data(), overlay);
  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!Differs(before, after, x, y)) continue;
      // ten characters of the 150 % font: about 100 x 30 px with its backdrop
      (x < kWidth / 2 && y < kHeight / 4 ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 200);
  EXPECT_EQ(outside, 0);
}

TEST(OffscreenRendererTest, ImageLargerThanTheModelOffscreenSizeRenders) {
  // humanoid.xml sets offwidth 640, offheight 480; the renderer raises both on a copy
  Robot robot = testing::UprightHumanoid();
  ASSERT_LT(robot.model()->vis.global.offwidth, 800);
  OffscreenRenderer renderer(robot.model(), 800, 600, "side");
  const Image image = renderer.Render(robot.data(), Bare());
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  EXPECT_EQ(robot.model()->vis.global.offwidth, 640);  // the caller's model is untouched
  EXPECT_GT(CountOrange(image), 300 * 6);              // 6.25 x the pixels of 320x240
}

TEST(OffscreenRendererTest, RenderersCanBeMadeOneAfterAnother) {
  // each destructor frees its contexts; a leak or a stale context would break the next one
  Robot robot = testing::UprightHumanoid();
  for (int i = 0; i < 3; ++i) {
    OffscreenRenderer renderer(robot.model(), kWidth, kHeight, i % 2 ? "front" : "side");
    EXPECT_GT(CountOrange(renderer.Render(robot.data(), Bare())), 300) << "renderer " << i;
  }
}

TEST(OffscreenRendererTest, TwoLiveRenderersEachGiveTheirOwnImage) {
  // each Render makes its own osmesa context current; one renderer alone is the reference
  Robot robot = testing::UprightHumanoid();
  Image side_alone;
  {
    OffscreenRenderer side(robot.model(), kWidth, kHeight, "side");
    side_alone = side.Render(robot.data(), Overlay());
  }
  OffscreenRenderer side(robot.model(), kWidth, kHeight, "side");
  OffscreenRenderer front(robot.model(), kWidth, kHeight, "front");
  const Image front_image = front.Render(robot.data(), Overlay());
  EXPECT_EQ(side.Render(robot.data(), Overlay()).rgb, side_alone.rgb);
  EXPECT_NE(front_image.rgb, side_alone.rgb);
}

TEST(SceneDecorTest, AddArrowRefusesAFullScene) {
  Robot robot = testing::UprightHumanoid();
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(robot.model(), &scn, 1);
  EXPECT_TRUE(AddArrow({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, &scn));
  EXPECT_FALSE(AddArrow({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, &scn));
  EXPECT_EQ(scn.ngeom, 1);
  EXPECT_EQ(scn.geoms[0].type, mjGEOM_ARROW);
  mjv_freeScene(&scn);
}

}  // namespace
}  // namespace hbal

namespace hbal {
namespace {

// the robot moves in the picture: the right arm raised forward draws the hand where the camera
// projects its new position, where there was no hand before (the side camera follows the com, so
// projections use the camera pose of each state; the left hand hides behind the old place)
TEST(OffscreenRendererTest, RobotPixelsMoveWhenTheRobotDoes) {
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  OffscreenRenderer renderer(m, kWidth, kHeight, "side");
  const int hand = mj_name2id(m, mjOBJ_BODY, "right_hand");
  const Eigen::Vector3d hand_before(d->xipos + 3 * hand);
  const Image before = renderer.Render(d, Bare());
  const Eigen::Vector2d old_px = Project(m, d, "side", kWidth, kHeight, hand_before);
  const int joint = mj_name2id(m, mjOBJ_JOINT, "right_shoulder_pitch");
  d->qpos[m->jnt_qposadr[joint]] = -1.4;  // forward, near horizontal
  mj_forward(m, d);
  const Image after = renderer.Render(d, Bare());
  const Eigen::Vector2d new_px =
      Project(m, d, "side", kWidth, kHeight, Eigen::Vector3d(d->xipos + 3 * hand));
  // the hand moves by tens of pixels in a 320 x 240 image
  ASSERT_GT((new_px - old_px).norm(), 30);
  EXPECT_TRUE(IsSkin(before, int(old_px.x()), int(old_px.y()))) << old_px.transpose();
  EXPECT_TRUE(IsSkin(after, int(new_px.x()), int(new_px.y()))) << new_px.transpose();
  EXPECT_FALSE(IsSkin(before, int(new_px.x()), int(new_px.y()))) << new_px.transpose();
}

}  // namespace
}  // namespace hbal
