#!/usr/bin/env bash
# Installs Kinelab's Debian 12 packages (when run as root), builds in Release, then runs the default
# job (`./setup.sh run`) or every test (`./setup.sh test`). `./setup.sh sanitize` builds with
# AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs the tests there.
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
case "$mode" in run | test | sanitize) ;; *) echo "usage: $0 [run|test|sanitize]" >&2; exit 2 ;; esac

packages=(cmake g++ make pkg-config libeigen3-dev libyaml-cpp-dev liborocos-kdl-dev libgtest-dev libbenchmark-dev
  # Rendering: OpenGL and EGL through glvnd, Mesa's software rasteriser (llvmpipe), meshes, images.
  libgl-dev libopengl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libassimp-dev libpng-dev libstb-dev
  # The app: GLFW windows and Dear ImGui 1.86 (with its GLFW and OpenGL3 backends); its tests open
  # the real window on a virtual X server and drive it with xdotool.
  libglfw3-dev libimgui-dev libgl1 xvfb xauth xdotool)
if [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi

jobs=$(nproc)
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
