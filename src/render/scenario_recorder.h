// the pictures of a scenario run: snapshots at a fixed interval, their filmstrip, and a video,
// rendering only the frames these need.
#ifndef HBAL_RENDER_SCENARIO_RECORDER_H_
#define HBAL_RENDER_SCENARIO_RECORDER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "render/video_writer.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal {

struct RecorderOutput {
  std::vector<std::string> snapshots;  // png paths
  std::string filmstrip;               // png path, empty if no snapshots
  std::string video;                   // mp4 path, empty if none
  int rendered_frames = 0;
  double render_seconds = 0;
};

// called with each file's path before the file is written (a run's manifest lists it first)
using FileHook = std::function<void(const std::string& path)>;

class ScenarioRecorder {
 public:
  // writes into `folder`: snapshots/t_0.00.png ..., filmstrip.png, video.mp4, each through a
  // unique temporary renamed into place (AtomicFile, VideoWriter), each first named to
  // before_write when given
  ScenarioRecorder(const mjModel* m, const RenderSpec& spec, const std::string& folder,
                   double timestep, FileHook before_write = nullptr);
  // the RunCallbacks::on_step hook
  void OnStep(double time, const mjModel* m, const mjData* d,
              const std::vector<PushArrow>& pushes);
  // closes the video and writes the filmstrip
  RecorderOutput Finish();

 private:
  // names path to the hook, then writes the png
  void Write(const Image& image, const std::string& path);

  RenderSpec spec_;
  std::string folder_;
  FileHook before_write_;
  double half_step_;
  OffscreenRenderer renderer_;
  std::unique_ptr<VideoWriter> video_;
  double next_snapshot_ = 0, next_frame_ = 0;
  int snapshot_index_ = 0, frame_index_ = 0;
  std::vector<Image> snapshot_images_;
  RecorderOutput output_;
};

// every second pixel of every second row, averaged over 2 x 2: a half-size image
Image HalfSize(const Image& image);

}  // namespace hbal

#endif  // HBAL_RENDER_SCENARIO_RECORDER_H_
