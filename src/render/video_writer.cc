#include "render/video_writer.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/mp4_check.h"

namespace hbal {
namespace {

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    if (access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw Error(path + ": video size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be positive and even (yuv420p)");
  }
  if (!(fps > 0)) throw Error(path + ": video frame rate must be positive");
  if (!OnPath("ffmpeg")) throw Error(path + ": ffmpeg not found on PATH (apt-get install ffmpeg)");
  const size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  if (!std::filesystem::is_directory(folder)) throw Error(path + ": no such folder");
  CheckReplaceable(path);
  tmp_path_ = UniqueTemporaryPath(path);
  try {
    log_path_ = UniqueTemporaryPath(path + ".log");
    char rate[32];
    std::snprintf(rate, sizeof(rate), "%.6g", fps);
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    // the temporary's name has no .mp4 ending: the format is given. ffmpeg reads an output
    // name that starts with '-' as an option and one with "NAME:" as a protocol (tcp:, pipe:,
    // concat:, ...): it gets "file:" and the absolute path, which names the file protocol
    // itself and starts with '/' after it, so no folder name can be read as either
    const std::string output = "file:" + std::filesystem::absolute(tmp_path_).string();
    // x264's ultrafast preset at its default quality (crf 23): ffmpeg's cpu for a run's 90
    // frames 0.58 s with veryfast (itself 40 % of medium's), 0.31 s with ultrafast; the file
    // 161 -> 641 kB (no cabac, b-frames or deblocking; docs/speed.md). one encoder thread: it
    // runs beside the render threads anyway, and x264's frame threads only add wake-ups
    const std::vector<std::string> argv = {
        "ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size,
        "-r", rate, "-i", "pipe:0", "-c:v", "libx264", "-preset", "ultrafast", "-threads", "1",
        "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", output};
    SubprocessOptions options;
    options.stdin_pipe = true;
    options.stdout_file = log_path_;
    options.stderr_file = log_path_;
    options.stop_signal = SIGKILL;  // its output is a temporary we remove: no need to finish it
    ffmpeg_ = std::make_unique<Subprocess>(argv, options);
  } catch (const Error& e) {
    DropTemporaries();
    const std::string message = e.what();
    throw Error(message.rfind(path, 0) == 0 ? message : path + ": " + message);
  }
}

VideoWriter::~VideoWriter() {
  if (ffmpeg_) ffmpeg_->Stop();
  DropTemporaries();
}

void VideoWriter::DropTemporaries() {
  for (std::string* temporary : {&tmp_path_, &log_path_}) {
    if (temporary->empty()) continue;
    std::remove(temporary->c_str());
    ReleaseTemporary(*temporary);
    temporary->clear();
  }
}

std::string VideoWriter::Close() {
  const ExitStatus status = ffmpeg_->Wait();
  ffmpeg_.reset();
  const std::string log = LastLine(log_path_);
  if (status.ok()) return "";
  return "ffmpeg " + status.Describe() + (log.empty() ? "" : ": " + log);
}

void VideoWriter::AddFrame(const Image& frame) {
  if (!ffmpeg_) throw Error(path_ + ": video already finished");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != 3 * static_cast<std::size_t>(width_) * height_) {
    throw Error(path_ + ": frame " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " differs from the video size " +
                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!ffmpeg_->Write(frame.rgb.data(), frame.rgb.size())) {
    std::string reason = Close();
    DropTemporaries();
    if (reason.empty()) reason = "ffmpeg stopped reading frames";
    throw Error(path_ + ": " + reason + " (after " + std::to_string(frames_) + " frames)");
  }
  ++frames_;
}

void VideoWriter::Finish() {
  if (!ffmpeg_) throw Error(path_ + ": video already finished");
  std::string reason = Close();
  if (reason.empty() && frames_ == 0) reason = "no frames were added";
  // a full disk can leave ffmpeg's faststart pass with a file cut short, and exit 0
  if (reason.empty()) {
    const std::string problem = Mp4Problem(tmp_path_);
    if (!problem.empty()) reason = "ffmpeg wrote no whole video (" + problem + ")";
  }
  try {
    if (reason.empty()) CheckReplaceable(path_);  // a device or a link meanwhile
  } catch (const Error&) {
    DropTemporaries();
    throw;
  }
  if (reason.empty() && std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    reason = std::string("cannot rename the temporary video (") + std::strerror(errno) + ")";
  }
  DropTemporaries();
  if (!reason.empty()) throw Error(path_ + ": " + reason);
}

}  // namespace hbal
