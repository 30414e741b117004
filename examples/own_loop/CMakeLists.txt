# an example of your own mujoco loop balanced by humanoid-balance's controller, built against an
# installed copy alone:
#   cmake -S examples/own_loop -B build-own -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-own
cmake_minimum_required(VERSION 3.22)
project(own_loop LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(humanoid_balance REQUIRED)
add_executable(own_loop own_loop.cc)
target_link_libraries(own_loop PRIVATE humanoid_balance::control)
