# base: two small rooms below io/ and render/, each a target with an include directory of its own,
# so that a layer that needs one of them sees nothing else of the layers beside it.

# Writing files all or nothing (POSIX only): every layer that writes (images, clouds, logs, robots).
add_library(kinelab_file_output STATIC files/atomic_file.cpp)
target_include_directories(kinelab_file_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/files)
target_link_libraries(kinelab_file_output PRIVATE kinelab_warnings)

# The words of a view (camera kinds, cloud colourings and styles, view items), header only: scene
# files (io/) and the renderer's scenes (render/) say them, and so will a lesson's steps.
add_library(kinelab_view_vocabulary INTERFACE)
target_include_directories(kinelab_view_vocabulary INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/view)
target_link_libraries(kinelab_view_vocabulary INTERFACE kinelab_model)
