// the library's error: the one line hbal prints after "hbal: error: ", naming the file and line,
// key or value at fault.
#ifndef HUMANOID_BALANCE_ERROR_H_
#define HUMANOID_BALANCE_ERROR_H_

#include <stdexcept>
#include <string>

namespace humanoid_balance {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace humanoid_balance

#endif  // HUMANOID_BALANCE_ERROR_H_
