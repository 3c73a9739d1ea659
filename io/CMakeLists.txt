# io: Kinelab's files, read and written. Robot, scene and lesson files (a lesson's captions' maths
# checked by typeset/'s reader) (YAML: yaml-cpp is seen by
# yaml/yaml_document.cpp, which reads through its events into our own node tree, and by the writers,
# which use its emitter), URDF (tinyxml2), the CLIK log and the workspace cloud; written all or
# nothing through base/files.

add_library(kinelab_io STATIC
  cloud_export.cpp
  csv_export.cpp
  ets_text.cpp
  lesson_file.cpp
  lesson_file_writer.cpp
  lesson_task.cpp
  package_path.cpp
  robot_file.cpp
  robot_file_writer.cpp
  robot_library.cpp
  scene_file.cpp
  scene_motion_reader.cpp
  scene_file_writer.cpp
  text_file.cpp
  urdf_file.cpp
  urdf_file_writer.cpp
  yaml/yaml_document.cpp
  yaml/yaml_fields.cpp
)
# io/yaml/ (the YAML node tree, its field readers and the emitter's helpers) is io's own: the
# rooms above read and write files through the headers here, never through YAML.
target_include_directories(kinelab_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/yaml)
# URDF: tinyxml2, which keeps each element's line for messages.
if(NOT KINELAB_WEB)  # the browser build compiles it from Debian's source (web/dependencies.cmake)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
endif()
target_link_libraries(kinelab_io PUBLIC kinelab_kinematics kinelab_view_vocabulary kinelab_file_output PRIVATE yaml-cpp PkgConfig::TINYXML2 kinelab_typeset kinelab_warnings)
target_compile_definitions(kinelab_io PRIVATE KINELAB_ASSET_DIR="${KINELAB_ASSET_DIR}")
