// 8-bit rgb png files read and written with libpng.
#ifndef HBAL_RENDER_PNG_IO_H_
#define HBAL_RENDER_PNG_IO_H_

#include <string>

#include "render/image.h"

namespace hbal {

// writes a unique temporary beside path, then renames it to path (AtomicFile), so path is never
// half-written; throws Error naming the path on failure and leaves no temporary file behind
void WritePng(const Image& image, const std::string& path);

// reads any 8-bit png as rgb (alpha dropped, grey expanded); throws Error naming the path
Image ReadPng(const std::string& path);

}  // namespace hbal

#endif  // HBAL_RENDER_PNG_IO_H_
