// whether a string is valid UTF-8: json files (summary.json, MODEL.json) hold only that.
#ifndef HBAL_MODEL_UTIL_UTF8_H_
#define HBAL_MODEL_UTIL_UTF8_H_

#include <string>

namespace hbal {

// RFC 3629: no overlong forms, no surrogates, nothing past U+10FFFF
bool IsValidUtf8(const std::string& text);

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_UTF8_H_
