#include "render/filmstrip.h"

#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

Image Solid(int width, int height, unsigned char value) {
  return {width, height, std::vector<unsigned char>(3 * width * height, value)};
}

unsigned char At(const Image& image, int x, int y) { return image.rgb[image.Offset(x, y)]; }

TEST(FilmstripTest, FramesSitSideBySideInOneRow) {
  const Image strip = Filmstrip({Solid(4, 3, 10), Solid(4, 3, 20), Solid(4, 3, 30)});
  EXPECT_EQ(strip.width, 12);
  EXPECT_EQ(strip.height, 3);
  EXPECT_EQ(At(strip, 0, 0), 10);
  EXPECT_EQ(At(strip, 3, 2), 10);
  EXPECT_EQ(At(strip, 4, 0), 20);
  EXPECT_EQ(At(strip, 11, 2), 30);
}

TEST(FilmstripTest, RowsWrapAfterColumnsMaxAndTheRestIsWhite) {
  std::vector<Image> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(Solid(2, 2, static_cast<unsigned char>(i)));
  const Image strip = Filmstrip(frames, 2);
  EXPECT_EQ(strip.width, 4);
  EXPECT_EQ(strip.height, 6);
  EXPECT_EQ(At(strip, 2, 0), 1);  // second frame, first row
  EXPECT_EQ(At(strip, 0, 2), 2);  // third frame starts the second row
  EXPECT_EQ(At(strip, 1, 5), 4);  // fifth frame, third row
  EXPECT_EQ(At(strip, 3, 5), 255);
}

TEST(FilmstripTest, CellsTakeTheLargestFrameAndPadWithWhite) {
  const Image strip = Filmstrip({Solid(2, 2, 0), Solid(3, 4, 50)});
  EXPECT_EQ(strip.width, 6);
  EXPECT_EQ(strip.height, 4);
  EXPECT_EQ(At(strip, 0, 3), 255);  // below the small frame
  EXPECT_EQ(At(strip, 2, 0), 255);  // right of the small frame, inside its cell
  EXPECT_EQ(At(strip, 3, 3), 50);
}

TEST(FilmstripTest, NoFramesOrAnEmptyFrameThrows) {
  EXPECT_THROW(Filmstrip({}), Error);
  EXPECT_THROW(Filmstrip({Solid(2, 2, 0), Image()}), Error);
}

}  // namespace
}  // namespace hbal
