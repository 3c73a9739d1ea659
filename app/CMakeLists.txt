# app: the kinelab executable: the command-line front end, and headless rendering over render/.
add_library(kinelab_cli STATIC
  core/document_history.cpp
  core/frame_scene.cpp
  core/results_worker.cpp
  core/scene_document.cpp
  core/scene_results.cpp
  core/view_state.cpp
  clik_commands.cpp
  cloud_export.cpp
  command_line.cpp
  commands.cpp
  csv_export.cpp
  json_writer.cpp
  kinematics_commands.cpp
  render_command.cpp
  render_request.cpp
  robot_file_writer.cpp
  text_report.cpp
  glfw_platform.cpp
  ui/app_frame.cpp
  ui/app_state.cpp
  ui/clik_panel.cpp
  ui/gui.cpp
  ui/imgui_layer.cpp
  ui/jog_panel.cpp
  ui/path_panel.cpp
  ui/plots_panel.cpp
  ui/pose_panel.cpp
  ui/robot_panel.cpp
  ui/settings.cpp
  ui/widgets.cpp
  ui/workspace_panel.cpp
)
target_include_directories(kinelab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
# Debian's libimgui.a carries the GLFW and OpenGL3 backends; it needs stb, and its OpenGL3 loader
# opens libGL.so.1 at run time.
target_link_libraries(kinelab_cli PUBLIC kinelab_kinematics kinelab_formats kinelab_file_output kinelab_render
                      PRIVATE PkgConfig::imgui PkgConfig::stb glfw ${CMAKE_DL_LIBS} kinelab_warnings)

add_executable(kinelab main.cpp)
target_link_libraries(kinelab PRIVATE kinelab_cli kinelab_warnings)
set_target_properties(kinelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
