// the pictures of a scenario run: snapshots at a fixed interval, their filmstrip, and a video,
// rendering only the frames these need, on a render thread beside the run.
#ifndef HBAL_RENDER_SCENARIO_RECORDER_H_
#define HBAL_RENDER_SCENARIO_RECORDER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "render/render_thread.h"
#include "render/video_writer.h"
#include "scenario/scenario.h"
#include "scenario/simulation.h"

namespace hbal {

struct RecorderOutput {
  std::vector<std::string> snapshots;  // png paths
  std::string filmstrip;               // png path, empty if no snapshots
  std::string video;                   // mp4 path, empty if none
  int rendered_frames = 0;
  double render_seconds = 0;  // drawing, writing and encoding (on the render thread if any)
};

// called with each file's path before the file is written (a run's manifest lists it first)
using FileHook = std::function<void(const std::string& path)>;

class ScenarioRecorder {
 public:
  // writes into `folder`: snapshots/t_0.00.png ..., filmstrip.png, video.mp4, each through a
  // unique temporary renamed into place (AtomicFile, VideoWriter), each first named to
  // before_write when given (on the caller's thread, in the order the files are due).
  // render_threads: frames are drawn, written and sent to ffmpeg on threads of their own
  // (RenderThread) while the run goes on; 0: within OnStep. the pictures are the same either
  // way, and the run's numbers do not depend on it (OnStep only reads d)
  ScenarioRecorder(const mjModel* m, const RenderSpec& spec, const std::string& folder,
                   double timestep, FileHook before_write = nullptr, int render_threads = 2);
  // the RunCallbacks::on_step hook: builds the scene of a due frame from d (cheap, this thread)
  // and hands it to the renderer; throws the render thread's error, if it had one
  void OnStep(double time, const mjModel* m, const mjData* d,
              const std::vector<PushArrow>& pushes);
  // waits for the frames in flight, closes the video and writes the filmstrip
  RecorderOutput Finish();

 private:
  // what to do with a drawn frame: its snapshot png, its half-size copy for the filmstrip, and
  // the video frame (on the render thread, if any)
  void Sink(const FrameJob& job);
  // names path to the hook, then writes the png
  void Write(const Image& image, const std::string& path);

  RenderSpec spec_;
  std::string folder_;
  FileHook before_write_;
  double half_step_;
  std::unique_ptr<VideoWriter> video_;
  double next_snapshot_ = 0, next_frame_ = 0;
  int snapshot_index_ = 0, frame_index_ = 0;
  std::vector<Image> snapshot_images_;  // written by Sink only
  RecorderOutput output_;
  double sink_seconds_ = 0;  // without a render thread
  // one of the two, declared last: stopped before the video and the images above go
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<FrameJob> job_;  // the renderer's one slot
  std::unique_ptr<RenderThread> thread_;
};

// every second pixel of every second row, averaged over 2 x 2: a half-size image
Image HalfSize(const Image& image);

}  // namespace hbal

#endif  // HBAL_RENDER_SCENARIO_RECORDER_H_
