# libhumanoid_balance.so: the api's sources over the stages' static libraries, whose symbols stay
# inside (--exclude-libs); used through the targets humanoid_balance::reduction and ::control
file(GLOB api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(humanoid_balance SHARED ${api_sources})
target_include_directories(humanoid_balance PUBLIC
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                           $<INSTALL_INTERFACE:include>)
target_link_libraries(humanoid_balance PUBLIC mujoco::mujoco Eigen3::Eigen PRIVATE hbal_scenario)
target_link_options(humanoid_balance PRIVATE -Wl,--exclude-libs,ALL)
# in BUILD/lib as installed in PREFIX/lib: the binaries' rpath $ORIGIN/../lib finds it in both
set_target_properties(humanoid_balance PROPERTIES VERSION ${HBAL_VERSION} SOVERSION 0
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# eigen's heap alignment is part of the api's abi (its matrices cross it): a library built for
# avx2 allocates 32-byte aligned, and so must the code that frees its matrices
if(HBAL_X86_64_V3)
  target_compile_definitions(humanoid_balance INTERFACE EIGEN_MAX_ALIGN_BYTES=32)
endif()
# the two targets a user names, one library behind both
add_library(humanoid_balance_reduction INTERFACE)
target_link_libraries(humanoid_balance_reduction INTERFACE humanoid_balance)
set_target_properties(humanoid_balance_reduction PROPERTIES EXPORT_NAME reduction)
add_library(humanoid_balance_control INTERFACE)
target_link_libraries(humanoid_balance_control INTERFACE humanoid_balance)
set_target_properties(humanoid_balance_control PROPERTIES EXPORT_NAME control)
add_library(humanoid_balance::reduction ALIAS humanoid_balance_reduction)
add_library(humanoid_balance::control ALIAS humanoid_balance_control)

set(public_headers controller.h error.h humanoid_balance.h reduced_model.h scenario_run.h)
list(TRANSFORM public_headers PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

include(GNUInstallDirs)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/humanoid_balance)
install(TARGETS humanoid_balance humanoid_balance_reduction humanoid_balance_control
        EXPORT humanoid_balance_targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${public_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/humanoid_balance)
install(EXPORT humanoid_balance_targets NAMESPACE humanoid_balance:: DESTINATION ${config_dir})
configure_file(humanoid_balanceConfig.cmake.in
               ${CMAKE_CURRENT_BINARY_DIR}/humanoid_balanceConfig.cmake @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/humanoid_balanceConfigVersion.cmake
                                 VERSION ${HBAL_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/humanoid_balanceConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/humanoid_balanceConfigVersion.cmake
        DESTINATION ${config_dir})

# the python module (python/module.cc) beside the library: lib/python3/dist-packages, which
# debian's python3 reads under /usr/local
set(PYBIND11_FINDPYTHON ON)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # debian's, with numpy and pytest
endif()
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(humanoid_balance_python MODULE python/module.cc)
target_link_libraries(humanoid_balance_python PRIVATE humanoid_balance)
set_target_properties(humanoid_balance_python PROPERTIES
  OUTPUT_NAME humanoid_balance
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/../..;${CMAKE_INSTALL_RPATH}")
set(HBAL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the python module's folder")
set(HBAL_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the python the module is for")
install(TARGETS humanoid_balance_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
add_library(hbal_humanoid_balance ALIAS humanoid_balance)  # for tests/humanoid_balance

# under mujoco 3: the engine plugin humanoid_balance.balance (plugin/balance_plugin.cc), a library
# mujoco loads (mj_loadPluginLibrary, or the plugin folder of mujoco's own tools)
if(HBAL_MUJOCO3)
  add_library(humanoid_balance_plugin MODULE plugin/balance_plugin.cc)
  target_link_libraries(humanoid_balance_plugin PRIVATE humanoid_balance)
  set_target_properties(humanoid_balance_plugin PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugin
    INSTALL_RPATH "$ORIGIN/..;${CMAKE_INSTALL_RPATH}")
  install(TARGETS humanoid_balance_plugin
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mujoco_plugin)
endif()
