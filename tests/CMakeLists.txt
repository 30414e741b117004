include(GoogleTest)

# hbal_test(NAME SOURCE LIBRARIES...): one gtest executable, its cases registered in ctest
function(hbal_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE HBAL_SOURCE_DIR="${HBAL_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

hbal_test(robot_test model/robot_test.cc hbal_model)
hbal_test(constrained_dynamics_test model/constrained_dynamics_test.cc hbal_model)
hbal_test(holding_torque_test model/holding_torque_test.cc hbal_model)

# the command line: outputs and one-line errors
add_test(NAME cli.info COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/info_test.sh $<TARGET_FILE:hbal>
         ${HBAL_SOURCE_DIR})
add_test(NAME cli.bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh
         $<TARGET_FILE:hbal> ${HBAL_SOURCE_DIR})

hbal_test(mode_selection_test reduction/mode_selection_test.cc hbal_reduction)
hbal_test(linearization_test reduction/linearization_test.cc hbal_reduction)
hbal_test(reduced_model_test reduction/reduced_model_test.cc hbal_reduction)
add_test(NAME cli.derive COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/derive_test.sh
         $<TARGET_FILE:hbal> ${HBAL_SOURCE_DIR})
