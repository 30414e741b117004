// error type of every stage: one line that names the file, key or value at fault.
#ifndef HBAL_MODEL_UTIL_ERROR_H_
#define HBAL_MODEL_UTIL_ERROR_H_

#include <stdexcept>
#include <string>

namespace hbal {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_ERROR_H_
