#include "render/video_writer.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "model/error.h"

namespace hbal {
namespace {

// single-quoted for /bin/sh
std::string ShellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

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

// last non-empty line of a file, or "" when there is none
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// fwrite with SIGPIPE blocked for this thread, so a dead ffmpeg gives EPIPE instead of
// killing the process; a SIGPIPE raised meanwhile is consumed before unblocking
bool WriteAll(const unsigned char* data, std::size_t size, std::FILE* pipe) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const bool ok = std::fwrite(data, 1, size, pipe) == size && std::fflush(pipe) == 0;
  sigset_t pending;
  sigpending(&pending);
  if (sigismember(&pending, SIGPIPE) && !sigismember(&old_set, SIGPIPE)) {
    const timespec zero = {0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), tmp_path_(path + ".tmp.mp4"), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw Error(path + ": video size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be positive and even (yuv420p)");
  }
  if (!(fps > 0)) throw Error(path + ": video frame rate must be positive");
  if (!OnPath("ffmpeg")) throw Error(path + ": ffmpeg not found on PATH (apt-get install ffmpeg)");
  char log_path[] = "/tmp/hbal_ffmpeg_XXXXXX";
  const int log_fd = mkstemp(log_path);
  if (log_fd < 0) throw Error(path + ": cannot create ffmpeg's log (" + std::strerror(errno) + ")");
  close(log_fd);
  log_path_ = log_path;
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  const std::string command = "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
                              std::to_string(width) + "x" + std::to_string(height) + " -r " + rate +
                              " -i - -c:v libx264 -pix_fmt yuv420p -movflags +faststart " +
                              ShellQuoted(tmp_path_) + " 2> " + ShellQuoted(log_path_);
  pipe_ = popen(command.c_str(), "w");
  if (!pipe_) {
    const std::string reason = std::strerror(errno);
    std::remove(log_path_.c_str());
    throw Error(path + ": cannot start ffmpeg (" + reason + ")");
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_) {
    Close();
    std::remove(tmp_path_.c_str());
  }
}

std::string VideoWriter::Close() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  const std::string log = LastLine(log_path_);
  std::remove(log_path_.c_str());
  if (status == -1) return std::string("cannot wait for ffmpeg (") + std::strerror(errno) + ")";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return "ffmpeg exited with status " + std::to_string(code) + (log.empty() ? "" : ": " + log);
}

void VideoWriter::AddFrame(const Image& frame) {
  if (!pipe_) throw Error(path_ + ": video already finished");
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != 3 * static_cast<std::size_t>(width_) * height_) {
    throw Error(path_ + ": frame " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " differs from the video size " +
                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (!WriteAll(frame.rgb.data(), frame.rgb.size(), pipe_)) {
    std::string reason = Close();
    std::remove(tmp_path_.c_str());
    if (reason.empty()) reason = "ffmpeg stopped reading frames";
    throw Error(path_ + ": " + reason + " (after " + std::to_string(frames_) + " frames)");
  }
  ++frames_;
}

void VideoWriter::Finish() {
  if (!pipe_) throw Error(path_ + ": video already finished");
  std::string reason = Close();
  if (reason.empty() && frames_ == 0) reason = "no frames were added";
  if (reason.empty() && std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    reason = std::string("cannot rename the temporary video (") + std::strerror(errno) + ")";
  }
  if (!reason.empty()) {
    std::remove(tmp_path_.c_str());
    throw Error(path_ + ": " + reason);
  }
}

}  // namespace hbal
