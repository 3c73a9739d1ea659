# kinematics: pure Eigen (robot and scene files are read in formats/, on top of this).
add_library(kinelab_kinematics STATIC
  dh_table.cpp
  clik.cpp
  elementary_transform.cpp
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
