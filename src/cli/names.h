// comma-separated name lists on the command line.
#ifndef HBAL_CLI_NAMES_H_
#define HBAL_CLI_NAMES_H_

#include <string>
#include <vector>

namespace hbal {

std::vector<std::string> SplitNames(const std::string& list);

}  // namespace hbal

#endif  // HBAL_CLI_NAMES_H_
