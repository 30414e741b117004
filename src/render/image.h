// an rgb image in memory, rows top to bottom, 3 bytes a pixel.
#ifndef HBAL_RENDER_IMAGE_H_
#define HBAL_RENDER_IMAGE_H_

#include <cstddef>
#include <vector>

namespace hbal {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // size 3 * width * height

  // offset of the red byte of pixel (x, y), y counted from the top
  std::size_t Offset(int x, int y) const { return 3 * (static_cast<std::size_t>(y) * width + x); }
};

}  // namespace hbal

#endif  // HBAL_RENDER_IMAGE_H_
