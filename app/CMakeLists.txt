# app: the kinelab executable: the command-line front end, and headless rendering over render/.
add_library(kinelab_cli STATIC
  clik_commands.cpp
  cloud_export.cpp
  command_line.cpp
  csv_export.cpp
  json_writer.cpp
  kinematics_commands.cpp
  prepared_scene.cpp
  render_command.cpp
  render_request.cpp
  text_report.cpp
)
target_include_directories(kinelab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_cli PUBLIC kinelab_kinematics kinelab_robot_files kinelab_render PRIVATE kinelab_warnings)

add_executable(kinelab main.cpp)
target_link_libraries(kinelab PRIVATE kinelab_cli kinelab_warnings)
set_target_properties(kinelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
