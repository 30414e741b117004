#include "render/scenario_recorder.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "model/util/error.h"
#include "render/filmstrip.h"
#include "render/png_io.h"

namespace hbal {
namespace {

constexpr double kArrowMetresPerNewton = 0.002;  // 200 N draws as a 0.4 m arrow
constexpr int kFilmstripColumns = 8;

}  // namespace

Image HalfSize(const Image& image) {
  Image half;
  half.width = image.width / 2;
  half.height = image.height / 2;
  half.rgb.resize(3 * half.width * half.height);
  for (int y = 0; y < half.height; ++y) {
    for (int x = 0; x < half.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            sum += image.rgb[3 * ((2 * y + dy) * image.width + 2 * x + dx) + c];
          }
        }
        half.rgb[3 * (y * half.width + x) + c] = static_cast<unsigned char>((sum + 2) / 4);
      }
    }
  }
  return half;
}

ScenarioRecorder::ScenarioRecorder(const mjModel* m, const RenderSpec& spec,
                                   const std::string& folder, double timestep,
                                   FileHook before_write, int render_threads)
    : spec_(spec),
      folder_(folder),
      before_write_(std::move(before_write)),
      half_step_(0.5 * timestep) {
  // the renderer first: an unknown camera fails before a file or a process is made (the render
  // threads make their contexts meanwhile)
  if (render_threads > 0) {
    thread_ = std::make_unique<RenderThread>(
        m, spec.width, spec.height, spec.camera, [this](const FrameJob& job) { Sink(job); },
        render_threads, 2 * render_threads);
  } else {
    renderer_ = std::make_unique<OffscreenRenderer>(m, spec.width, spec.height, spec.camera);
    job_ = std::make_unique<FrameJob>(m);
  }
  std::error_code error;
  std::filesystem::create_directories(folder_ + "/snapshots", error);
  if (error) throw Error(folder_ + "/snapshots: cannot create folder: " + error.message());
  if (spec_.video) {
    output_.video = folder_ + "/video.mp4";
    if (before_write_) before_write_(output_.video);
    video_ = std::make_unique<VideoWriter>(output_.video, spec_.width, spec_.height, spec_.fps);
  }
}

void ScenarioRecorder::OnStep(double time, const mjModel*, const mjData* d,
                              const std::vector<PushArrow>& pushes) {
  const bool snapshot = time + half_step_ >= next_snapshot_;
  const bool frame = video_ && time + half_step_ >= next_frame_;
  if (!snapshot && !frame) return;
  Overlay overlay;
  for (const PushArrow& push : pushes) {
    overlay.pushes.push_back({push.point - kArrowMetresPerNewton * push.force, push.point});
  }
  char text[32];
  std::snprintf(text, sizeof(text), "t = %.2f s", time);
  overlay.text = text;
  FrameJob* job = thread_ ? thread_->Acquire() : job_.get();
  (thread_ ? thread_->builder() : renderer_->builder()).Update(d, overlay, &job->scene);
  ++output_.rendered_frames;
  job->snapshot.clear();
  if (snapshot) {
    char name[64];
    std::snprintf(name, sizeof(name), "/snapshots/t_%05.2f.png", time);
    output_.snapshots.push_back(folder_ + name);
    if (before_write_) before_write_(output_.snapshots.back());
    job->snapshot = output_.snapshots.back();
    next_snapshot_ = ++snapshot_index_ * spec_.snapshot_every;
  }
  job->video_frame = frame;
  if (frame) next_frame_ = ++frame_index_ / static_cast<double>(spec_.fps);
  if (thread_) {
    thread_->Submit(job);
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  renderer_->Draw(&job->scene, &job->image);
  Sink(*job);
  sink_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void ScenarioRecorder::Sink(const FrameJob& job) {
  if (!job.snapshot.empty()) {
    WritePng(job.image, job.snapshot);  // atomic: a unique temporary, renamed
    snapshot_images_.push_back(HalfSize(job.image));
  }
  if (job.video_frame) video_->AddFrame(job.image);
}

void ScenarioRecorder::Write(const Image& image, const std::string& path) {
  if (before_write_) before_write_(path);
  WritePng(image, path);  // atomic: a unique temporary, renamed
}

RecorderOutput ScenarioRecorder::Finish() {
  if (thread_) {
    thread_->Finish();  // every frame drawn and sunk, or the thread's error
    output_.render_seconds = thread_->busy_seconds();
    thread_.reset();
  } else {
    output_.render_seconds = sink_seconds_;
  }
  if (video_) {
    video_->Finish();
    video_.reset();
  }
  if (!snapshot_images_.empty()) {
    output_.filmstrip = folder_ + "/filmstrip.png";
    Write(Filmstrip(snapshot_images_, kFilmstripColumns), output_.filmstrip);
  }
  return output_;
}

}  // namespace hbal
