// the pictures of a scenario run: snapshots at a fixed interval, their filmstrip, and a video,
// rendering only the frames these need.
#ifndef HBAL_RENDER_SCENARIO_RECORDER_H_
#define HBAL_RENDER_SCENARIO_RECORDER_H_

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

class ScenarioRecorder {
 public:
  // writes into `folder`: snapshots/t_0.00.png ..., filmstrip.png, video.mp4
  ScenarioRecorder(const mjModel* m, const RenderSpec& spec, const std::string& folder,
                   double timestep);
  // the RunCallbacks::on_step hook
  void OnStep(double time, const mjModel* m, const mjData* d,
              const std::vector<PushArrow>& pushes);
  // closes the video and writes the filmstrip
  RecorderOutput Finish();

 private:
  RenderSpec spec_;
  std::string folder_;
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
