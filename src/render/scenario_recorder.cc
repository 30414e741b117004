#include "render/scenario_recorder.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "model/error.h"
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
                                   FileHook before_write)
    : spec_(spec),
      folder_(folder),
      before_write_(std::move(before_write)),
      half_step_(0.5 * timestep),
      renderer_(m, spec.width, spec.height, spec.camera) {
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
  auto start = std::chrono::steady_clock::now();
  Overlay overlay;
  for (const PushArrow& push : pushes) {
    overlay.pushes.push_back({push.point - kArrowMetresPerNewton * push.force, push.point});
  }
  char text[32];
  std::snprintf(text, sizeof(text), "t = %.2f s", time);
  overlay.text = text;
  Image image = renderer_.Render(d, overlay);
  ++output_.rendered_frames;
  if (snapshot) {
    char name[64];
    std::snprintf(name, sizeof(name), "/snapshots/t_%05.2f.png", time);
    output_.snapshots.push_back(folder_ + name);
    Write(image, output_.snapshots.back());
    snapshot_images_.push_back(HalfSize(image));
    next_snapshot_ = ++snapshot_index_ * spec_.snapshot_every;
  }
  if (frame) {
    video_->AddFrame(image);
    next_frame_ = ++frame_index_ / static_cast<double>(spec_.fps);
  }
  output_.render_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void ScenarioRecorder::Write(const Image& image, const std::string& path) {
  if (before_write_) before_write_(path);
  WritePng(image, path);  // atomic: a unique temporary, renamed
}

RecorderOutput ScenarioRecorder::Finish() {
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
