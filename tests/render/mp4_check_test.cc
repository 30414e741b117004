#include "render/mp4_check.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/image.h"
#include "render/video_writer.h"
#include "temp_dir.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// a box: its 32-bit size, its type, its body
std::string Box(const std::string& type, const std::string& body) {
  const uint32_t size = static_cast<uint32_t>(8 + body.size());
  std::string box;
  for (int shift = 24; shift >= 0; shift -= 8) box += static_cast<char>(size >> shift & 0xff);
  return box + type + body;
}

class Mp4CheckTest : public ::testing::Test {
 protected:
  hbal::testing::ScopedTempDir folder_{"mp4_check"};
  std::string dir_ = folder_.path();
};

TEST_F(Mp4CheckTest, AVideoFfmpegFinishedIsWholeAndItsCutsAreNot) {
  const std::string path = dir_ + "/whole.mp4";
  {
    VideoWriter video(path, 64, 48, 10);
    for (int i = 0; i < 5; ++i) {
      video.AddFrame(Image{64, 48, std::vector<unsigned char>(3 * 64 * 48, 40 * i)});
    }
    video.Finish();
  }
  EXPECT_EQ(Mp4Problem(path), "");
  const auto size = fs::file_size(path);
  // a full disk's 4096 bytes (issue 34, item 8), half of it, all but its last byte
  for (uintmax_t cut : {uintmax_t{4096}, size / 2, size - 1}) {
    if (cut >= size) continue;
    const std::string part = dir_ + "/cut.mp4";
    fs::copy_file(path, part, fs::copy_options::overwrite_existing);
    fs::resize_file(part, cut);
    EXPECT_NE(Mp4Problem(part).find("cut short"), std::string::npos) << cut << " of " << size;
  }
}

TEST_F(Mp4CheckTest, TheBoxesAFileNeedsAreNamed) {
  const std::string ftyp = Box("ftyp", std::string("isom\0\0\2\0", 8)), moov = Box("moov", "x");
  const std::string mdat = Box("mdat", "frames");
  const std::string path = dir_ + "/boxes.mp4";
  Write(path, ftyp + moov + mdat);
  EXPECT_EQ(Mp4Problem(path), "");
  Write(path, ftyp + mdat);
  EXPECT_EQ(Mp4Problem(path), "no moov box (the index of its frames)");
  Write(path, ftyp + moov);
  EXPECT_EQ(Mp4Problem(path), "no mdat box (its frames)");
  Write(path, moov + ftyp + mdat);
  EXPECT_EQ(Mp4Problem(path), "no ftyp box first (a moov box)");
  Write(path, ftyp + moov + mdat + "abc");
  EXPECT_EQ(Mp4Problem(path), "cut short: 3 bytes after the last box");
  Write(path, ftyp + moov + mdat + std::string(16, '\0'));  // zeros after the last box
  const size_t boxes = ftyp.size() + moov.size() + mdat.size();
  EXPECT_EQ(Mp4Problem(path), "cut short: no box at byte " + std::to_string(boxes));
  Write(path, "");
  EXPECT_EQ(Mp4Problem(path), "it is empty");
  EXPECT_NE(Mp4Problem(dir_ + "/missing.mp4").find("cannot open it"), std::string::npos);
}

}  // namespace
}  // namespace hbal
