add_executable(hbal_bench dynamics_bench.cc reduction_bench.cc)
target_link_libraries(hbal_bench PRIVATE hbal_reduction benchmark::benchmark
                      benchmark::benchmark_main)
target_compile_definitions(hbal_bench PRIVATE HBAL_SOURCE_DIR="${HBAL_SOURCE_DIR}")
set_target_properties(hbal_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
