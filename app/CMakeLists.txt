# app: the kinelab executable, in five targets with their own include directories (an upward
# include does not compile): core (document, results, view; no GL, no ImGui, no command line),
# request (what a command line or a URL asks for, and its usage errors), ui (the ImGui app,
# windowed through GLFW or headless), cli_core (the commands without GL) and cli (the rest of the
# command line, which also starts the ui).

# The app's state without widgets: what the user authored, what is computed from it (off the
# frame, on a worker thread), how it is looked at, and the only way from those to a Scene.
add_library(kinelab_app_core STATIC
  core/clik_figures.cpp
  core/derivation_notation.cpp
  core/derivation_sheet.cpp
  core/derivation_steps.cpp
  core/derivation_worker.cpp
  core/derived_table.cpp
  core/document_history.cpp
  core/frame_scene.cpp
  core/ik_branches.cpp
  core/jog_solver.cpp
  core/lesson_check.cpp
  core/lesson_tasks.cpp
  core/path_authoring.cpp
  core/path_start.cpp
  core/quantile.cpp
  core/results_worker.cpp
  core/scene_document.cpp
  core/scene_results.cpp
  core/view_state.cpp
)
target_include_directories(kinelab_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
find_package(Threads REQUIRED)
target_link_libraries(kinelab_app_core PUBLIC kinelab_io kinelab_scene kinelab_plot kinelab_typeset Threads::Threads PRIVATE kinelab_warnings)

# What `kinelab render` and the page's URL ask for (subject, size, time, q, camera, view items) and
# how it applies over a document; the usage errors that name the option at fault.
add_library(kinelab_app_request STATIC request/render_request.cpp request/usage_error.cpp)
target_include_directories(kinelab_app_request PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/request)
target_link_libraries(kinelab_app_request PUBLIC kinelab_app_core PRIVATE kinelab_warnings)

# Stills without the app's panels, headless: a scene's frame through EGL, a plot as SVG (no ImGui,
# so the Python module links it).
add_library(kinelab_app_still STATIC still/plot_svg.cpp still/ui_font.cpp $<$<NOT:$<BOOL:${KINELAB_WEB}>>:still/scene_still.cpp>)
target_include_directories(kinelab_app_still PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/still)
target_link_libraries(kinelab_app_still PUBLIC kinelab_app_request kinelab_render PRIVATE kinelab_warnings)

# The interactive app: panels, plots, the frame, the GLFW window and the headless stills and bench.
# Debian's libimgui.a carries the GLFW and OpenGL3 backends; it needs stb, and its OpenGL3 loader
# opens libGL.so.1 at run time.
add_library(kinelab_ui STATIC
  ui/app_frame.cpp
  ui/app_start.cpp
  ui/app_state.cpp
  ui/export_paths.cpp
  ui/clik_panel.cpp
  ui/construction_section.cpp
  ui/student_check.cpp
  ui/lesson_bar.cpp
  ui/lesson_authoring.cpp
  ui/lesson_task_line.cpp
  ui/make_lesson_panel.cpp
  ui/lesson_player.cpp
  $<$<NOT:$<BOOL:${KINELAB_WEB}>>:ui/lesson_slides.cpp>  # headless through EGL: not in the page
  ui/caption_text.cpp
  ui/derivation_panel.cpp
  ui/glfw_platform.cpp
  $<$<NOT:$<BOOL:${KINELAB_WEB}>>:ui/gui.cpp>  # the window's loop and the headless stills; the page has web/page_main.cpp
  ui/imgui_layer.cpp
  ui/jog_panel.cpp
  ui/keys_overlay.cpp
  ui/math_painter.cpp
  ui/offscreen_draw.cpp
  ui/pane_layout.cpp
  ui/path_panel.cpp
  ui/plot_still.cpp
  ui/plot_widget.cpp
  ui/plots_panel.cpp
  ui/pose_panel.cpp
  ui/robot_panel.cpp
  ui/settings.cpp
  ui/state_dump.cpp
  ui/widgets.cpp
  ui/window_placement.cpp
  ui/workspace_panel.cpp
)
target_include_directories(kinelab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ui)
# ImGui is public: AppFrame holds the ImGui layer. The app's state (app_state.hpp) holds no ImGui
# type, and the include-fence test checks that it compiles without ImGui's header.
target_link_libraries(kinelab_ui PUBLIC kinelab_app_still PkgConfig::imgui
                      PRIVATE PkgConfig::stb glfw nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} kinelab_warnings)

# The command line's words, the options every command shares with the page's URL (the robot
# argument, the render request) and the commands without GL or video (fk, ik, jacobian, clik,
# workspace, ...), which the page's self-check runs too.
add_library(kinelab_cli_core STATIC
  cli_core/check_dh_command.cpp
  cli_core/lesson_command.cpp
  cli_core/clik_commands.cpp
  cli_core/command_line.cpp
  cli_core/core_commands.cpp
  cli_core/derivation_json.cpp
  cli_core/derivation_latex.cpp
  cli_core/derivation_text.cpp
  cli_core/derive_command.cpp
  cli_core/json_values.cpp
  cli_core/kinematics_commands.cpp
  cli_core/kinematics_reports.cpp
  cli_core/render_options.cpp
  cli_core/robot_argument.cpp
  cli_core/text_report.cpp
)
target_include_directories(kinelab_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli_core)
target_link_libraries(kinelab_cli_core PUBLIC kinelab_app_request nlohmann_json::nlohmann_json PRIVATE kinelab_warnings)

