// libFuzzer target: an MJCF text loaded and 10 steps run under a balance controller made for
// it (fuzz_inputs.h, RunMjcfStep): mujoco's parser and compiler, the model checks, the
// reduction, the controller's set-up and its first steps. built with -DHBAL_FUZZ=ON, run by
// tools/fuzz.sh; every hbal::Error (mujoco's own errors among them) is an expected outcome.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/fuzz_inputs.h"

namespace {

// the temporaries' folder, in the build folder (HBAL_FUZZ_WORK_DIR, set by CMake)
const std::string& Folder() {
  static const std::string folder = std::string(HBAL_FUZZ_WORK_DIR) + "/scenarios";
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::filesystem::create_directories(Folder());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hbal::fuzz::RunMjcfStep(std::string_view(reinterpret_cast<const char*>(data), size), Folder());
  return 0;
}
