// snapshot sequences: frames side by side in one image, like a paper's motion figures.
#ifndef HBAL_RENDER_FILMSTRIP_H_
#define HBAL_RENDER_FILMSTRIP_H_

#include <vector>

#include "render/image.h"

namespace hbal {

// frames left to right in one row, wrapped into a new row after columns_max frames
// (0: a single row); a frame sits at the top-left of its cell, every cell as big as the
// largest frame; uncovered pixels are white. throws Error on no frames or an empty frame.
Image Filmstrip(const std::vector<Image>& frames, int columns_max = 0);

}  // namespace hbal

#endif  // HBAL_RENDER_FILMSTRIP_H_
