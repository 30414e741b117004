cmake_minimum_required(VERSION 3.22)
project(humanoid_balance LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# x86-64-v3 (AVX2, FMA) when the machine that builds has it: Eigen's small products make a
# controller tick ~20 % faster (README, Speed). elsewhere, or with -DHBAL_X86_64_V3=OFF, the
# baseline x86-64 of debian's own packages
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                      HBAL_BUILD_CPU_IS_X86_64_V3)
option(HBAL_X86_64_V3 "compile for x86-64-v3 (AVX2, FMA)" ${HBAL_BUILD_CPU_IS_X86_64_V3})
if(HBAL_X86_64_V3)
  add_compile_options(-march=x86-64-v3)
endif()
message(STATUS "x86-64-v3 (AVX2, FMA): ${HBAL_X86_64_V3}")

# debian's mujocoConfig.cmake names a qhull include folder that its package does not ship,
# so the library is found by hand.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# path of the repository, for tests that read mjcf/ and scenarios/
set(HBAL_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# -DHBAL_FUZZ=ON (clang; tools/fuzz.sh): every hbal_* library instrumented for libFuzzer,
# ASan and UBSan (UB aborts), and the targets of tests/fuzz
option(HBAL_FUZZ "build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(HBAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HBAL_FUZZ needs clang: CC=clang-14 CXX=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
if(HBAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
