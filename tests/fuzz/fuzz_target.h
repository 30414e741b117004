// the libFuzzer entry points of a target, all alike: HBAL_FUZZ_TARGET(Run) makes
// LLVMFuzzerInitialize (the temporaries' folder made) and LLVMFuzzerTestOneInput, which hands
// each input to hbal::fuzz::Run(bytes, folder) (fuzz_inputs.h). only the targets include it:
// HBAL_FUZZ_WORK_DIR, in the build folder, is set by CMake for them
#ifndef HBAL_TESTS_FUZZ_FUZZ_TARGET_H_
#define HBAL_TESTS_FUZZ_FUZZ_TARGET_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzz/fuzz_inputs.h"

namespace hbal::fuzz {

// the temporaries' folder
inline const std::string& WorkFolder() {
  static const std::string folder = std::string(HBAL_FUZZ_WORK_DIR) + "/scenarios";
  return folder;
}

}  // namespace hbal::fuzz

#define HBAL_FUZZ_TARGET(run)                                                           \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                                  \
    std::filesystem::create_directories(hbal::fuzz::WorkFolder());                      \
    return 0;                                                                           \
  }                                                                                     \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {             \
    hbal::fuzz::run(std::string_view(reinterpret_cast<const char*>(data), size),        \
                    hbal::fuzz::WorkFolder());                                          \
    return 0;                                                                           \
  }

#endif  // HBAL_TESTS_FUZZ_FUZZ_TARGET_H_
