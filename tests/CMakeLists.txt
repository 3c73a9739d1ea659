# Unit tests (GoogleTest through CTest) and benchmarks, with Orocos KDL as the independent
# kinematics reference for both.
add_library(kinelab_test_support STATIC kdl_reference.cpp)
target_include_directories(kinelab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinelab_test_support PUBLIC kinelab_kinematics ${orocos_kdl_LIBRARIES})

# What only the tests do with images: read PNG files back and compare them (golden images, videos, the page).
add_library(kinelab_image_test_support STATIC image_comparison.cpp)
target_include_directories(kinelab_image_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_image_test_support PUBLIC kinelab_scene PRIVATE PNG::PNG kinelab_warnings)

if(KINELAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NOT KINELAB_BUILD_TESTS)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# The tools some tests drive. Missing, those tests are skipped (ctest lists them as such), or, with
# KINELAB_REQUIRE_TEST_TOOLS (CI), the configure fails naming what is missing.
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
find_program(CHROMIUM chromium)
find_program(CHECK_URDF check_urdf)
find_program(CLANG_FORMAT clang-format)
# ImageMagick's import and compare: how much of the window a key changed (the single lesson file's test).
find_program(IMAGEMAGICK_IMPORT import)
find_program(IMAGEMAGICK_COMPARE compare)
# The symbolic checks' references: Debian's Python with SymPy and PyYAML, and node with Debian's KaTeX.
find_program(SYSTEM_PYTHON3 python3 HINTS /usr/bin)
find_program(NODE node)
if(SYSTEM_PYTHON3)
  execute_process(COMMAND ${SYSTEM_PYTHON3} -c "import sympy, yaml" RESULT_VARIABLE sympy_missing OUTPUT_QUIET ERROR_QUIET)
  if(sympy_missing)
    set(SYSTEM_PYTHON3 "")
  endif()
endif()
if(NOT EXISTS /usr/share/nodejs/katex/package.json)
  set(NODE "")
endif()
# The Python module's tests: pytest and SymPy, and nbclient with its kernel and matplotlib for the
# notebooks, for the Python the module is built for.
set(PYTEST_PYTHON "")
set(python_tools "")  # nothing to miss when the module is not built
if(KINELAB_BUILD_PYTHON)
  set(python_tools PYTEST_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy, sympy, nbclient, nbformat, ipykernel, matplotlib"
                  RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT pytest_missing)
    set(PYTEST_PYTHON ${Python_EXECUTABLE})
  endif()
endif()
set(missing_tools "")
# The benchmark smoke run (tests/bench/ratio_smoke.py): the standard library's python3 is enough.
find_program(BENCH_PYTHON3 python3 HINTS /usr/bin)
foreach(tool ${python_tools} XVFB_RUN XDOTOOL CHROMIUM CHECK_URDF CLANG_FORMAT SYSTEM_PYTHON3 NODE IMAGEMAGICK_IMPORT IMAGEMAGICK_COMPARE)
  if(NOT ${tool})
    list(APPEND missing_tools ${tool})
    set(${tool} "")  # tested as empty below, and passed as empty to the tests that skip
  endif()
endforeach()
if(NOT EXISTS "${KINELAB_WEB_SITE}/kinelab.wasm")
  list(APPEND missing_tools "the page (${KINELAB_WEB_SITE}; ./setup.sh web builds it)")
endif()
if(missing_tools AND KINELAB_REQUIRE_TEST_TOOLS)
  message(FATAL_ERROR "KINELAB_REQUIRE_TEST_TOOLS: missing ${missing_tools} (./setup.sh test installs and builds them)")
elseif(missing_tools)
  message(WARNING "missing ${missing_tools}: the tests that need them will be skipped (./setup.sh test installs them)")
endif()
# A test that cannot run here: registered all the same, so that ctest reports it as skipped.
function(add_skipped_test name why)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "skipped: ${why}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endfunction()

