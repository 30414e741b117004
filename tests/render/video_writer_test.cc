#include "render/video_writer.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "model/error.h"

namespace hbal {
namespace {

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

std::string Output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[256];
  while (pipe && std::fgets(buffer, sizeof(buffer), pipe.get())) out += buffer;
  return out;
}

// a grey frame with a white square that moves with i, so frames differ
Image Frame(int width, int height, int i) {
  Image image{width, height, std::vector<unsigned char>(3 * width * height, 60)};
  for (int y = 10; y < 30; ++y) {
    for (int x = 10 + 8 * i; x < 30 + 8 * i && x < width; ++x) {
      for (int c = 0; c < 3; ++c) image.rgb[image.Offset(x, y) + c] = 255;
    }
  }
  return image;
}

class VideoWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/hbal_video_test_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    dir_ = name;
    path_ = dir_ + "/clip.mp4";
  }
  void TearDown() override {
    std::remove(path_.c_str());
    std::remove((path_ + ".tmp.mp4").c_str());
    rmdir(dir_.c_str());
  }
  std::string dir_, path_;
};

TEST_F(VideoWriterTest, TenFramesGiveAnH264Mp4OfTenFramesAtTheRequestedSize) {
  VideoWriter video(path_, 160, 120, 25);
  for (int i = 0; i < 10; ++i) video.AddFrame(Frame(160, 120, i));
  video.Finish();
  EXPECT_EQ(video.frames(), 10);
  EXPECT_FALSE(Exists(path_ + ".tmp.mp4"));
  // ffprobe decodes the stream and counts its frames: exact, an encoder drops none
  const std::string probe = Output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
      path_ + "'");
  EXPECT_EQ(probe, "h264,160,120,10\n");
}

TEST_F(VideoWriterTest, DestructorWithoutFinishLeavesNoFile) {
  {
    VideoWriter video(path_, 64, 48, 10);
    video.AddFrame(Frame(64, 48, 0));
  }
  EXPECT_FALSE(Exists(path_));
  EXPECT_FALSE(Exists(path_ + ".tmp.mp4"));
}

TEST_F(VideoWriterTest, OddSizeAndBadRateThrow) {
  EXPECT_THROW(VideoWriter(path_, 161, 120, 25), Error);
  EXPECT_THROW(VideoWriter(path_, 160, 121, 25), Error);
  EXPECT_THROW(VideoWriter(path_, 160, 120, 0), Error);
}

TEST_F(VideoWriterTest, FrameOfAnotherSizeThrows) {
  VideoWriter video(path_, 64, 48, 10);
  EXPECT_THROW(video.AddFrame(Frame(32, 48, 0)), Error);
  EXPECT_EQ(video.frames(), 0);
}

TEST_F(VideoWriterTest, FinishWithoutFramesThrowsAndLeavesNoFile) {
  VideoWriter video(path_, 64, 48, 10);
  EXPECT_THROW(video.Finish(), Error);
  EXPECT_FALSE(Exists(path_));
  EXPECT_FALSE(Exists(path_ + ".tmp.mp4"));
}

TEST_F(VideoWriterTest, FfmpegFailureGivesOneLineNamingThePath) {
  // ffmpeg cannot create its output in a missing directory and exits non-zero
  const std::string path = dir_ + "/missing/clip.mp4";
  try {
    VideoWriter video(path, 64, 48, 10);
    for (int i = 0; i < 3; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    FAIL() << "no error for an unwritable output";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
    EXPECT_NE(message.find("ffmpeg exited with status"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST_F(VideoWriterTest, MissingFfmpegThrows) {
  const std::string old_path = std::getenv("PATH");
  setenv("PATH", dir_.c_str(), 1);
  EXPECT_THROW(VideoWriter(path_, 64, 48, 10), Error);
  setenv("PATH", old_path.c_str(), 1);
}

}  // namespace
}  // namespace hbal
