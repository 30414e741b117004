// a fresh folder for one test's files, removed with everything in it when the test ends, so the
// suite leaves nothing behind (issue 16: it left ~60 /tmp/hbal_*.yaml files).
#ifndef HBAL_TESTS_TEMP_DIR_H_
#define HBAL_TESTS_TEMP_DIR_H_

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace hbal::testing {

// the folder temporaries go under: $TMPDIR when set, else the build folder's test_tmp/
// (HBAL_TEST_TMP_DIR, set by tests/CMakeLists.txt), else the working directory
inline std::string TempRoot() {
  const char* tmpdir = std::getenv("TMPDIR");
  if (tmpdir != nullptr && *tmpdir != '\0') return tmpdir;
#ifdef HBAL_TEST_TMP_DIR
  return HBAL_TEST_TMP_DIR;
#else
  return std::filesystem::current_path().string();
#endif
}

class ScopedTempDir {
 public:
  // mkdtemp of ROOT/hbal_PREFIX_XXXXXX; throws when the folder cannot be made
  explicit ScopedTempDir(const std::string& prefix = "test") {
    const std::string root = TempRoot();
    std::error_code error;
    std::filesystem::create_directories(root, error);
    std::string name = root + "/hbal_" + prefix + "_XXXXXX";
    if (mkdtemp(name.data()) == nullptr) {
      throw std::runtime_error(name + ": mkdtemp: " + std::strerror(errno));
    }
    path_ = name;
  }
  ~ScopedTempDir() {
    std::error_code error;  // a destructor must not throw; a leftover is only litter
    std::filesystem::remove_all(path_, error);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::string& path() const { return path_; }
  // FOLDER/name
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  // writes text to FOLDER/name and returns its path
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string file = File(name);
    std::ofstream(file) << text;
    return file;
  }

 private:
  std::string path_;
};

}  // namespace hbal::testing

#endif  // HBAL_TESTS_TEMP_DIR_H_
