// the render threads: the same pictures as drawing inline, in submission order, whatever the
// number of threads; their errors reach the caller.
#include "render/render_thread.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "render_test_util.h"

namespace hbal {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr int kFrames = 7;

// state i: the right arm raised by 0.2 i rad, after mj_forward; its time text
void Pose(Robot& robot, int i) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "upright"));
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "right_shoulder_pitch")]] = -0.2 * i;
  mj_forward(m, d);
}
Overlay Text(int i) {
  Overlay overlay;
  overlay.text = "frame " + std::to_string(i);
  return overlay;
}

struct Sunk {
  std::vector<long> sequence;
  std::vector<Image> images;
};

Sunk DrawOnThreads(Robot& robot, int threads) {
  Sunk sunk;
  RenderThread render(
      robot.model(), kWidth, kHeight, "side",
      [&sunk](const FrameJob& job) {
        sunk.sequence.push_back(job.sequence);
        sunk.images.push_back(job.image);
      },
      threads, 2 * threads);
  for (int i = 0; i < kFrames; ++i) {
    Pose(robot, i);
    FrameJob* job = render.Acquire();
    render.builder().Update(robot.data(), Text(i), &job->scene);
    render.Submit(job);
  }
  render.Finish();
  return sunk;
}

TEST(RenderThreadTest, SameBytesAsDrawnInlineWhateverTheThreads) {
  Robot robot = testing::UprightHumanoid();
  std::vector<Image> inline_images;
  {
    OffscreenRenderer renderer(robot.model(), kWidth, kHeight, "side");
    for (int i = 0; i < kFrames; ++i) {
      Pose(robot, i);
      inline_images.push_back(renderer.Render(robot.data(), Text(i)));
    }
  }
  // the frames differ from each other: a mix-up of their order would show
  for (int i = 1; i < kFrames; ++i) EXPECT_NE(inline_images[i].rgb, inline_images[0].rgb) << i;
  for (int threads : {1, 2, 3}) {
    const Sunk sunk = DrawOnThreads(robot, threads);
    ASSERT_EQ(sunk.images.size(), static_cast<std::size_t>(kFrames)) << threads;
    for (int i = 0; i < kFrames; ++i) {
      EXPECT_EQ(sunk.sequence[i], i) << threads << " threads";
      EXPECT_EQ(sunk.images[i].width, kWidth);
      EXPECT_EQ(sunk.images[i].rgb, inline_images[i].rgb) << "frame " << i << ", " << threads
                                                          << " threads";
    }
  }
}

TEST(RenderThreadTest, SinkErrorReachesTheCaller) {
  Robot robot = testing::UprightHumanoid();
  int sunk = 0;
  RenderThread render(
      robot.model(), kWidth, kHeight, "side",
      [&sunk](const FrameJob&) {
        if (++sunk == 2) throw Error("disk full");
      },
      2, 2);
  bool thrown = false;
  try {
    // with two slots the third Acquire waits for a sunk frame: by the tenth the error is there
    for (int i = 0; i < 10; ++i) {
      FrameJob* job = render.Acquire();
      render.builder().Update(robot.data(), Overlay(), &job->scene);
      render.Submit(job);
    }
    render.Finish();
  } catch (const Error& e) {
    thrown = true;
    EXPECT_EQ(std::string(e.what()), "disk full");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(sunk, 2);  // nothing is sunk after the error
}

TEST(RenderThreadTest, UnknownCameraThrowsFromTheConstructor) {
  Robot robot = testing::UprightHumanoid();
  EXPECT_THROW(RenderThread(robot.model(), kWidth, kHeight, "top", [](const FrameJob&) {}),
               Error);
}

TEST(RenderThreadTest, RendererSetUpErrorComesFromFinish) {
  // the renderers are made on their threads while the caller goes on: a size no renderer takes
  // is not thrown by the constructor but by Finish (or an Acquire after the threads failed)
  Robot robot = testing::UprightHumanoid();
  RenderThread render(robot.model(), 0, kHeight, "side", [](const FrameJob&) {});
  try {
    render.Finish();
    ADD_FAILURE() << "Finish did not throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("image size 0x"), std::string::npos) << e.what();
  }
}

TEST(RenderThreadTest, DestroyedWithFramesInFlightStops) {
  // the frames still queued are dropped; the test is that this returns (and frees the contexts)
  Robot robot = testing::UprightHumanoid();
  int sunk = 0;
  {
    RenderThread render(robot.model(), kWidth, kHeight, "side",
                        [&sunk](const FrameJob&) { ++sunk; }, 2, 4);
    for (int i = 0; i < 4; ++i) {
      FrameJob* job = render.Acquire();
      render.builder().Update(robot.data(), Overlay(), &job->scene);
      render.Submit(job);
    }
  }
  EXPECT_LE(sunk, 4);
}

}  // namespace
}  // namespace hbal
