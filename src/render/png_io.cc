#include "render/png_io.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <png.h>

#include "model/util/error.h"
#include "model/util/output_file.h"

namespace hbal {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports an error through its error function, which must not return: this one keeps
// the message and longjmps back to the setjmp of the caller. only c calls run between the
// setjmp and the libpng calls, so no c++ destructor is skipped.
struct PngError {
  char message[256] = "";
};
[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "%s", message);
  png_longjmp(png, 1);
}
void OnPngWarning(png_structp, png_const_charp) {}

std::vector<png_bytep> RowPointers(unsigned char* data, int width, int height) {
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y) rows[y] = data + 3 * static_cast<std::size_t>(width) * y;
  return rows;
}

// false with error->message set on failure
bool WriteStream(int width, int height, png_bytep* rows, std::FILE* file, PngError* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, OnPngError, OnPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error->message, sizeof(error->message), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  // zlib level 3 on the "sub" filter: 3.4x faster than libpng's default (level 6, adaptive
  // filters) for a 640 x 480 frame and 3 % smaller (docs/speed.md); the pixels are the same
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// reads the header into width/height, then the pixels into rgb once sized by the caller
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngError error;
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool ReadHeader(std::FILE* file, PngReader* r, int* width, int* height) {
  r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r->error, OnPngError, OnPngWarning);
  r->info = r->png ? png_create_info_struct(r->png) : nullptr;
  if (!r->info) {
    std::snprintf(r->error.message, sizeof(r->error.message), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_init_io(r->png, file);
  png_read_info(r->png, r->info);
  if (png_get_bit_depth(r->png, r->info) != 8) png_error(r->png, "not an 8-bit png");
  png_set_palette_to_rgb(r->png);
  png_set_gray_to_rgb(r->png);
  png_set_strip_alpha(r->png);
  png_read_update_info(r->png, r->info);
  if (png_get_rowbytes(r->png, r->info) != 3 * png_get_image_width(r->png, r->info)) {
    png_error(r->png, "unexpected row size");
  }
  *width = static_cast<int>(png_get_image_width(r->png, r->info));
  *height = static_cast<int>(png_get_image_height(r->png, r->info));
  return true;
}

bool ReadPixels(PngReader* r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_read_image(r->png, rows);
  png_read_end(r->png, nullptr);
  return true;
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    throw Error(path + ": cannot write png of an empty or inconsistent image");
  }
  AtomicFile file(path);
  std::vector<unsigned char> pixels = image.rgb;  // libpng takes non-const rows
  std::vector<png_bytep> rows = RowPointers(pixels.data(), image.width, image.height);
  PngError error;
  if (!WriteStream(image.width, image.height, rows.data(), file.stream(), &error)) {
    throw Error(path + ": cannot write png (" + error.message + ")");
  }
  file.Commit();
}

Image ReadPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path + ": cannot open png (" + std::strerror(errno) + ")");
  PngReader reader;
  Image image;
  if (!ReadHeader(file.get(), &reader, &image.width, &image.height)) {
    throw Error(path + ": cannot read png (" + reader.error.message + ")");
  }
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) * image.height);
  std::vector<png_bytep> rows = RowPointers(image.rgb.data(), image.width, image.height);
  if (!ReadPixels(&reader, rows.data())) {
    throw Error(path + ": cannot read png (" + reader.error.message + ")");
  }
  return image;
}

}  // namespace hbal
