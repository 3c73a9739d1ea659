#!/usr/bin/env bash
# Installs Kinelab's Debian 12 packages (when run as root), builds in Release, then runs the default
# job (`./setup.sh run`) or every test (`./setup.sh test`). `./setup.sh sanitize` builds with
# AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs the tests there.
# `./setup.sh tsan` builds the app and its state's tests with ThreadSanitizer in build-tsan/ and
# runs them, and the app's frames while a D-H cell and a gain are edited every frame (tests/tsan.sh).
# `./setup.sh fuzz [SECONDS]` builds the libFuzzer targets with clang in build-fuzz/ and runs each
# for SECONDS (default 60); CI does not run it. `./setup.sh web` builds the page (the same app for
# the browser, with emscripten) as a static site in build-web/site; `./setup.sh web serve` also
# serves it on http://127.0.0.1:8000/. `test` builds the page too, for its browser tests.
# `./setup.sh python` builds the Python module and puts it on /usr/bin/python3's path for the user
# (a .pth file in the user's site-packages): `python3 -c "import kinelab"` then works; as root it
# also installs what the notebooks in examples/ use, with Jupyter.
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
case "$mode" in run | test | python | sanitize | tsan | fuzz | web) ;; *) echo "usage: $0 [run|test|python|sanitize|tsan|fuzz [SECONDS]|web [serve]]" >&2; exit 2 ;; esac

packages=(cmake g++ make pkg-config libeigen3-dev libyaml-cpp-dev liborocos-kdl-dev libgtest-dev libbenchmark-dev
  # JSON: the app's state dump, and the tests reading the command line's --json output.
  nlohmann-json3-dev
  # URDF: read with tinyxml2; check_urdf (liburdfdom-tools) checks the files Kinelab writes, in the tests.
  libtinyxml2-dev liburdfdom-tools
  # Rendering: OpenGL and EGL through glvnd, Mesa's software rasteriser (llvmpipe), meshes, images.
  libgl-dev libopengl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libassimp-dev libpng-dev libstb-dev
  # A lesson as one HTML file: its payload compressed with zlib.
  zlib1g-dev
  # Videos: H.264 (libx264 inside Debian's libavcodec) in MP4, RGBA to YUV with libswscale.
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  # Text: DejaVu Sans for the panels and the 3-D view's labels (found at run time; see render/scene/font_file.hpp).
  fonts-dejavu-core
  # The app: GLFW windows and Dear ImGui 1.86 (with its GLFW and OpenGL3 backends); its tests open
  # the real window on a virtual X server and drive it with xdotool.
  libglfw3-dev libimgui-dev libgl1 xvfb xauth xdotool
  # The Python module: pybind11 for Debian's Python 3.11, with NumPy.
  python3-dev pybind11-dev python3-pybind11 python3-numpy)
# The fuzzers: clang with its libFuzzer and sanitizer runtimes.
if [ "$mode" = fuzz ]; then packages+=(clang libclang-rt-14-dev); fi
# The page: emscripten (with its prebuilt C and C++ libraries), dpkg-dev for `apt-get source` of
# the libraries built for it (web/build_deps.sh), fonttools to subset its font, python3-brotli to
# precompress its files, and Chromium for its browser tests.
if [ "$mode" = web ] || [ "$mode" = test ]; then packages+=(emscripten dpkg-dev chromium fonttools python3-brotli); fi
# The tests check the house format with Debian's clang-format 14 (tests/check_format.sh), and
# `kinelab derive` against SymPy (below) and KaTeX (tests/symbolic/check_derive.py); ImageMagick
# compares the window's pictures in the single lesson file's test (tests/web/drive_lesson_file.sh);
# pytest runs the Python module's tests, and with the packages below its notebooks.
if [ "$mode" = test ]; then packages+=(clang-format python3-yaml nodejs katex imagemagick python3-pytest); fi
# What the notebooks in examples/ use beside the module (SymPy, matplotlib) and what runs them
# (nbclient's jupyter-execute with Debian's kernel; `python` adds the notebook server for the user).
if [ "$mode" = run ] || [ "$mode" = test ] || [ "$mode" = python ]; then
  packages+=(python3-sympy python3-matplotlib python3-nbclient python3-nbformat python3-ipykernel)
