#!/bin/sh
# Thin wrapper over CMake for a fresh Debian 12 machine (run as root, or with sudo available).
#   sh setup.sh demo   install dependencies, build, install flowfold into /usr/local/bin (PREFIX=... to change),
#                      unfold a bundled example into example-out/cube.pdf with it
#   sh setup.sh test   install dependencies, build (release and ASan+UBSan), run the whole test suite, then a
#                      short fuzz run (fuzz/smoke.sh)
#   sh setup.sh build  build only (dependencies must be installed)
set -eu
cd "$(dirname "$0")"
JOBS=${JOBS:-2}
PREFIX=${PREFIX:-/usr/local}
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo

PACKAGES="build-essential cmake pkg-config libeigen3-dev libopenmesh-dev libcairo2-dev libpango1.0-dev
  libcli11-dev libtinygltf-dev nlohmann-json3-dev doctest-dev libdxflib-dev libjpeg62-turbo-dev fonts-dejavu-core"
TEST_PACKAGES="ca-certificates gzip qpdf poppler-utils libxml2-utils w3c-sgml-lib librsvg2-bin python3 python3-ezdxf clang
  libclang-rt-14-dev"

install_packages() {
  missing=""
  for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
  [ -z "$missing" ] && return 0
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
}

build() {  # build DIR [cmake options...]
  dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@"
  cmake --build "$dir" -j "$JOBS"
}

case "${1:-}" in
  demo)
    install_packages $PACKAGES
    build build
    # The README's commands are typed as `flowfold ...`: put it on the PATH.
    $SUDO cmake --install build --prefix "$PREFIX"
    mkdir -p example-out
    "$PREFIX/bin/flowfold" examples/cube.obj -o example-out/cube.pdf
    command -v flowfold >/dev/null || echo "note: $PREFIX/bin is not on your PATH; run $PREFIX/bin/flowfold" >&2
    ;;
  test)
    install_packages $PACKAGES $TEST_PACKAGES
    build build
    sh tests/fetch-test-models.sh build/test-models
    export FLOWFOLD_TEST_MODELS="$(pwd)/build/test-models"
    ctest --test-dir build --output-on-failure -j "$JOBS"
    build build-asan -DFLOWFOLD_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
    ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0" UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j "$JOBS"
    # A short fuzz run of every libFuzzer target (30 s each, two at a time; fuzz/smoke.sh says what fails it).
    # libclang-rt-14-dev holds libFuzzer and clang's sanitizer runtimes (clang only recommends it).
    JOBS="$JOBS" sh fuzz/smoke.sh
    ;;
  build)
    build build
    ;;
  *)
    echo "usage: sh setup.sh demo|test|build" >&2
    exit 2
    ;;
esac
