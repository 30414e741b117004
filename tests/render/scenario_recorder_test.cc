// the pictures of a run: snapshots at their interval named by their time, the filmstrip, and the
// video's frames, each rendered only when due.
#include "render/scenario_recorder.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/png_io.h"
#include "render_test_util.h"
#include "temp_dir.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

// the names of the files under folder, relative to it
std::set<std::string> Files(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) names.insert(fs::relative(entry.path(), folder).string());
  }
  return names;
}

// the recorder stepped as a run steps it: 1 ms steps from 0 to duration, the time accumulated
// like mjData.time (so 0.05 is 0.05000000000000003: the half-step slack decides)
RecorderOutput Record(const Robot& robot, const RenderSpec& spec, const std::string& folder,
                      double duration) {
  ScenarioRecorder recorder(robot.model(), spec, folder, 1e-3);
  double time = 0;
  const long steps = std::lround(duration / 1e-3);
  for (long i = 0; i <= steps; ++i) {
    recorder.OnStep(time, robot.model(), robot.data(), {});
    time += 1e-3;
  }
  return recorder.Finish();
}

TEST(ScenarioRecorderTest, SnapshotsAtTheirIntervalNamedByTime) {
  const Robot robot = testing::UprightHumanoid();
  const testing::ScopedTempDir folder("recorder");
  RenderSpec spec;
  spec.snapshot_every = 0.05;
  spec.width = 160;
  spec.height = 120;
  spec.video = false;
  const RecorderOutput out = Record(robot, spec, folder.path(), 0.12);
  // t = 0, 0.05, 0.10 within 0.12 s: three snapshots, each its own render
  ASSERT_EQ(out.snapshots.size(), 3u);
  EXPECT_EQ(out.rendered_frames, 3);
  EXPECT_EQ(out.snapshots[0], folder.File("snapshots/t_00.00.png"));
  EXPECT_EQ(out.snapshots[1], folder.File("snapshots/t_00.05.png"));
  EXPECT_EQ(out.snapshots[2], folder.File("snapshots/t_00.10.png"));
  EXPECT_EQ(out.filmstrip, folder.File("filmstrip.png"));
  EXPECT_TRUE(out.video.empty());
  // exactly those files, and no temporary beside them
  EXPECT_EQ(Files(folder.path()),
            (std::set<std::string>{"filmstrip.png", "snapshots/t_00.00.png",
                                   "snapshots/t_00.05.png", "snapshots/t_00.10.png"}));
  // a snapshot is the full-size render
  const Image snapshot = ReadPng(out.snapshots[1]);
  EXPECT_EQ(snapshot.width, 160);
  EXPECT_EQ(snapshot.height, 120);
}

TEST(ScenarioRecorderTest, VideoFramesAndSnapshotsShareRendersWhenTheyCoincide) {
  const Robot robot = testing::UprightHumanoid();
  const testing::ScopedTempDir folder("recorder");
  RenderSpec spec;
  spec.snapshot_every = 0.05;
  spec.width = 160;
  spec.height = 120;
  spec.video = true;
  spec.fps = 30;
  const RecorderOutput out = Record(robot, spec, folder.path(), 0.1);
  // frames due at k/30 s: the steps 0, 0.033, 0.067, 0.1 (the first step within half a step
  // of each); snapshots at 0, 0.05, 0.1. 0 and 0.1 serve both: five renders
  EXPECT_EQ(out.rendered_frames, 5);
  EXPECT_EQ(out.snapshots.size(), 3u);
  EXPECT_EQ(out.video, folder.File("video.mp4"));
  ASSERT_TRUE(fs::exists(out.video));
  EXPECT_GT(fs::file_size(out.video), 0u);
}

TEST(ScenarioRecorderTest, HalfSizeAveragesTwoByTwo) {
  Image image{4, 2, std::vector<unsigned char>(3 * 8, 0)};
  // the left 2 x 2 block: 0, 10, 20, 31 in red; its mean 15.25 rounds to 15
  const int values[4] = {0, 10, 20, 31};
  for (int i = 0; i < 4; ++i) image.rgb[image.Offset(i % 2, i / 2)] = values[i];
  image.rgb[image.Offset(3, 1) + 2] = 255;  // one blue pixel in the right block: 63.75 → 64
  const Image half = HalfSize(image);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_EQ(half.rgb[0], 15);
  EXPECT_EQ(half.rgb[half.Offset(1, 0) + 2], 64);
}

}  // namespace
}  // namespace hbal
