// mp4 video from rgb frames, encoded by the ffmpeg program through a pipe.
#ifndef HBAL_RENDER_VIDEO_WRITER_H_
#define HBAL_RENDER_VIDEO_WRITER_H_

#include <cstdio>
#include <string>

#include "render/image.h"

namespace hbal {

// writes PATH.tmp.mp4 with libx264 (yuv420p, faststart) and renames it to path at Finish,
// so path is never a half-written video. yuv420p needs an even width and height: the
// constructor throws Error for odd sizes (render at an even size, e.g. 640x480).
// without Finish, the destructor ends ffmpeg's input, waits for it and removes the temporary
// file. ffmpeg's stderr goes to a /tmp log whose last line ends up in the error message.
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
  // closes the pipe; "" when ffmpeg exited 0, else one line with its status and last error
  std::string Close();

  std::string path_;
  std::string tmp_path_;
  std::string log_path_;  // ffmpeg's stderr, for the error message
  int width_;
  int height_;
  int frames_ = 0;
  std::FILE* pipe_ = nullptr;
};

}  // namespace hbal

#endif  // HBAL_RENDER_VIDEO_WRITER_H_
