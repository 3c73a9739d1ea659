#!/usr/bin/env bash
# Installs Kinelab's Debian 12 packages (when run as root), builds in Release, then runs the default
# job (`./setup.sh run`) or every test (`./setup.sh test`). `./setup.sh sanitize` builds with
# AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs the tests there.
# `./setup.sh fuzz [SECONDS]` builds the libFuzzer targets with clang in build-fuzz/ and runs each
# for SECONDS (default 60); CI does not run it.
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
case "$mode" in run | test | sanitize | fuzz) ;; *) echo "usage: $0 [run|test|sanitize|fuzz [SECONDS]]" >&2; exit 2 ;; esac

packages=(cmake g++ make pkg-config libeigen3-dev libyaml-cpp-dev liborocos-kdl-dev libgtest-dev libbenchmark-dev
  # JSON: the app's state dump, and the tests reading the command line's --json output.
  nlohmann-json3-dev
  # URDF: read with tinyxml2; check_urdf (liburdfdom-tools) checks the files Kinelab writes, in the tests.
  libtinyxml2-dev liburdfdom-tools
  # Rendering: OpenGL and EGL through glvnd, Mesa's software rasteriser (llvmpipe), meshes, images.
  libgl-dev libopengl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libassimp-dev libpng-dev libstb-dev
  # Videos: H.264 (libx264 inside Debian's libavcodec) in MP4, RGBA to YUV with libswscale.
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  # Text: DejaVu Sans for the panels and the 3-D view's labels (found at run time; see render/font_file.hpp).
  fonts-dejavu-core
  # The app: GLFW windows and Dear ImGui 1.86 (with its GLFW and OpenGL3 backends); its tests open
  # the real window on a virtual X server and drive it with xdotool.
  libglfw3-dev libimgui-dev libgl1 xvfb xauth xdotool)
# The fuzzers: clang with its libFuzzer and sanitizer runtimes.
if [ "$mode" = fuzz ]; then packages+=(clang libclang-rt-14-dev); fi
if [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi

jobs=$(nproc)
if [ "$mode" = fuzz ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINELAB_FUZZ=ON -DKINELAB_BUILD_TESTS=OFF \
    -DKINELAB_BUILD_BENCH=OFF
  cmake --build build-fuzz -j"$jobs" --target fuzz_robot_file fuzz_scene_file fuzz_urdf_file fuzz_ets_text fuzz_command_line
  exec tests/fuzz/run.sh "${2:-60}"
fi
if [ "$mode" = sanitize ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINELAB_SANITIZE=ON -DKINELAB_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer-leaks.supp" exec ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
if [ "$mode" = run ]; then
  exec ./build/kinelab
fi
exec ctest --test-dir build --output-on-failure -j"$jobs"
