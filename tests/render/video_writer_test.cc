#include "render/video_writer.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/subprocess.h"

namespace hbal {
namespace {

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

// a program's stdout, run with an argument vector
std::string Output(const std::vector<std::string>& argv) {
  SubprocessOptions options;
  options.stdout_pipe = true;
  Subprocess program(argv, options);
  std::string out = program.ReadStdout();
  program.Wait();
  return out;
}

// the names in dir beginning with '.': the writer's temporaries (UniqueTemporaryPath)
std::vector<std::string> Hidden(const std::string& dir) {
  std::vector<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename();
    if (name[0] == '.') names.push_back(name);
  }
  return names;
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
    EXPECT_EQ(Hidden(dir_), std::vector<std::string>{});  // no temporary left, whatever happened
    EXPECT_EQ(RegisteredTemporaries(), 0);
    std::filesystem::remove_all(dir_);
  }
  std::string dir_, path_;
};

TEST_F(VideoWriterTest, TenFramesGiveAnH264Mp4OfTenFramesAtTheRequestedSize) {
  VideoWriter video(path_, 160, 120, 25);
  for (int i = 0; i < 10; ++i) video.AddFrame(Frame(160, 120, i));
  video.Finish();
  EXPECT_EQ(video.frames(), 10);
  EXPECT_EQ(Hidden(dir_), std::vector<std::string>{});
  // ffprobe decodes the stream and counts its frames: exact, an encoder drops none
  const std::string probe = Output({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                    "v:0", "-show_entries",
                                    "stream=codec_name,width,height,nb_read_frames", "-of",
                                    "csv=p=0", path_});
  EXPECT_EQ(probe, "h264,160,120,10\n");
}

TEST_F(VideoWriterTest, DestructorWithoutFinishLeavesNoFile) {
  {
    VideoWriter video(path_, 64, 48, 10);
    video.AddFrame(Frame(64, 48, 0));
  }
  EXPECT_FALSE(Exists(path_));
  EXPECT_EQ(Hidden(dir_), std::vector<std::string>{});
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
  EXPECT_EQ(Hidden(dir_), std::vector<std::string>{});
}

TEST_F(VideoWriterTest, FfmpegFailureGivesOneLineNamingThePathStatusAndLastError) {
  // an ffmpeg first on PATH that reads a little, says why it fails on stderr and exits 3
  const std::string bin = dir_ + "/bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/ffmpeg") << "#!/bin/sh\nhead -c 100 > /dev/null\n"
                                    "echo 'first line' >&2\necho 'encoder exploded' >&2\nexit 3\n";
  std::filesystem::permissions(bin + "/ffmpeg", std::filesystem::perms::owner_all);
  const std::string old_path = std::getenv("PATH");
  setenv("PATH", (bin + ":" + old_path).c_str(), 1);
  try {
    VideoWriter video(path_, 64, 48, 10);
    for (int i = 0; i < 3; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    ADD_FAILURE() << "no error for a failing ffmpeg";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path_ + ": ffmpeg exited with status 3: encoder exploded", 0), 0u)
        << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  setenv("PATH", old_path.c_str(), 1);
  EXPECT_FALSE(Exists(path_));
  std::filesystem::remove_all(bin);
}

// an ffmpeg first on PATH: `script` as its body, after a line that reads every frame. returns
// the old PATH
std::string FakeFfmpeg(const std::string& bin, const std::string& script) {
  std::filesystem::create_directories(bin);
  std::ofstream(bin + "/ffmpeg") << "#!/bin/sh\ncat > /dev/null\nfor last; do :; done\n" << script;
  std::filesystem::permissions(bin + "/ffmpeg", std::filesystem::perms::owner_all);
  const std::string old_path = std::getenv("PATH");
  setenv("PATH", (bin + ":" + old_path).c_str(), 1);
  return old_path;
}

// issue 34, item 8: on a full disk ffmpeg exited 0 after its faststart pass, and a video of
// 4096 bytes without its moov box was renamed into place
TEST_F(VideoWriterTest, AVideoCutShortIsAnErrorThoughFfmpegExits0) {
  {
    VideoWriter whole(path_, 64, 48, 10);
    for (int i = 0; i < 5; ++i) whole.AddFrame(Frame(64, 48, i));
    whole.Finish();
  }
  const std::string cut = dir_ + "/cut.mp4";
  std::filesystem::copy_file(path_, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  // its first half to the output it was given ("file:/..."), exit 0
  const std::string old_path = FakeFfmpeg(dir_ + "/bin", "cat '" + cut + "' > \"${last#file:}\"\n");
  const std::string path = dir_ + "/video.mp4";
  try {
    VideoWriter video(path, 64, 48, 10);
    for (int i = 0; i < 3; ++i) video.AddFrame(Frame(64, 48, i));
    video.Finish();
    ADD_FAILURE() << "a video cut short was taken";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ffmpeg wrote no whole video (", 0), 0u)
        << e.what();
  }
  setenv("PATH", old_path.c_str(), 1);
  EXPECT_FALSE(Exists(path));
  std::filesystem::remove_all(dir_ + "/bin");
}

// issue 34, item 4: a folder "-dash" was read as an option, "tcp:127.0.0.1:9999" as a
// protocol (ffmpeg opened a connection)
TEST_F(VideoWriterTest, NoFolderNameIsReadAsAnOptionOrAProtocol) {
  char cwd[4096];
  ASSERT_NE(getcwd(cwd, sizeof(cwd)), nullptr);
  ASSERT_EQ(chdir(dir_.c_str()), 0);
  // the output argument ffmpeg gets: file: and the absolute path of the temporary
  const std::string args = dir_ + "/args";
  const std::string old_path =
      FakeFfmpeg(dir_ + "/bin", "echo \"$last\" > '" + args + "'\nexit 3\n");
  std::filesystem::create_directories("-x");
  EXPECT_THROW(
      {
        VideoWriter video("-x/clip.mp4", 64, 48, 10);
        video.Finish();
      },
      Error);
  setenv("PATH", old_path.c_str(), 1);
  std::filesystem::remove_all(dir_ + "/bin");
  std::ifstream in(args);
  std::string output;
  std::getline(in, output);
  const std::string want = "file:" + dir_ + "/-x/.hbal-tmp." + std::to_string(getpid()) + ".";
  EXPECT_EQ(output.rfind(want, 0), 0u) << output;
  EXPECT_EQ(output.substr(output.size() - 9), ".clip.mp4") << output;
  std::filesystem::remove(args);
  // and the real ffmpeg writes each of these folders' video, relative to the working folder
  const std::vector<std::string> folders = {"-dash", "pipe:1", "tcp:127.0.0.1:9999", "file:x",
                                            "http:x", "concat:a"};
  for (const std::string& folder : folders) {
    std::filesystem::create_directories(folder);
    VideoWriter video(folder + "/clip.mp4", 64, 48, 10);
    for (int i = 0; i < 3; ++i) video.AddFrame(Frame(64, 48, i));
    EXPECT_NO_THROW(video.Finish()) << folder;
    EXPECT_TRUE(Exists(folder + "/clip.mp4")) << folder;
    EXPECT_EQ(Hidden(folder), std::vector<std::string>{}) << folder;
  }
  ASSERT_EQ(chdir(cwd), 0);
}

TEST_F(VideoWriterTest, MissingFolderGivesOneLineNamingThePath) {
  const std::string path = dir_ + "/missing/clip.mp4";
  try {
    VideoWriter video(path, 64, 48, 10);
    ADD_FAILURE() << "no error for a missing folder";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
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
