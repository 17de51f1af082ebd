#!/usr/bin/env bash
# Sets up a Debian 12 machine for clutterplan and builds it, then runs the demo or the tests.
#   bash apps/bootstrap.sh demo   install what is missing, build, plan a grasp on the shelf scene
#                                 and replay it in Box2D
#   bash apps/bootstrap.sh test   install what is missing, build, run the whole test suite, then
#                                 build the fuzz targets with clang (ASan + UBSan) and run each
#                                 on a fixed number of inputs, and most of the suite under the
#                                 same sanitizers (docs/hardening.md)
# Environment: CLUTTERPLAN_BUILD_DIR (default: build/ in the checkout), JOBS (default: nproc),
# CLUTTERPLAN_FUZZ_BUILD_DIR (default: the build folder with -fuzz appended).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${CLUTTERPLAN_BUILD_DIR:-$root/build}
fuzz_dir=${CLUTTERPLAN_FUZZ_BUILD_DIR:-$build_dir-fuzz}
jobs=${JOBS:-$(nproc)}
mode=${1:-demo}

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libfcl-dev libccd-dev libbox2d-dev libyaml-cpp-dev
  libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libompl-dev libcli11-dev libspdlog-dev libfmt-dev libtbb-dev libxxhash-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev librsvg2-bin
  python3-dev pybind11-dev python3-numpy python3-jsonschema
)
# The test mode also fuzzes (clang and its libFuzzer runtime), loads the viewer's pages in a
# real headless browser (chromium) and builds the API reference (doxygen).
[ "${1:-demo}" = "test" ] && packages+=(clang-14 libclang-rt-14-dev chromium doxygen)

install_missing() {
  local missing=()
  for package in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "bootstrap: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

configure_and_build() {
  local targets=("$@")  # none: everything
  local generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  # CI keeps the library's build warning-free: there its warnings are errors.
  local werror=()
  [ "${CI:-}" = "true" ] && werror=(-DCLUTTERPLAN_WERROR=ON)
  # The Python package is built for Debian's interpreter, where python3-numpy is installed
  # (another python3 earlier on PATH, such as pyenv's, would not have it).
  local python=()
  [ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
  # RelWithDebInfo's -O2 without its debug information, which doubles the compile time of a
  # cold build; a build of your own (cmake -S . -B build) keeps RelWithDebInfo for gdb and perf.
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" "${werror[@]}" "${python[@]}" >/dev/null
  fi
  if [ ${#targets[@]} -gt 0 ]; then
    cmake --build "$build_dir" --parallel "$jobs" --target "${targets[@]}"
  else
    cmake --build "$build_dir" --parallel "$jobs"
  fi
}

install_missing
app="$build_dir/bin/clutterplan"

case "$mode" in
  demo)
    # Only what the demo runs: the app and the bundled plugins (the tests, benchmarks and the
    # Python package are built by the test mode, or by a plain `cmake --build build`).
    configure_and_build clutterplan_app clutterplan_bundled_plugins
    "$app" validate "$root/scenes/shelf.yaml"
    "$app" plan "$root/scenes/shelf.yaml" --svg "$build_dir/shelf_plan.svg" --check
    ;;
  test)
    configure_and_build
    ctest --test-dir "$build_dir" --output-on-failure --parallel "$jobs"
    # The readers of untrusted input under libFuzzer with ASan + UBSan: only the library and
    # the fuzz targets are built with clang, then `ctest -L fuzz` runs each (fuzz/CMakeLists.txt).
    generator=()
    command -v ninja >/dev/null && generator=(-G Ninja)
    if [ ! -f "$fuzz_dir/CMakeCache.txt" ]; then
      cmake -S "$root" -B "$fuzz_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_COMPILER=clang++-14 -DCLUTTERPLAN_SANITIZE=address,undefined \
        -DCLUTTERPLAN_FUZZ=ON -DCLUTTERPLAN_BUILD_BENCHMARKS=OFF -DCLUTTERPLAN_BUILD_PYTHON=OFF >/dev/null
    fi
    cmake --build "$fuzz_dir" --parallel "$jobs" --target fuzz_scene_loader \
      fuzz_push_file_loader fuzz_plan_file_loaders fuzz_push_table_reader fuzz_refined_rows_reader
    ctest --test-dir "$fuzz_dir" --output-on-failure --parallel "$jobs" -L fuzz
    # The suite under the same ASan + UBSan build, but for the groups that run the app's
    # commands end to end (cli, experiments: two thirds of its time under ASan; they run in the
    # normal build above). docs/hardening.md, "Sanitizers".
    cmake --build "$fuzz_dir" --parallel "$jobs"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
      ctest --test-dir "$fuzz_dir" --output-on-failure --parallel "$jobs" -LE fuzz \
      -E '^(cli|experiments)\.'
    ;;
  *)
    echo "usage: bash apps/bootstrap.sh demo|test" >&2
    exit 2
    ;;
esac