# A few seconds of the benchmarks: fails when a ratio to KDL falls below its floor (a large
# regression), never on an absolute time. Alone, so that no other test shares its cores; timed
# in Release builds only.
if(KINELAB_BUILD_BENCH AND CMAKE_BUILD_TYPE STREQUAL "Release" AND BENCH_PYTHON3)
  add_test(NAME BenchmarkRatios COMMAND ${BENCH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench/ratio_smoke.py $<TARGET_FILE:kinelab-bench>)
  set_tests_properties(BenchmarkRatios PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
else()
  add_skipped_test(BenchmarkRatios "benchmarks run in Release builds with KINELAB_BUILD_BENCH and python3")
endif()

add_executable(kinelab_tests
  test_atomic_file.cpp
  test_batch_kinematics.cpp
  test_chain_lanes.cpp
  test_clik.cpp
  test_description_conversion.cpp
  test_descriptions.cpp
  test_dh_check.cpp
  test_dh_construction.cpp
  test_convention_comparison.cpp
  test_lesson_file.cpp
  test_lesson_file_writer.cpp
  test_dh_conversion.cpp
  test_ets_text.cpp
  test_fast_trig.cpp
  test_jacobian.cpp
  test_kdl_reference.cpp
  test_number_range.cpp
  test_numerical_ik.cpp
  test_orientation.cpp
  test_path.cpp
  test_path_plan.cpp
  test_path_reach.cpp
  test_preset_scenes.cpp
  test_robot_file.cpp
  test_scara_ik.cpp
  test_scene_file.cpp
  test_scene_file_writer.cpp
  test_seed_formulas.cpp
  test_spherical_wrist_ik.cpp
  test_symbolic.cpp
  test_symbolic_ik.cpp
  test_symbolic_jacobian.cpp
  test_urdf_file.cpp
  test_urdf_file_writer.cpp
  test_workspace.cpp
  test_yaml_document.cpp
)
# The URDF test reads joint origins with tinyxml2 itself, for a KDL chain independent of Kinelab's reader.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
target_link_libraries(kinelab_tests PRIVATE kinelab_test_support kinelab_io kinelab_file_output PkgConfig::TEST_TINYXML2 GTest::gtest GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_tests PRIVATE KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                 KINELAB_README="${CMAKE_SOURCE_DIR}/README.md"
                                                 KINELAB_CHECK_URDF="${CHECK_URDF}")
# test_yaml_document.cpp tests io's own YAML node tree.
target_include_directories(kinelab_tests PRIVATE ${CMAKE_SOURCE_DIR}/io/yaml)
gtest_discover_tests(kinelab_tests DISCOVERY_TIMEOUT 60)

add_executable(kinelab_cli_tests test_bad_inputs.cpp test_cli.cpp test_cli_limits.cpp)
# The corpus's cases are discovered when the executable is built: a new case rebuilds it.
set_source_files_properties(test_bad_inputs.cpp PROPERTIES OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/cases.txt)
# The JSON output is parsed (nlohmann-json) and its numbers checked against the library's own FK.
target_link_libraries(kinelab_cli_tests PRIVATE kinelab_io nlohmann_json::nlohmann_json GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_cli_tests PRIVATE KINELAB_EXECUTABLE="$<TARGET_FILE:kinelab>"
                                                     KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     KINELAB_BAD_GENERATED="${CMAKE_BINARY_DIR}/bad-generated")
add_dependencies(kinelab_cli_tests kinelab)
gtest_discover_tests(kinelab_cli_tests DISCOVERY_TIMEOUT 60)

# A lesson as one HTML file: its payload and refusals, on a stand-in page (the real page is opened
# from disk by the web tests).
add_executable(kinelab_lesson_export_tests test_lesson_export.cpp)
target_link_libraries(kinelab_lesson_export_tests PRIVATE kinelab_cli ZLIB::ZLIB GTest::gtest GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_lesson_export_tests PRIVATE KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(kinelab_lesson_export_tests DISCOVERY_TIMEOUT 60)

# Golden images: rendered headless through EGL (Mesa's llvmpipe) and compared with tests/golden/.
# Regenerate on purpose only: KINELAB_UPDATE_GOLDENS=1 ctest --test-dir build -R Golden (then look).
add_executable(kinelab_golden_tests golden_harness.cpp test_app_frame.cpp test_golden_images.cpp)
target_link_libraries(kinelab_golden_tests PRIVATE kinelab_cli kinelab_image_test_support GTest::gtest GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_golden_tests PRIVATE KINELAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                        KINELAB_GOLDEN_FAILURES="${CMAKE_BINARY_DIR}/golden-failures")
gtest_discover_tests(kinelab_golden_tests DISCOVERY_TIMEOUT 60)

# The render layer: scene building, cameras, images and meshes without a GPU, and the GL side on
# Mesa's software rasteriser through EGL.
add_executable(kinelab_render_tests
  colour_science.cpp
  test_camera.cpp
  test_image.cpp
  test_link_meshes.cpp
  test_palette.cpp
  test_plain_mesh_reader.cpp
  test_render_gl.cpp
  test_scene_builder.cpp
  test_text_layout.cpp
  test_view_vocabulary.cpp
  test_workspace_display.cpp
)
target_link_libraries(kinelab_render_tests PRIVATE kinelab_render kinelab_io kinelab_image_test_support GTest::gtest GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_render_tests PRIVATE KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                        KINELAB_MESH_TOOL="$<TARGET_FILE:kinelab-make-seed-scara-meshes>")
add_dependencies(kinelab_render_tests kinelab-make-seed-scara-meshes)
gtest_discover_tests(kinelab_render_tests DISCOVERY_TIMEOUT 60)

# Videos: written by the command line, decoded back with libavcodec and compared with the PNGs.
add_executable(kinelab_video_tests test_video.cpp video_decoder.cpp)
target_link_libraries(kinelab_video_tests PRIVATE kinelab_video kinelab_image_test_support PkgConfig::libav nlohmann_json::nlohmann_json GTest::gtest_main
                                                  kinelab_warnings)
target_compile_definitions(kinelab_video_tests PRIVATE KINELAB_EXECUTABLE="$<TARGET_FILE:kinelab>")
add_dependencies(kinelab_video_tests kinelab)
gtest_discover_tests(kinelab_video_tests DISCOVERY_TIMEOUT 60)

# The plot module: ticks, zoom and pan, layout and SVG, without a window.
add_executable(kinelab_plot_tests test_plot.cpp)
target_link_libraries(kinelab_plot_tests PRIVATE kinelab_plot GTest::gtest GTest::gtest_main kinelab_warnings)
gtest_discover_tests(kinelab_plot_tests DISCOVERY_TIMEOUT 60)

# The typesetter: reading LaTeX, layout and SVG, and every derivation fragment read.
add_executable(kinelab_typeset_tests test_typeset.cpp)
target_link_libraries(kinelab_typeset_tests PRIVATE kinelab_typeset kinelab_app_core GTest::gtest GTest::gtest_main
                      kinelab_warnings)
target_compile_definitions(kinelab_typeset_tests PRIVATE KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(kinelab_typeset_tests DISCOVERY_TIMEOUT 60)

# The app's state, robot saving and settings, without a window.
add_executable(kinelab_app_tests test_app.cpp test_classroom_layout.cpp test_clik_figures.cpp test_derivation_sheet.cpp
                                 test_jog_solver.cpp
                                 test_number_fields.cpp test_pane_layout.cpp test_window_placement.cpp)
target_link_libraries(kinelab_app_tests PRIVATE kinelab_ui GTest::gtest GTest::gtest_main kinelab_warnings)
target_compile_definitions(kinelab_app_tests PRIVATE KINELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     KINELAB_README="${CMAKE_SOURCE_DIR}/README.md")
gtest_discover_tests(kinelab_app_tests DISCOVERY_TIMEOUT 60)

# kinelab derive against SymPy (truth and size of form) and KaTeX (its LaTeX), tests/symbolic/.
if(SYSTEM_PYTHON3 AND NODE)
  add_test(NAME DeriveAgainstSympyAndKatex
           COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/symbolic/check_derive.py $<TARGET_FILE:kinelab>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${NODE})
  set_tests_properties(DeriveAgainstSympyAndKatex PROPERTIES TIMEOUT 300)
else()
  add_skipped_test(DeriveAgainstSympyAndKatex "python3 with sympy and yaml, or node with Debian's katex, is not installed")
endif()

# The house format (.clang-format, 120 columns): every tracked C++ file as clang-format 14 has it.
if(CLANG_FORMAT)
  add_test(NAME FormatCheck COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
  set_tests_properties(FormatCheck PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
else()
  add_skipped_test(FormatCheck "clang-format is not installed")
endif()

# The include fences (README, "Layout"): one line, #include "HEADER", compiled with a target's own
# flags, as an object library outside the default build; check_include_fences.cmake builds each
# and expects "no such file" for a forbidden header, success for the allowed control beside it.
set(fence_cases
  "kinelab_model|forward_kinematics.hpp|forbidden"   # the robot as data knows nothing of motion
  "kinelab_kinematics|view_vocabulary.hpp|forbidden" # kinematics is pure Eigen
  "kinelab_kinematics|clik.hpp|allowed"
  "kinelab_file_output|robot.hpp|forbidden"          # writing files knows no robot
  "kinelab_io|scene_builder.hpp|forbidden"           # files are read below the scene
  "kinelab_io|view_vocabulary.hpp|allowed"
  "kinelab_app_core|yaml_fields.hpp|forbidden"       # the YAML under the file formats is io's own
  "kinelab_scene|robot_file.hpp|forbidden"           # scenes write through base/files, not io/
  "kinelab_scene|renderer.hpp|forbidden"             # scene data without GL
  "kinelab_scene|forward_kinematics.hpp|allowed"
  "kinelab_plot|imgui.h|forbidden"                   # the plots as data, painted by the app
  "kinelab_app_core|renderer.hpp|forbidden"          # the app's state draws nothing
  "kinelab_app_core|render_request.hpp|forbidden"    # and knows no command line
  "kinelab_app_core|app_state.hpp|forbidden"
  "kinelab_app_core|scene_builder.hpp|allowed"
  "kinelab_cli_core|commands.hpp|forbidden"          # the commands without GL, apart from the rest
  "kinelab_cli_core|app_frame.hpp|forbidden"
  "kinelab_cli_core|render_request.hpp|allowed"
  "kinelab_app_still|imgui.h|forbidden"              # stills without the panels (the Python module's)
  "kinelab_app_still|renderer.hpp|allowed"
  "kinelab_ui|app_state.hpp|without-imgui"           # the app's state holds no ImGui type
)
set(fence_list "")
set(index 0)
foreach(case IN LISTS fence_cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 target)
  list(GET fields 1 header)
  list(GET fields 2 expect)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/fences/fence_${index}.cpp")
  set(text "#include \"${header}\"\n")
  if(expect STREQUAL "without-imgui")
    string(APPEND text "#ifdef IMGUI_VERSION\n#error ${header} pulls in ImGui\n#endif\n")
  endif()
  file(CONFIGURE OUTPUT "${source}" CONTENT "${text}")
  add_library(fence_${index} OBJECT EXCLUDE_FROM_ALL "${source}")
  target_link_libraries(fence_${index} PRIVATE ${target})
  string(APPEND fence_list "fence_${index}|${case}\n")
  math(EXPR index "${index} + 1")
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/fences/cases.txt" CONTENT "${fence_list}")
add_test(NAME IncludeFences COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                                    -DCASES=${CMAKE_CURRENT_BINARY_DIR}/fences/cases.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/check_include_fences.cmake)
# It runs the build tool in the build tree: alone, so that no other test's build races it.
set_tests_properties(IncludeFences PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# The real window on a virtual X server, opened, screenshot, and driven with xdotool (a D-H cell,
# play, a joint slider); its state dump on exit shows each effect. Needs xvfb-run and xdotool.
if(XVFB_RUN AND XDOTOOL)
  add_test(NAME GuiWindowDrivenByXdotool
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x900x24" ${CMAKE_CURRENT_SOURCE_DIR}/gui/drive_app.sh
                   $<TARGET_FILE:kinelab> ${CMAKE_BINARY_DIR}/gui-test)
  set_tests_properties(GuiWindowDrivenByXdotool PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  if(KINELAB_SANITIZE)
    # glfwTerminate unloads Mesa's GLX driver, which leaves strdup'd config strings behind that
    # LeakSanitizer can only attribute to an unloaded module; memory errors are still checked.
    # Its waits are six times longer there (KINELAB_GUI_PACE): on 2 cores it took 171 of the 180 s.
    set_tests_properties(GuiWindowDrivenByXdotool PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;KINELAB_GUI_PACE=6"
                                                             TIMEOUT 600)
  endif()
  # A 1280x720 projector after a 1920x1080 screen: the window fits; panes hide and come back;
  # fields type on a click; a double-click fits a plot.
  add_test(NAME GuiWindowFitsAProjector
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${CMAKE_CURRENT_SOURCE_DIR}/gui/fit_the_screen.sh
                   $<TARGET_FILE:kinelab> ${CMAKE_BINARY_DIR}/gui-fit-test)
  set_tests_properties(GuiWindowFitsAProjector PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
  if(KINELAB_SANITIZE)
    set_tests_properties(GuiWindowFitsAProjector PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;KINELAB_GUI_PACE=6"
                                                            TIMEOUT 360)
  endif()
else()
  add_skipped_test(GuiWindowDrivenByXdotool "xvfb-run or xdotool is not installed")
  add_skipped_test(GuiWindowFitsAProjector "xvfb-run or xdotool is not installed")
endif()

# The page in a real browser (tests/web/): when Chromium is installed and the page is built
# (./setup.sh web, or ./setup.sh test, which builds it first).
if(CHROMIUM AND EXISTS "${KINELAB_WEB_SITE}/kinelab.wasm")
  add_executable(kinelab_web_tests web/test_web_page.cpp golden_harness.cpp)
  target_include_directories(kinelab_web_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kinelab_web_tests PRIVATE kinelab_cli kinelab_image_test_support GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json kinelab_warnings)
  target_compile_definitions(kinelab_web_tests PRIVATE KINELAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" KINELAB_WEB_SITE="${KINELAB_WEB_SITE}"
                             KINELAB_CHROMIUM="${CHROMIUM}" KINELAB_WEB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web/golden"
                             KINELAB_GOLDEN_FAILURES="${CMAKE_BINARY_DIR}/golden-failures")
  gtest_discover_tests(kinelab_web_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
  # The page in a real Chromium window on Xvfb, driven by xdotool: a jog, the file picker, a download.
  if(XVFB_RUN AND XDOTOOL)
    add_test(NAME WebPageDrivenByXdotool
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x900x24" ${CMAKE_CURRENT_SOURCE_DIR}/web/drive_page.sh ${KINELAB_WEB_SITE}
                     ${CMAKE_BINARY_DIR}/page-test)
    set_tests_properties(WebPageDrivenByXdotool PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  else()
    add_skipped_test(WebPageDrivenByXdotool "xvfb-run or xdotool is not installed")
  endif()
  # What a browser downloads: the Brotli copies decode to the built files, within the page's budget.
  add_test(NAME WebPageTransferSize COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web/transfer_size.py ${KINELAB_WEB_SITE})
  # A lesson as one HTML file, opened from disk (no server) and stepped through with PageDown.
  if(XVFB_RUN AND XDOTOOL AND IMAGEMAGICK_IMPORT AND IMAGEMAGICK_COMPARE)
    add_test(NAME LessonFileSteppedWithAClicker
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${CMAKE_CURRENT_SOURCE_DIR}/web/drive_lesson_file.sh
                     $<TARGET_FILE:kinelab> ${KINELAB_WEB_SITE} ${CMAKE_BINARY_DIR}/lesson-file-test)
    set_tests_properties(LessonFileSteppedWithAClicker PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  else()
    add_skipped_test(LessonFileSteppedWithAClicker "xvfb-run, xdotool or ImageMagick is not installed")
  endif()
else()
  add_skipped_test(WebPageInChromium "chromium or the built page is missing (./setup.sh web builds the page)")
  add_skipped_test(WebPageTransferSize "chromium or the built page is missing (./setup.sh web builds the page)")
  add_skipped_test(WebPageDrivenByXdotool "chromium or the built page is missing (./setup.sh web builds the page)")
  add_skipped_test(LessonFileSteppedWithAClicker "chromium or the built page is missing (./setup.sh web builds the page)")
endif()

# The Python module (python/): pytest against the C++ library's own numbers, printed exactly by
# kinelab_python_reference, and against what the kinelab command writes on the same code path.
if(KINELAB_BUILD_PYTHON AND PYTEST_PYTHON)
  add_executable(kinelab_python_reference python/reference_numbers.cpp)
  target_link_libraries(kinelab_python_reference PRIVATE kinelab_io kinelab_warnings)
  add_test(NAME PythonModule COMMAND ${PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONNOUSERSITE=1;KINELAB_REFERENCE=$<TARGET_FILE:kinelab_python_reference>;KINELAB_EXE=$<TARGET_FILE:kinelab>;KINELAB_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")
elseif(KINELAB_BUILD_PYTHON)
  add_skipped_test(PythonModule "pytest, NumPy, SymPy, nbclient, ipykernel or matplotlib is missing for ${Python_EXECUTABLE} (./setup.sh test installs them)")
endif()
