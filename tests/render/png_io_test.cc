#include "render/png_io.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/util/error.h"

namespace hbal {
namespace {

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

// the names in dir beginning with '.': WritePng's temporaries (UniqueTemporaryPath)
int Hidden(const std::string& dir) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    n += entry.path().filename().string()[0] == '.';
  }
  return n;
}

// a fresh directory under /tmp, removed with its files at the end of the test
class PngIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/hbal_png_test_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    dir_ = name;
  }
  void TearDown() override {
    EXPECT_EQ(Hidden(dir_), 0);  // no temporary left, whatever the test did
    std::filesystem::remove_all(dir_);
  }
  std::string dir_;
};

// every byte value, in an odd size so rows are not 4-byte aligned
Image Noise(int width, int height) {
  Image image{width, height, std::vector<unsigned char>(3 * width * height)};
  std::mt19937 random(7);
  for (unsigned char& c : image.rgb) c = static_cast<unsigned char>(random() & 0xff);
  return image;
}

TEST_F(PngIoTest, WrittenPngReadsBackWithIdenticalBytes) {
  const Image image = Noise(37, 23);
  const std::string path = dir_ + "/a.png";
  WritePng(image, path);
  EXPECT_EQ(Hidden(dir_), 0);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, image.rgb);  // png is lossless: exact equality
}

TEST_F(PngIoTest, TopRowIsTheFirstRowOfThePng) {
  Image image{2, 2, {255, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255}};
  const std::string path = dir_ + "/a.png";
  WritePng(image, path);
  // the png's first row (after the 8-byte signature and chunks) is read first by libpng,
  // so the read-back image keeps red on top
  const Image back = ReadPng(path);
  EXPECT_EQ(back.rgb[0], 255);
  EXPECT_EQ(back.rgb[back.Offset(0, 1) + 2], 255);
}

TEST_F(PngIoTest, ExistingFileIsReplaced) {
  const std::string path = dir_ + "/a.png";
  WritePng(Noise(5, 4), path);
  WritePng(Noise(3, 2), path);
  EXPECT_EQ(ReadPng(path).width, 3);
}

TEST_F(PngIoTest, MissingDirectoryThrowsNamingThePathAndLeavesNoFile) {
  const std::string path = dir_ + "/sub/a.png";
  try {
    WritePng(Noise(4, 4), path);
    FAIL() << "no error for a missing directory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(Exists(path));
  EXPECT_EQ(Hidden(dir_), 0);
}

TEST_F(PngIoTest, FailedRenameThrowsAndRemovesTheTemporaryFile) {
  // a non-empty directory at the path: the temporary file is written, the rename fails
  // (the tests run as root, so permissions cannot make a path unwritable)
  const std::string path = dir_ + "/sub";
  ASSERT_EQ(mkdir(path.c_str(), 0755), 0);
  std::ofstream(path + "/inside") << "x";
  EXPECT_THROW(WritePng(Noise(4, 4), path), Error);
  EXPECT_EQ(Hidden(dir_), 0);
}

TEST_F(PngIoTest, InconsistentImageThrows) {
  Image image{4, 4, std::vector<unsigned char>(10)};
  EXPECT_THROW(WritePng(image, dir_ + "/a.png"), Error);
  EXPECT_EQ(Hidden(dir_), 0);
}

TEST_F(PngIoTest, ReadingAFileThatIsNoPngThrowsNamingThePath) {
  const std::string path = dir_ + "/bad.png";
  std::ofstream(path) << "not a png";
  try {
    ReadPng(path);
    FAIL() << "no error for a text file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hbal
