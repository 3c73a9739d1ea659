# kinematics: pure Eigen, in five rooms, each its own target with its own include directory, so
# that a header of a later room cannot be included by an earlier one (robot and scene files are
# read and written in io/, on top of them).

# The robot as data: joints, D-H tables, elementary transforms, screws, rotations and the checked
# ranges and sizes every input passes through.
add_library(kinelab_model STATIC
  model/decimal_text.cpp
  model/dh_conversion.cpp
  model/dh_table.cpp
  model/elementary_transform.cpp
  model/kinematic_chain.cpp
  model/number_range.cpp
  model/orientation.cpp
  model/rigid_transform.cpp
  model/robot.cpp
)
target_include_directories(kinelab_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/model)
target_link_libraries(kinelab_model PUBLIC Eigen3::Eigen PRIVATE kinelab_warnings)

# What a robot does at a configuration: forward kinematics, Jacobians, inverse kinematics, the
# reachable workspace.
add_library(kinelab_motion STATIC
  motion/batch_kinematics.cpp
  motion/description_conversion.cpp
  motion/fk_comparison.cpp
  motion/forward_kinematics.cpp
  motion/ik_status.cpp
  motion/jacobian.cpp
  motion/numerical_ik.cpp
  motion/radial_reach.cpp
  motion/rotation_subproblems.cpp
  motion/scara_ik.cpp
  motion/spherical_wrist_ik.cpp
  motion/workspace.cpp
)
target_include_directories(kinelab_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/motion)
find_package(Threads REQUIRED)
target_link_libraries(kinelab_motion PUBLIC kinelab_model PRIVATE Threads::Threads kinelab_warnings)

# Paths through waypoints: segments, timing laws, the plan they are built from, their feasibility.
add_library(kinelab_paths STATIC
  paths/path.cpp
  paths/path_feasibility.cpp
  paths/path_plan.cpp
  paths/path_reach.cpp
  paths/timing_law.cpp
)
target_include_directories(kinelab_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/paths)
target_link_libraries(kinelab_paths PUBLIC kinelab_motion PRIVATE kinelab_warnings)

# Closed-loop inverse kinematics along a path.
add_library(kinelab_clik STATIC clik/clik.cpp clik/clik_runaway.cpp)
target_include_directories(kinelab_clik PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/clik)
target_link_libraries(kinelab_clik PUBLIC kinelab_paths PRIVATE kinelab_warnings)

# Symbolic kinematics: D-H products and their Jacobians multiplied out in the joint variables, parameters
# as numbers or kept symbols.
add_library(kinelab_symbolic STATIC
  symbolic/cancel_scope.cpp
  symbolic/derivation.cpp
  symbolic/formula.cpp
  symbolic/formula_vector.cpp
  symbolic/ik_formulas.cpp
  symbolic/polynomial_text.cpp
  symbolic/scara_ik_formulas.cpp
  symbolic/symbolic_analytical.cpp
  symbolic/symbolic_chain.cpp
  symbolic/symbolic_dh.cpp
  symbolic/symbolic_ets.cpp
  symbolic/symbolic_jacobian.cpp
  symbolic/symbolic_screws.cpp
  symbolic/symbolic_transform.cpp
  symbolic/trig_polynomial.cpp
  symbolic/wrist_ik_formulas.cpp
)
target_include_directories(kinelab_symbolic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/symbolic)
target_link_libraries(kinelab_symbolic PUBLIC kinelab_motion PRIVATE kinelab_warnings)

# Teaching: a student's D-H table checked against the robot.
add_library(kinelab_teaching STATIC
  teaching/convention_comparison.cpp
  teaching/dh_check.cpp
  teaching/dh_construction.cpp
  teaching/dh_frame_check.cpp
  teaching/value_text.cpp
)
target_include_directories(kinelab_teaching PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/teaching)
target_link_libraries(kinelab_teaching PUBLIC kinelab_motion PRIVATE kinelab_warnings)

# All of them, for the layers above.
add_library(kinelab_kinematics INTERFACE)
target_link_libraries(kinelab_kinematics INTERFACE kinelab_clik kinelab_symbolic kinelab_teaching)
