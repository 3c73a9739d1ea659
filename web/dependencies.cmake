# The browser build's libraries, under the names the native build finds them by, so that every
# folder's CMakeLists.txt reads the same in both builds. yaml-cpp, libpng and zlib were built for
# WebAssembly by web/build_deps.sh into KINELAB_WEB_DEPS; tinyxml2 and Dear ImGui are compiled here
# from the Debian sources it unpacked; Eigen, stb and nlohmann-json are Debian's headers; GLFW and
# WebGL2 are emscripten's own (its ports, which would download, are not used).
set(KINELAB_WEB_DEPS "${CMAKE_BINARY_DIR}/deps" CACHE PATH "Where web/build_deps.sh installed the page's libraries")
set(deps_source "${KINELAB_WEB_DEPS}/../deps-src")
list(APPEND CMAKE_FIND_ROOT_PATH "${KINELAB_WEB_DEPS}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE PATHS /usr/share/eigen3/cmake NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# Debian's header-only packages live in /usr/include, which must not be on the page's include path
# (its C library headers are not emscripten's): stb has a folder of its own, nlohmann-json is linked
# into one.
set(header_farm "${CMAKE_BINARY_DIR}/debian-headers")
file(MAKE_DIRECTORY "${header_farm}")
file(CREATE_LINK /usr/include/nlohmann "${header_farm}/nlohmann" SYMBOLIC)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE "${header_farm}")
add_library(PkgConfig::stb INTERFACE IMPORTED)
target_include_directories(PkgConfig::stb SYSTEM INTERFACE /usr/include/stb)

add_library(kinelab_web_tinyxml2 STATIC "${deps_source}/tinyxml2/tinyxml2.cpp")
target_include_directories(kinelab_web_tinyxml2 SYSTEM PUBLIC "${deps_source}/tinyxml2")
add_library(PkgConfig::TINYXML2 ALIAS kinelab_web_tinyxml2)

# WebGL2 through emscripten's OpenGL ES 3.0 headers, GLFW through its built-in library_glfw.js.
add_library(OpenGL::OpenGL INTERFACE IMPORTED)
target_link_options(OpenGL::OpenGL INTERFACE -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
add_library(glfw INTERFACE IMPORTED)
target_link_options(glfw INTERFACE -sUSE_GLFW=3)

# Dear ImGui 1.86 as Debian's libimgui.a has it, less its demo window (the core, std::string widgets, the GLFW and
# OpenGL3 backends), its OpenGL3 backend on OpenGL ES 3 (WebGL2).
set(imgui "${deps_source}/imgui")
add_library(kinelab_web_imgui STATIC "${imgui}/imgui.cpp" "${imgui}/imgui_draw.cpp" "${imgui}/imgui_tables.cpp"
            "${imgui}/imgui_widgets.cpp" "${imgui}/misc/cpp/imgui_stdlib.cpp"
            "${imgui}/backends/imgui_impl_glfw.cpp" "${imgui}/backends/imgui_impl_opengl3.cpp")
target_include_directories(kinelab_web_imgui SYSTEM PUBLIC "${imgui}" "${imgui}/misc/cpp")
target_compile_definitions(kinelab_web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)
target_link_libraries(kinelab_web_imgui PUBLIC glfw OpenGL::OpenGL)
add_library(PkgConfig::imgui ALIAS kinelab_web_imgui)
