# formats: Kinelab's files. Reading robot and scene files (YAML through yaml-cpp, which nothing
# outside yaml_document.cpp sees), and writing any file all or nothing.

# Writing files atomically: POSIX only, used by every layer that writes (images, clouds, logs).
add_library(kinelab_file_output STATIC atomic_file.cpp)
target_include_directories(kinelab_file_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_file_output PRIVATE kinelab_warnings)

add_library(kinelab_formats STATIC
  ets_text.cpp
  robot_file.cpp
  robot_library.cpp
  scene_file.cpp
  yaml_document.cpp
  yaml_fields.cpp
)
target_include_directories(kinelab_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_formats PUBLIC kinelab_kinematics PRIVATE yaml-cpp kinelab_warnings)
target_compile_definitions(kinelab_formats PRIVATE KINELAB_ASSET_DIR="${KINELAB_ASSET_DIR}")
