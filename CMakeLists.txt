cmake_minimum_required(VERSION 3.22)
project(humanoid_balance VERSION 0.1.0 LANGUAGES C CXX)
set(HBAL_VERSION ${PROJECT_VERSION})  # the installed library's (src/humanoid_balance)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# the stages' static libraries go into the shared public library too (src/humanoid_balance);
# without semantic interposition their calls stay as direct as in the executable's
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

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
# so the library is found by hand: debian's 2.2.2, or a mujoco 3.x installed under
# HBAL_MUJOCO_ROOT (-D or the environment; docs/reference.md#mujoco-3), found there only
set(HBAL_MUJOCO_ROOT "$ENV{HBAL_MUJOCO_ROOT}" CACHE PATH
    "prefix of a mujoco 3.x install (PREFIX/include/mujoco, PREFIX/lib); empty: the system's")
# a build folder configured again with another root finds the library again
if(NOT "${HBAL_MUJOCO_ROOT}" STREQUAL "${HBAL_MUJOCO_ROOT_FOUND}")
  unset(MUJOCO_INCLUDE_DIR CACHE)
  unset(MUJOCO_LIBRARY CACHE)
endif()
set(HBAL_MUJOCO_ROOT_FOUND "${HBAL_MUJOCO_ROOT}" CACHE INTERNAL "the root MUJOCO_* were found in")
if(HBAL_MUJOCO_ROOT)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h PATHS "${HBAL_MUJOCO_ROOT}/include" REQUIRED
            NO_DEFAULT_PATH)
  find_library(MUJOCO_LIBRARY mujoco PATHS "${HBAL_MUJOCO_ROOT}/lib" "${HBAL_MUJOCO_ROOT}/lib64"
               REQUIRED NO_DEFAULT_PATH)
else()
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
  find_library(MUJOCO_LIBRARY mujoco REQUIRED)
endif()
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
# the header's version (222 for 2.2.2, 3005000 for 3.5.0): tests whose outcome differs by
# version name it (tests/CMakeLists.txt)
file(STRINGS "${MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" mujoco_version_line
     REGEX "^#define mjVERSION_HEADER [0-9]+")
string(REGEX REPLACE "^#define mjVERSION_HEADER ([0-9]+).*" "\\1" HBAL_MUJOCO_VERSION_HEADER
       "${mujoco_version_line}")
if(HBAL_MUJOCO_VERSION_HEADER LESS 300)
  set(HBAL_MUJOCO3 OFF)
else()
  set(HBAL_MUJOCO3 ON)
endif()
# a library outside the system's folders is found at run time through the binaries' rpath, that
# folder alone in the build and installed (cmake's own build rpath would add an empty entry: the
# working directory)
get_filename_component(mujoco_library_dir "${MUJOCO_LIBRARY}" DIRECTORY)
# (and the public library's folder, lib/ beside bin/, tests/ and python/ alike)
if(HBAL_MUJOCO_ROOT)
  set(CMAKE_INSTALL_RPATH "${mujoco_library_dir};\$ORIGIN/../lib")
  set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
endif()
message(STATUS "mujoco: ${MUJOCO_LIBRARY} (mjVERSION_HEADER ${HBAL_MUJOCO_VERSION_HEADER})")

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