fi
if [ "$mode" = python ]; then packages+=(jupyter-notebook); fi

# `apt-get source` needs a deb-src entry; Debian's images ship none. The main archive's (the
# security archive's sources are not always mirrored where its packages are).
add_deb_src() {
  if grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; then return; fi
  printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' 'Suites: bookworm bookworm-updates' 'Components: main' \
    'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' >/etc/apt/sources.list.d/kinelab-deb-src.sources
}

if [ "$(id -u)" = 0 ]; then
  if [ "$mode" = web ] || [ "$mode" = test ]; then add_deb_src; fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
fi

jobs=$(nproc)
# The page in build-web/site: its libraries from Debian's sources, then the app for WebAssembly.
# Debian's emscripten finds its JavaScript tools (acorn, ...) through NODE_PATH.
build_web() {
  export NODE_PATH=/usr/share/nodejs
  web/build_deps.sh build-web
  emcmake cmake -S . -B build-web -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build-web -j"$jobs"
}
if [ "$mode" = web ]; then
  build_web
  if [ "${2:-}" = serve ]; then exec python3 web/serve.py build-web/site; fi
  echo "The page is build-web/site/ (any static file server; ./setup.sh web serve for a quick look)."
  exit 0
fi
if [ "$mode" = fuzz ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINELAB_FUZZ=ON -DKINELAB_BUILD_TESTS=OFF -DKINELAB_BUILD_PYTHON=OFF \
    -DKINELAB_BUILD_BENCH=OFF
  cmake --build build-fuzz -j"$jobs" --target fuzz_robot_file fuzz_scene_file fuzz_urdf_file fuzz_ets_text fuzz_command_line fuzz_plain_mesh
  exec tests/fuzz/run.sh "${2:-60}"
fi
if [ "$mode" = tsan ]; then
  cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINELAB_TSAN=ON -DKINELAB_BUILD_BENCH=OFF -DKINELAB_BUILD_PYTHON=OFF
  cmake --build build-tsan -j"$jobs" --target kinelab kinelab_app_tests
  exec tests/tsan.sh build-tsan
fi
if [ "$mode" = sanitize ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINELAB_SANITIZE=ON -DKINELAB_BUILD_BENCH=OFF -DKINELAB_BUILD_PYTHON=OFF
  cmake --build build-asan -j"$jobs"
  LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer-leaks.supp" exec ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi
# The page first, so that the native build's configure finds it and adds its browser tests.
if [ "$mode" = test ]; then build_web; fi
# KINELAB_REQUIRE_TEST_TOOLS=ON (.ci/run sets it): a missing test tool fails the configure.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DKINELAB_REQUIRE_TEST_TOOLS="${KINELAB_REQUIRE_TEST_TOOLS:-OFF}"
if [ "$mode" = run ]; then
  # The app and the Python module: the tests and benchmarks wait for `./setup.sh test`.
  cmake --build build -j"$jobs" --target kinelab kinelab_python
  exec ./build/kinelab
fi
if [ "$mode" = python ]; then
  # No package index is reached: the built package (build/python/kinelab) goes on Debian's Python's
  # path through a .pth file in the user's site-packages, written whole or not at all.
  cmake --build build -j"$jobs" --target kinelab_python
  # (Under sudo this is root's site-packages: run it as the user who imports kinelab.)
  site=$(/usr/bin/python3 -m site --user-site) || { echo "no user site-packages for /usr/bin/python3" >&2; exit 1; }
  mkdir -p "$site"
  printf '%s\n' "$PWD/build/python" >"$site/kinelab.pth.tmp" && mv "$site/kinelab.pth.tmp" "$site/kinelab.pth"
  /usr/bin/python3 -c "import kinelab; print('kinelab', kinelab.__file__, 'for', __import__('sys').executable)"
  exit 0
fi
cmake --build build -j"$jobs"
exec ctest --test-dir build --output-on-failure -j"$jobs"
