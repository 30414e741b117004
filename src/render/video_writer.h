// mp4 video from rgb frames, encoded by the ffmpeg program through a pipe to its stdin.
#ifndef HBAL_RENDER_VIDEO_WRITER_H_
#define HBAL_RENDER_VIDEO_WRITER_H_

#include <memory>
#include <string>

#include "render/image.h"
#include "render/subprocess.h"

namespace hbal {

// ffmpeg (started with an argument vector, no shell) writes a unique temporary beside path
// (UniqueTemporaryPath, given as "file:" and its absolute path: never an option or another
// protocol) with libx264 (ultrafast, yuv420p, faststart), renamed to path at Finish once it
// is a whole mp4 (render/mp4_check.h), so path is never a half-written video, and only over a
// regular file or a new name. yuv420p needs an even width and height: the constructor throws
// Error for odd sizes (render at an even size, e.g. 640x480). without Finish, the destructor
// stops ffmpeg and removes the temporary. ffmpeg's stderr goes to a registered temporary beside
// path, never /tmp, whose last line ends up in the error message.
class VideoWriter {
 public:
  // throws Error when ffmpeg cannot be started or the size or rate is invalid
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // throws Error when the frame size differs from the video's or ffmpeg has stopped
  void AddFrame(const Image& frame);
  // closes the pipe, checks ffmpeg's exit status and renames; throws Error on failure
  void Finish();

  int frames() const { return frames_; }

 private:
  // waits for ffmpeg and removes its log; "" when it exited 0, else one line with its status
  // and last error
  std::string Close();
  // removes and forgets the temporaries (the video unless renamed, and the log)
  void DropTemporaries();

  std::string path_;
  std::string tmp_path_;  // ffmpeg's output
  std::string log_path_;  // ffmpeg's stderr, for the error message
  int width_;
  int height_;
  int frames_ = 0;
  std::unique_ptr<Subprocess> ffmpeg_;
};

}  // namespace hbal

#endif  // HBAL_RENDER_VIDEO_WRITER_H_
