# one library per pipeline stage, its sources the .cc files of its folder and its subfolders
# (src/scenario/expectations/, src/model/pose/, ...); a stage links only the stages before it.
function(hbal_stage name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*/*.cc)
  add_library(hbal_${name} ${sources})
  target_include_directories(hbal_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hbal_${name} ${ARGN})
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

hbal_stage(model PUBLIC mujoco::mujoco Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
hbal_stage(reduction PUBLIC hbal_model PRIVATE nlohmann_json::nlohmann_json)
# the qp stage: the problem, its backends and their dense kernels. libxsmm's generated kernels for
# a tick's small products (qp/small_product.h): its static library calls a blas of its own where
# it makes no kernel, the system's here (never libxsmm's libxsmmnoblas, whose dgemm_ would stand
# in for ipopt's). debian packages it for amd64 only: elsewhere the products are eigen's
find_library(XSMM_LIBRARY xsmm)
find_path(XSMM_INCLUDE_DIR libxsmm.h)
hbal_stage(qp PUBLIC hbal_reduction PRIVATE PkgConfig::IPOPT)
if(XSMM_LIBRARY AND XSMM_INCLUDE_DIR)
  find_package(BLAS REQUIRED)
  find_package(Threads REQUIRED)
  target_link_libraries(hbal_qp PRIVATE ${XSMM_LIBRARY} BLAS::BLAS Threads::Threads
                        ${CMAKE_DL_LIBS} m)
  target_include_directories(hbal_qp PRIVATE ${XSMM_INCLUDE_DIR})
  target_compile_definitions(hbal_qp PRIVATE HBAL_WITH_LIBXSMM=1)
endif()
message(STATUS "libxsmm kernels for the tick's products: ${XSMM_LIBRARY}")
hbal_stage(control PUBLIC hbal_qp)
hbal_stage(scenario PUBLIC hbal_control PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
# osmesa alone: mujoco's gl loader finds the library already in the process; no libGL
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
hbal_stage(render PUBLIC hbal_scenario PRIVATE PkgConfig::OSMESA PNG::PNG
           nlohmann_json::nlohmann_json)
# the report pages' style and scripts (render/report/), compiled into render/report_assets
set(report_assets ${CMAKE_CURRENT_SOURCE_DIR}/render/report)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${report_assets}/report.css
             ${report_assets}/report.js ${report_assets}/table.js)
file(READ ${report_assets}/report.css HBAL_REPORT_CSS)
file(READ ${report_assets}/report.js HBAL_REPORT_JS)
file(READ ${report_assets}/table.js HBAL_TABLE_JS)
configure_file(${report_assets}/report_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc
               @ONLY)
target_sources(hbal_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)

# points, sweeps, limits and studies, and the output folder a run is written into
hbal_stage(study PUBLIC hbal_render PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# the public library (docs/library.md): src/humanoid_balance's api over the stages, one shared
# library whose only exported symbols are the api's; its headers go to include/humanoid_balance
add_subdirectory(humanoid_balance)

# the commands as a library, for tests/cli; main.cc alone makes the executable
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cc)
add_library(hbal_cli ${cli_sources})
target_include_directories(hbal_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbal_cli PUBLIC hbal_study CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(hbal cli/main.cc)
target_link_libraries(hbal PRIVATE hbal_cli)
set_target_properties(hbal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# the plot scripts beside the binary, where it looks for them (render/tools_dir.h): copied to
# BUILD/tools whenever one changes, installed to share/humanoid-balance/tools
file(GLOB tool_scripts CONFIGURE_DEPENDS ${HBAL_SOURCE_DIR}/tools/*.py)
set(tool_copies)
foreach(script ${tool_scripts})
  get_filename_component(script_name ${script} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/tools/${script_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${script}
                             ${CMAKE_BINARY_DIR}/tools/${script_name}
                     DEPENDS ${script})
  list(APPEND tool_copies ${CMAKE_BINARY_DIR}/tools/${script_name})
endforeach()
add_custom_target(hbal_tools ALL DEPENDS ${tool_copies})
add_dependencies(hbal_render hbal_tools)
install(TARGETS hbal RUNTIME DESTINATION bin)
install(FILES ${tool_scripts} DESTINATION share/humanoid-balance/tools)
