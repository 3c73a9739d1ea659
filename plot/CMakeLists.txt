# plot: the plots' maths and layout as plain data (nice ticks, log decades, zoom and pan, the
# picture of a figure, SVG). No GL, no ImGui: the app paints a picture with ImGui's draw list.
add_library(kinelab_plot STATIC
  axis_range.cpp
  axis_ticks.cpp
  plot_figure.cpp
  plot_layout.cpp
  plot_legend.cpp
  svg_writer.cpp
)
target_include_directories(kinelab_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_plot PRIVATE kinelab_warnings)
