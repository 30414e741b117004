#include "render/mp4_check.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace hbal {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

uint64_t BigEndian(const unsigned char* bytes, int n) {
  uint64_t value = 0;
  for (int i = 0; i < n; ++i) value = value << 8 | bytes[i];
  return value;
}

}  // namespace

std::string Mp4Problem(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rbe"));
  if (!file) return std::string("cannot open it (") + std::strerror(errno) + ")";
  if (std::fseek(file.get(), 0, SEEK_END) != 0) return "cannot seek in it";
  const long end = std::ftell(file.get());
  if (end <= 0) return "it is empty";
  const uint64_t length = static_cast<uint64_t>(end);
  bool moov = false, mdat = false;
  uint64_t at = 0;
  for (int box = 0; at < length; ++box) {
    unsigned char header[16];
    if (length - at < 8 || std::fseek(file.get(), static_cast<long>(at), SEEK_SET) != 0 ||
        std::fread(header, 1, 8, file.get()) != 8) {
      return "cut short: " + std::to_string(length - at) + " bytes after the last box";
    }
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    uint64_t size = BigEndian(header, 4);
    uint64_t header_size = 8;
    if (size == 1) {  // a 64-bit size follows the type
      if (length - at < 16 || std::fread(header + 8, 1, 8, file.get()) != 8) {
        return "cut short in the " + type + " box's header";
      }
      size = BigEndian(header + 8, 8);
      header_size = 16;
    } else if (size == 0) {  // the box runs to the end of the file
      size = length - at;
    }
    // a type is four printable characters: zeros where a disk ran out are none
    for (char c : type) {
      if (c < 0x20 || c > 0x7e) return "cut short: no box at byte " + std::to_string(at);
    }
    if (box == 0 && type != "ftyp") return "no ftyp box first (a " + type + " box)";
    if (size < header_size) {
      return "the " + type + " box at byte " + std::to_string(at) + " has a size of " +
             std::to_string(size);
    }
    if (size > length - at) {
      return "cut short: the " + type + " box at byte " + std::to_string(at) + " needs " +
             std::to_string(size) + " bytes, " + std::to_string(length - at) + " are left";
    }
    moov = moov || type == "moov";
    mdat = mdat || type == "mdat";
    at += size;
  }
  if (!moov) return "no moov box (the index of its frames)";
  if (!mdat) return "no mdat box (its frames)";
  return "";
}

}  // namespace hbal
