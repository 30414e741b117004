# libFuzzer targets (-DHBAL_FUZZ=ON, clang; tools/fuzz.sh runs them): every NAME_fuzz.cc is an
# executable NAME_fuzz linked with the instrumented stage it reads for (model_io: hbal_reduction,
# the others hbal_scenario). the top CMakeLists.txt instruments every hbal_* library with
# -fsanitize=fuzzer-no-link,address,undefined.

# temporaries live in fuzz_work/scenarios; fuzz_work/mjcf is the repository's mjcf/, so a
# scenario's robot: ../mjcf/humanoid.xml resolves as it does from scenarios/
set(HBAL_FUZZ_WORK_DIR ${CMAKE_BINARY_DIR}/fuzz_work)
file(MAKE_DIRECTORY ${HBAL_FUZZ_WORK_DIR}/scenarios)
if(NOT EXISTS ${HBAL_FUZZ_WORK_DIR}/mjcf)
  file(CREATE_LINK ${HBAL_SOURCE_DIR}/mjcf ${HBAL_FUZZ_WORK_DIR}/mjcf SYMBOLIC)
endif()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  if(name STREQUAL "model_io_fuzz")
    target_link_libraries(${name} PRIVATE hbal_reduction)
  else()
    target_link_libraries(${name} PRIVATE hbal_scenario)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE HBAL_FUZZ_WORK_DIR="${HBAL_FUZZ_WORK_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
