// libFuzzer target: the scenario loader (LoadScenario): the input is a scenario file.
// built with -DHBAL_FUZZ=ON, run by tools/fuzz.sh; every hbal::Error is an expected outcome.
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
  hbal::fuzz::RunScenarioLoader(
      std::string_view(reinterpret_cast<const char*>(data), size), Folder());
  return 0;
}
