#include "model/util/utf8.h"

namespace hbal {

bool IsValidUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    int more = 0;
    unsigned char low = 0x80, high = 0xbf;  // the range of the first continuation byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xc2 && c <= 0xdf) {
      more = 1;
    } else if (c >= 0xe0 && c <= 0xef) {
      more = 2;
      if (c == 0xe0) low = 0xa0;   // overlong
      if (c == 0xed) high = 0x9f;  // surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
      more = 3;
      if (c == 0xf0) low = 0x90;   // overlong
      if (c == 0xf4) high = 0x8f;  // past U+10FFFF
    } else {
      return false;
    }
    if (i + more >= n) return false;  // cut short
    for (int k = 1; k <= more; ++k) {
      const unsigned char b = s[i + k];
      if (k == 1 ? (b < low || b > high) : (b < 0x80 || b > 0xbf)) return false;
    }
    i += more + 1;
  }
  return true;
}

}  // namespace hbal
