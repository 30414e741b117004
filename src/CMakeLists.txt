# one library per pipeline stage; a stage links only the stages before it.
add_library(hbal_model
  model/constrained_dynamics.cc
  model/contact_ik.cc
  model/holding_torque.cc
  model/robot.cc
  model/sole.cc
  model/tangent.cc)
target_include_directories(hbal_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbal_model PUBLIC mujoco::mujoco Eigen3::Eigen)

add_library(hbal_reduction
  reduction/linearization.cc
  reduction/mode_selection.cc
  reduction/model_io.cc
  reduction/reduced_model.cc
  reduction/sampled_terms.cc)
target_link_libraries(hbal_reduction PUBLIC hbal_model PRIVATE nlohmann_json::nlohmann_json)

add_executable(hbal
  cli/derive_command.cc
  cli/info_command.cc
  cli/main.cc
  cli/modes_command.cc
  cli/names.cc)
target_link_libraries(hbal PRIVATE hbal_reduction CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(hbal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
