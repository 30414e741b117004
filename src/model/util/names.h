// name lists in messages.
#ifndef HBAL_MODEL_UTIL_NAMES_H_
#define HBAL_MODEL_UTIL_NAMES_H_

#include <string>
#include <vector>

namespace hbal {

// "a, b, c" (empty for none)
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_NAMES_H_
