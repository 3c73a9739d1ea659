# typeset: LaTeX maths (the subset the derivations and lessons write) read, laid out and drawn as
# plain primitives, as plot/ does for plots: the Derivation panel, the page, SVG and PNG exports
# and the lessons' captions share it. No GL, no ImGui: the app paints a picture with its draw list.
add_library(kinelab_typeset STATIC
  math_layout.cpp
  math_reader.cpp
  math_svg.cpp
  math_symbols.cpp
)
target_include_directories(kinelab_typeset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_typeset PUBLIC kinelab_plot PRIVATE kinelab_warnings)
