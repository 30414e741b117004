file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# the counting allocator is the tests' (tests/allocation_count.cc)
add_executable(hbal_bench ${bench_sources} ${HBAL_SOURCE_DIR}/tests/allocation_count.cc)
target_link_libraries(hbal_bench PRIVATE hbal_render benchmark::benchmark
                      benchmark::benchmark_main)
target_compile_definitions(hbal_bench PRIVATE HBAL_SOURCE_DIR="${HBAL_SOURCE_DIR}"
                           HBAL_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test_tmp")
set_target_properties(hbal_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
