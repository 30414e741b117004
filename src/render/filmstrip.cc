#include "render/filmstrip.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "model/util/error.h"

namespace hbal {

Image Filmstrip(const std::vector<Image>& frames, int columns_max) {
  if (frames.empty()) throw Error("filmstrip: no frames");
  int cell_width = 0, cell_height = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Image& f = frames[i];
    if (f.width <= 0 || f.height <= 0 ||
        f.rgb.size() != 3 * static_cast<std::size_t>(f.width) * f.height) {
      throw Error("filmstrip: frame " + std::to_string(i) + " is empty or inconsistent");
    }
    cell_width = std::max(cell_width, f.width);
    cell_height = std::max(cell_height, f.height);
  }
  const int count = static_cast<int>(frames.size());
  const int columns = columns_max > 0 ? std::min(columns_max, count) : count;
  const int rows = (count + columns - 1) / columns;

  Image strip;
  strip.width = columns * cell_width;
  strip.height = rows * cell_height;
  strip.rgb.assign(3 * static_cast<std::size_t>(strip.width) * strip.height, 255);
  for (int i = 0; i < count; ++i) {
    const Image& f = frames[i];
    const int x0 = (i % columns) * cell_width;
    const int y0 = (i / columns) * cell_height;
    for (int y = 0; y < f.height; ++y) {
      std::memcpy(&strip.rgb[strip.Offset(x0, y0 + y)], &f.rgb[f.Offset(0, y)], 3 * f.width);
    }
  }
  return strip;
}

}  // namespace hbal
