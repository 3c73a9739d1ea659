# render: the Scene (plain data, built from the kinematics; scene/) and the OpenGL renderer that
# draws it (gl/), on an EGL context without a window system or on a window the app provides. Two
# targets with an include directory each: a layer that takes scenes sees no GL header.

# No GL here: scene building, procedural and file meshes, cameras, images. Testable without a GPU.
# Mesh files are read by assimp on the desktop and by the plain STL and OBJ reader in the browser
# (which the native tests compare with assimp).
if(KINELAB_WEB)
  set(mesh_file_reader scene/mesh_file_plain.cpp)
else()
  set(mesh_file_reader scene/mesh_file_assimp.cpp)
  set(mesh_file_library assimp::assimp)
endif()
add_library(kinelab_scene STATIC
  scene/arm_bodies.cpp
  scene/camera.cpp
  scene/colour_map.cpp
  scene/construction_drawing.cpp
  scene/font_file.cpp
  scene/caption_layout.cpp
  scene/glyph_atlas.cpp
  scene/image.cpp
  scene/label_layout.cpp
  scene/link_meshes.cpp
  ${mesh_file_reader}
  scene/plain_mesh_reader.cpp
  scene/procedural_shapes.cpp
  scene/scene_builder.cpp
  scene/scene_drawing.cpp
  scene/triangle_mesh.cpp
  scene/workspace_display.cpp
)
target_include_directories(kinelab_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene)
target_link_libraries(kinelab_scene PUBLIC kinelab_kinematics kinelab_view_vocabulary PRIVATE kinelab_file_output ${mesh_file_library} PNG::PNG PkgConfig::stb kinelab_warnings)

# The renderer; the headless EGL context and platform on the desktop only (the page has its canvas).
if(NOT KINELAB_WEB)
  set(headless_sources gl/egl_context.cpp gl/headless_platform.cpp)
  set(headless_library OpenGL::EGL)
endif()
add_library(kinelab_render STATIC ${headless_sources} gl/offscreen_target.cpp gl/renderer.cpp gl/shader_program.cpp)
target_include_directories(kinelab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gl)
target_link_libraries(kinelab_render PUBLIC kinelab_scene OpenGL::OpenGL ${headless_library} PRIVATE PkgConfig::stb kinelab_warnings)
target_compile_definitions(kinelab_render PRIVATE KINELAB_SHADER_DIR="${KINELAB_SHADER_DIR}")

# Writes the seed SCARA's committed mesh files (see the tool's comment for when to run it).
if(NOT KINELAB_WEB)
  add_executable(kinelab-make-seed-scara-meshes tools/make_seed_scara_meshes.cpp)
  target_link_libraries(kinelab-make-seed-scara-meshes PRIVATE kinelab_scene kinelab_warnings)
  set_target_properties(kinelab-make-seed-scara-meshes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
