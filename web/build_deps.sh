#!/usr/bin/env bash
# Builds the web page's C++ libraries for WebAssembly from Debian 12's source packages (zlib and
# libpng for PNG files, yaml-cpp for robot and scene files), installed under BUILD/deps. tinyxml2
# and Dear ImGui are one folder of sources each; the page's CMake compiles them itself from
# BUILD/deps-src. Nothing is downloaded but Debian's sources (`apt-get source`, which needs a
# deb-src entry: setup.sh adds one). Emscripten's ports would download at build time: none is used.
# Usage: web/build_deps.sh BUILD_DIR
set -euo pipefail
build=$(realpath -m "$1")
src=$build/deps-src
prefix=$build/deps
mkdir -p "$src" "$prefix" "$build/deps-build"
# Every object of the page is built with WebAssembly's own exceptions (emscripten's default makes a
# throw abort; its JavaScript exceptions cost a call through JavaScript at every call that may throw).
export KINELAB_WEB_FLAGS="-fwasm-exceptions"

# The unpacked source of Debian package $1 in $src/$1 (fetched once).
fetch() {
  [ -d "$src/$1" ] && return
  local scratch
  scratch=$(mktemp -d "$src/.fetch-XXXXXX")
  (cd "$scratch" && apt-get source -qq "$1" >/dev/null 2>&1) || { echo "apt-get source $1 failed: is there a deb-src entry?" >&2; exit 1; }
  mv "$(find "$scratch" -mindepth 1 -maxdepth 1 -type d | head -1)" "$src/$1"
  rm -rf "$scratch"
}

# CMake build and install of $src/$1 with the options that follow, once.
build_cmake() {
  local name=$1; shift
  [ -f "$prefix/.built-$name" ] && return
  emcmake cmake -S "$src/$name" -B "$build/deps-build/$name" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
    -DCMAKE_FIND_ROOT_PATH="$prefix" -DBUILD_SHARED_LIBS=OFF -DCMAKE_CXX_FLAGS="$KINELAB_WEB_FLAGS" -DCMAKE_C_FLAGS="$KINELAB_WEB_FLAGS" \
    "$@" >/dev/null
  cmake --build "$build/deps-build/$name" -j"$(nproc)" >/dev/null
  cmake --install "$build/deps-build/$name" >/dev/null
  touch "$prefix/.built-$name"
}

# zlib's own configure and make (its CMake file wants a Windows resource file that Debian's source lacks).
build_zlib() {
  [ -f "$prefix/.built-zlib" ] && return
  rm -rf "$build/deps-build/zlib" && cp -r "$src/zlib" "$build/deps-build/zlib"
  (cd "$build/deps-build/zlib" && CFLAGS="-O3 $KINELAB_WEB_FLAGS" emconfigure ./configure --static --prefix="$prefix" >/dev/null &&
    emmake make -j"$(nproc)" libz.a >/dev/null && emmake make install >/dev/null)
  touch "$prefix/.built-zlib"
}

for package in zlib libpng1.6 yaml-cpp tinyxml2 imgui; do fetch "$package"; done
build_zlib
build_cmake libpng1.6 -DPNG_SHARED=OFF -DPNG_TESTS=OFF -DPNG_EXECUTABLES=OFF -DZLIB_ROOT="$prefix"
build_cmake yaml-cpp -DYAML_CPP_BUILD_TESTS=OFF -DYAML_CPP_BUILD_TOOLS=OFF -DYAML_CPP_BUILD_CONTRIB=OFF
