# render: the Scene (plain data, built from the kinematics) and the OpenGL renderer that draws it,
# on an EGL context without a window system or on a window the app provides.

# The words of a view (camera kinds, cloud colourings and styles, view items), header only: io
# reads scene files into them without seeing the rest of render/.
add_library(kinelab_view_vocabulary INTERFACE)
target_include_directories(kinelab_view_vocabulary INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/vocabulary)
target_link_libraries(kinelab_view_vocabulary INTERFACE kinelab_model)

# No GL here: scene building, procedural and file meshes, cameras, images. Testable without a GPU.
# Mesh files are read by assimp on the desktop and by the plain STL and OBJ reader in the browser
# (which the native tests compare with assimp).
if(KINELAB_WEB)
  set(mesh_file_reader mesh_file_plain.cpp)
else()
  set(mesh_file_reader mesh_file_assimp.cpp)
  set(mesh_file_library assimp::assimp)
endif()
add_library(kinelab_scene STATIC
  arm_bodies.cpp
  camera.cpp
  colour_map.cpp
  font_file.cpp
  glyph_atlas.cpp
  image.cpp
  label_layout.cpp
  link_meshes.cpp
  ${mesh_file_reader}
  plain_mesh_reader.cpp
  procedural_shapes.cpp
  scene_builder.cpp
  triangle_mesh.cpp
  workspace_display.cpp
)
target_include_directories(kinelab_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_scene PUBLIC kinelab_kinematics kinelab_view_vocabulary PRIVATE kinelab_file_output ${mesh_file_library} PNG::PNG PkgConfig::stb kinelab_warnings)

# The renderer; the headless EGL context and platform on the desktop only (the page has its canvas).
if(NOT KINELAB_WEB)
  set(headless_sources egl_context.cpp headless_platform.cpp)
  set(headless_library OpenGL::EGL)
endif()
add_library(kinelab_render STATIC ${headless_sources} offscreen_target.cpp renderer.cpp shader_program.cpp)
target_link_libraries(kinelab_render PUBLIC kinelab_scene OpenGL::OpenGL ${headless_library} PRIVATE PkgConfig::stb kinelab_warnings)
target_compile_definitions(kinelab_render PRIVATE KINELAB_SHADER_DIR="${KINELAB_SHADER_DIR}")

# Writes the seed SCARA's committed mesh files (see the tool's comment for when to run it).
if(NOT KINELAB_WEB)
  add_executable(kinelab-make-seed-scara-meshes tools/make_seed_scara_meshes.cpp)
  target_link_libraries(kinelab-make-seed-scara-meshes PRIVATE kinelab_scene kinelab_warnings)
  set_target_properties(kinelab-make-seed-scara-meshes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