if(KINELAB_WEB)
  # The page: the same app, driven by the browser's frame loop, with the presets, the shaders and
  # the font in its data file (web/README.md).
  add_executable(kinelab-web web/page_main.cpp web/page_request.cpp web/self_check.cpp)
  target_include_directories(kinelab-web PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/web)
  # EM_ASM's $0, $1 arguments (a source's options come after -Wpedantic, a target's before it).
  set_source_files_properties(web/page_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-dollar-in-identifier-extension)
  target_link_libraries(kinelab-web PRIVATE kinelab_ui kinelab_cli_core kinelab_warnings)
  set_target_properties(kinelab-web PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site OUTPUT_NAME kinelab)
  # Its font: DejaVu Sans subset to the glyph atlases' ranges (render/scene/atlas_ranges.inc, read
  # here too), without hinting or layout tables, which stb_truetype does not use: 62 kB of 760.
  find_program(PYFTSUBSET pyftsubset REQUIRED)  # Debian's fonttools
  set(atlas_ranges ${CMAKE_SOURCE_DIR}/render/scene/atlas_ranges.inc)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${atlas_ranges})
  file(STRINGS ${atlas_ranges} range_lines ENCODING UTF-8 REGEX "^[ \t]*KINELAB_ATLAS_RANGE")
  set(unicodes "")
  foreach(line IN LISTS range_lines)
    string(REGEX REPLACE "^[ \t]*KINELAB_ATLAS_RANGE\\(0x([0-9A-F]+), 0x([0-9A-F]+)\\).*" "U+\\1-\\2" range "${line}")
    if(NOT range MATCHES "^U\\+[0-9A-F]+-[0-9A-F]+$")
      message(FATAL_ERROR "${atlas_ranges}: cannot read the range '${line}'")
    endif()
    list(APPEND unicodes ${range})
  endforeach()
  list(JOIN unicodes "," unicodes)
  set(debian_font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
  set(page_font ${CMAKE_BINARY_DIR}/page-font/DejaVuSans.ttf)
  add_custom_command(OUTPUT ${page_font}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/page-font
    COMMAND ${PYFTSUBSET} ${debian_font} --unicodes=${unicodes} --no-hinting --layout-features= --output-file=${page_font}.tmp
    COMMAND ${CMAKE_COMMAND} -E rename ${page_font}.tmp ${page_font}
    DEPENDS ${atlas_ranges} ${debian_font}
    COMMENT "The page's font, subset to the glyph atlases' ranges")
  add_custom_target(kinelab-page-font DEPENDS ${page_font})
  add_dependencies(kinelab-web kinelab-page-font)
  set_property(TARGET kinelab-web APPEND PROPERTY LINK_DEPENDS ${page_font})  # repacked when the font changes
  set(gl_state_cache ${CMAKE_SOURCE_DIR}/web/gl_state_cache.js)  # why: in the file
  set_property(TARGET kinelab-web APPEND PROPERTY LINK_DEPENDS ${gl_state_cache})
  target_link_options(kinelab-web PRIVATE -sALLOW_MEMORY_GROWTH=1 -lidbfs.js "SHELL:--js-library ${gl_state_cache}"
    -sEXPORTED_RUNTIME_METHODS=ccall,FS,addRunDependency,removeRunDependency
    "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/assets@/assets"
    "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/shaders@/shaders"
    "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/web/selftest-commands.txt@/selftest-commands.txt"
    "SHELL:--preload-file ${page_font}@${debian_font}")
  configure_file(${CMAKE_SOURCE_DIR}/web/index.html ${CMAKE_BINARY_DIR}/site/index.html COPYONLY)
  # Brotli copies beside the files, for servers that send them (web/serve.py; web/README.md).
  add_custom_command(TARGET kinelab-web POST_BUILD
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/web/precompress.py ${CMAKE_BINARY_DIR}/site VERBATIM)
  return()
endif()

# The command line: every subcommand, its options and its text and JSON output.
add_library(kinelab_cli STATIC
  cli/commands.cpp
  cli/convert_command.cpp
  cli/gui_command.cpp
  cli/lesson_export_command.cpp
  cli/lesson_html.cpp
  cli/plot_command.cpp
  cli/render_command.cpp
)
target_include_directories(kinelab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
find_package(ZLIB REQUIRED)  # the single-file lesson's payload, in the format DecompressionStream unpacks
target_link_libraries(kinelab_cli PUBLIC kinelab_cli_core kinelab_ui PRIVATE kinelab_video ZLIB::ZLIB kinelab_warnings)
# Where `kinelab lesson --html` finds the built page ($KINELAB_SITE overrides it at run time).
target_compile_definitions(kinelab_cli PRIVATE KINELAB_SITE_DIR="${KINELAB_WEB_SITE}")

add_executable(kinelab main.cpp)
target_link_libraries(kinelab PRIVATE kinelab_cli kinelab_warnings)
set_target_properties(kinelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
