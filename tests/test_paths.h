// paths of the repository's model and scenario files, for tests.
#ifndef HBAL_TESTS_TEST_PATHS_H_
#define HBAL_TESTS_TEST_PATHS_H_

#include <string>

namespace hbal::testing {

inline std::string RepoPath(const std::string& relative) {
  return std::string(HBAL_SOURCE_DIR) + "/" + relative;
}
inline std::string HumanoidPath() { return RepoPath("mjcf/humanoid.xml"); }

}  // namespace hbal::testing

#endif  // HBAL_TESTS_TEST_PATHS_H_
