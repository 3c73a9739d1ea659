# Kinelab: a teaching visualiser for robot-arm kinematics.
cmake_minimum_required(VERSION 3.25)
project(Kinelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A static library's objects need not wait for the libraries it links: on two cores the long
# compiles (clik.cpp, the panels) then overlap instead of queueing behind each other.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KINELAB_BUILD_TESTS "Build the unit tests (needs GoogleTest and Orocos KDL)" ON)
option(KINELAB_BUILD_BENCH "Build the benchmarks (needs Google Benchmark and Orocos KDL)" ON)
option(KINELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KINELAB_FUZZ "Build the libFuzzer targets (needs clang; implies the sanitizers)" OFF)
option(KINELAB_TSAN "Build with ThreadSanitizer (./setup.sh tsan; not with the other sanitizers)" OFF)
option(KINELAB_BUILD_PYTHON "Build the Python module (needs pybind11 and NumPy for Debian's /usr/bin/python3)" ON)
# CI turns this on (.ci/run): a tool that a test needs (Xvfb, xdotool, Chromium and the built page,
# check_urdf, clang-format) missing then fails the configure, instead of the test being skipped.
# The browser build's static site: for the page tests, and for `kinelab lesson --html`'s page.
set(KINELAB_WEB_SITE "${CMAKE_SOURCE_DIR}/build-web/site" CACHE PATH "The browser build's static site")
option(KINELAB_REQUIRE_TEST_TOOLS "Fail the configure when a tool a test needs is missing" OFF)

if(KINELAB_SANITIZE OR KINELAB_FUZZ OR KINELAB_TSAN)
  # Python does not load a sanitizer's runtime: the module is not built with one.
  set(KINELAB_BUILD_PYTHON OFF)
endif()
if(KINELAB_SANITIZE OR KINELAB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KINELAB_TSAN)
  if(KINELAB_SANITIZE OR KINELAB_FUZZ)
    message(FATAL_ERROR "KINELAB_TSAN does not go with KINELAB_SANITIZE or KINELAB_FUZZ (one runtime at a time)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(KINELAB_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()

# Warnings for our own targets only (Eigen and KDL headers are included as system headers).
add_library(kinelab_warnings INTERFACE)
target_compile_options(kinelab_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # GCC 12 reports false -Wrestrict overlaps inside std::string concatenation (GCC bug 105651).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(EMSCRIPTEN)
  # The browser build (./setup.sh web): the libraries, the app and the page; no tests, benchmarks,
  # videos or command line in it (the native build tests the page from outside, tests/web/).
  set(KINELAB_WEB ON)
  set(KINELAB_BUILD_TESTS OFF)
  set(KINELAB_BUILD_BENCH OFF)
  # WebAssembly's own exceptions in every object (web/build_deps.sh builds the libraries the same way).
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions)
  include(web/dependencies.cmake)
else()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(assimp REQUIRED)
  find_package(PNG REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
  pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
  # Videos (H.264 through libx264) for `render --video`, and their decoding in the tests.
  pkg_check_modules(libav REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
  find_package(glfw3 3.3 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  if(KINELAB_BUILD_PYTHON)
    # Debian's own Python, which sees python3-numpy and the rest: another python3 earlier on PATH
    # (pyenv, conda) sees none of Debian's modules.
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
    set(PYBIND11_FINDPYTHON ON)
    find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.10 REQUIRED CONFIG)
    # The module is a shared object made of the static libraries: their code must be relocatable.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  endif()
endif()

# Where the robot presets and the GLSL files live: the source tree (in the browser, the page's own
# file system, which the page's data fills), unless KINELAB_ASSETS or KINELAB_SHADERS says
# otherwise at run time.
if(KINELAB_WEB)
  set(KINELAB_ASSET_DIR "/assets")
  set(KINELAB_SHADER_DIR "/shaders")
else()
  set(KINELAB_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
  set(KINELAB_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
endif()

add_subdirectory(kinematics)
add_subdirectory(base)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(typeset)
if(NOT KINELAB_WEB)
  add_subdirectory(video)
endif()
add_subdirectory(app)
if(KINELAB_WEB)
  # The page's download: what runs once per edit or per frame at most (the panels, ImGui, the files,
  # the derivations and their typesetting, the D-H checks, the plots' layout, the results' book-
  # keeping, the command line) is built for size, a fifth less code. The kinematics, CLIK, the
  # workspace and the scene's building stay at -O3: Eigen's code is small only when inlined, and
  # -Os everywhere ran the seed CLIK 5 to 18 times slower in the page.
  foreach(for_size kinelab_ui kinelab_app_core kinelab_cli_core kinelab_io kinelab_symbolic kinelab_teaching kinelab_typeset
                   kinelab_plot kinelab_app_still kinelab_app_request kinelab_file_output kinelab_web_imgui kinelab_web_tinyxml2
                   kinelab-web)
    target_compile_options(${for_size} PRIVATE -Os)
  endforeach()
endif()
if(KINELAB_BUILD_PYTHON AND NOT KINELAB_WEB)
  add_subdirectory(python)
endif()

if(KINELAB_BUILD_TESTS)
  enable_testing()
endif()
if(KINELAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(KINELAB_BUILD_TESTS OR KINELAB_BUILD_BENCH)
  find_package(orocos_kdl REQUIRED)
  add_subdirectory(tests)
endif()
