// the pictures of a run: snapshots at their interval named by their time, the filmstrip, and the
// video's frames, each rendered only when due.
#include "render/scenario_recorder.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/png_io.h"
#include "render_test_util.h"
#include "scenario/simulation.h"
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
RecorderOutput Record(Robot& robot, const RenderSpec& spec, const std::string& folder,
                      double duration, int render_threads = 2) {
  ScenarioRecorder recorder(robot.model(), spec, folder, 1e-3, nullptr, render_threads);
  double time = 0;
  const long steps = std::lround(duration / 1e-3);
  for (long i = 0; i <= steps; ++i) {
    recorder.OnStep(time, robot.model(), robot.data(), {});
    time += 1e-3;
  }
  return recorder.Finish();
}

TEST(ScenarioRecorderTest, SnapshotsAtTheirIntervalNamedByTime) {
  Robot robot = testing::UprightHumanoid();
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
  Robot robot = testing::UprightHumanoid();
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

// the file's bytes, empty when it cannot be read
std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ScenarioRecorderTest, RenderThreadsWriteTheSameFilesAsDrawingInline) {
  // the arm moves from step to step, so each snapshot differs and a mix-up would show
  Robot robot = testing::UprightHumanoid();
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const int shoulder = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "right_shoulder_pitch")];
  RenderSpec spec;
  spec.snapshot_every = 0.02;
  spec.width = 160;
  spec.height = 120;
  spec.video = false;
  std::vector<std::set<std::string>> names;
  std::vector<std::vector<std::string>> bytes;
  for (int threads : {0, 1, 2}) {
    const testing::ScopedTempDir folder("recorder");
    {
      ScenarioRecorder recorder(m, spec, folder.path(), 1e-3, nullptr, threads);
      double time = 0;
      for (int i = 0; i <= 100; ++i) {
        mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "upright"));
        d->qpos[shoulder] = -0.01 * i;
        mj_forward(m, d);
        recorder.OnStep(time, m, d, {});
        time += 1e-3;
      }
      const RecorderOutput out = recorder.Finish();
      EXPECT_EQ(out.snapshots.size(), 6u) << threads;
      EXPECT_EQ(out.rendered_frames, 6) << threads;
    }
    names.push_back(Files(folder.path()));
    bytes.emplace_back();
    for (const std::string& name : names.back()) bytes.back().push_back(Bytes(folder.File(name)));
  }
  ASSERT_EQ(bytes[0].size(), 7u);  // six snapshots and the filmstrip
  EXPECT_NE(bytes[0][0], bytes[0][1]);
  for (int i = 1; i < 3; ++i) {
    EXPECT_EQ(names[i], names[0]) << i;
    EXPECT_EQ(bytes[i], bytes[0]) << "render threads " << i;
  }
}

TEST(ScenarioRecorderTest, TheRunsNumbersDoNotDependOnRendering) {
  // the shoulder push's first 0.3 s (the push included) with its pictures drawn beside the run,
  // drawn inline, and not drawn: every row of the trajectory the same to the bit
  Scenario scenario = LoadScenario(testing::RepoPath("scenarios/push_shoulder_k5.yaml"));
  scenario.duration = 0.3;
  scenario.solver_check = 0;
  scenario.render.width = 160;
  scenario.render.height = 120;
  const Trajectory unrendered = RunScenario(scenario, RunCallbacks()).trajectory;
  ASSERT_GT(unrendered.rows.size(), 250u);
  for (int threads : {0, 2}) {
    const testing::ScopedTempDir folder("recorder");
    Robot robot = Robot::Load(scenario.robot);
    ScenarioRecorder recorder(robot.model(), scenario.render, folder.path(),
                              robot.model()->opt.timestep, nullptr, threads);
    RunCallbacks callbacks;
    callbacks.on_step = [&](double time, const mjModel* m, const mjData* d,
                            const std::vector<PushArrow>& pushes) {
      recorder.OnStep(time, m, d, pushes);
    };
    const Trajectory rendered = RunScenario(scenario, callbacks).trajectory;
    const RecorderOutput out = recorder.Finish();
    EXPECT_EQ(out.snapshots.size(), 2u);  // t = 0 and 0.2
    EXPECT_TRUE(fs::exists(out.video));
    EXPECT_EQ(rendered.columns, unrendered.columns);
    ASSERT_EQ(rendered.rows.size(), unrendered.rows.size());
    for (std::size_t i = 0; i < rendered.rows.size(); ++i) {
      // bit for bit: the centre of pressure of a lifted foot is NaN in both
      ASSERT_EQ(rendered.rows[i].size(), unrendered.rows[i].size());
      ASSERT_EQ(std::memcmp(rendered.rows[i].data(), unrendered.rows[i].data(),
                            rendered.rows[i].size() * sizeof(double)),
                0)
          << "row " << i << ", threads " << threads;
    }
  }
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
