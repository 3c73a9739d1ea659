# kinematics: pure Eigen. The YAML reader for robot files is its own small target on top.
add_library(kinelab_kinematics STATIC
  dh_table.cpp
  clik.cpp
  elementary_transform.cpp
  ets_text.cpp
  forward_kinematics.cpp
  jacobian.cpp
  kinematic_chain.cpp
  number_range.cpp
  numerical_ik.cpp
  orientation.cpp
  path.cpp
  path_feasibility.cpp
  path_plan.cpp
  rigid_transform.cpp
  robot.cpp
  scara_ik.cpp
  timing_law.cpp
  workspace.cpp
)
target_include_directories(kinelab_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(kinelab_kinematics PUBLIC Eigen3::Eigen PRIVATE Threads::Threads kinelab_warnings)

add_library(kinelab_robot_files STATIC
  robot_file.cpp
  robot_library.cpp
  scene_file.cpp
  yaml_document.cpp
  yaml_fields.cpp
)
target_link_libraries(kinelab_robot_files PUBLIC kinelab_kinematics PRIVATE yaml-cpp kinelab_warnings)
target_compile_definitions(kinelab_robot_files PRIVATE KINELAB_ASSET_DIR="${KINELAB_ASSET_DIR}")
