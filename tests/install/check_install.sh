#!/usr/bin/env bash
# check_install.sh SOURCE_DIR [CMAKE_ARG...]
#
# The install tree, checked from the outside (ctest install_tree_consumer, opt-in with
# -DGRAINBRIDGE_TEST_INSTALL=ON; docs/user-guide.md, section 8):
#   1. configures a fresh build of SOURCE_DIR with -DBUILD_TESTING=OFF, GoogleTest, Google
#      Benchmark, VTK, Boost and METIS hidden from CMake (CMAKE_DISABLE_FIND_PACKAGE_*), plus the
#      given CMAKE_ARGs, and builds it;
#   2. installs it with cmake --install --prefix into a temporary prefix and checks the tree
#      (headers, libraries, bin/grainbridge, the CMake package; no tests, no benchmarks; no path
#      into the source or build directory in the installed CMake files);
#   3. runs PREFIX/bin/grainbridge on input/dem_axial_compression.xml (exit 0, summary.json);
#   4. configures and builds tests/install/consumer against -DCMAKE_PREFIX_PATH=PREFIX and runs it.
# Everything happens in one temporary directory, removed at the end unless
# GB_INSTALL_CHECK_KEEP=1. Build parallelism: GB_INSTALL_CHECK_JOBS (default 2).
#
# GB_INSTALL_CHECK_BUILD=DIR (the quick form, ctest install_tree_from_build, in the default
# suite): step 1 only configures (BUILD_TESTING=OFF, the test packages hidden) and checks that
# the build system has no test or benchmark target; steps 2-4 install the existing build DIR
# (its install rules are the same: they never include tests or benchmarks).
set -euo pipefail

if [ $# -lt 1 ] || [ ! -f "$1/CMakeLists.txt" ]; then
  echo "usage: $0 SOURCE_DIR [CMAKE_ARG...]" >&2
  exit 2
fi
src="$(cd "$1" && pwd)"
shift
jobs="${GB_INSTALL_CHECK_JOBS:-2}"
work="$(mktemp -d "${TMPDIR:-/tmp}/grainbridge-install-check.XXXXXX")"
build="$work/build" prefix="$work/prefix" consumer="$work/consumer"

cleanup() {
  if [ "${GB_INSTALL_CHECK_KEEP:-0}" = 1 ]; then
    echo "[check_install] kept $work"
  else
    rm -rf "$work"
  fi
}
trap cleanup EXIT

start=$SECONDS
step() { echo "[check_install] $(( SECONDS - start )) s: $*"; }
fail() { echo "[check_install] FAILED: $*" >&2; exit 1; }
# Runs a command with its output in a log; on failure prints the log's end and stops.
logged() {
  local log="$work/$1.log"
  shift
  "$@" >"$log" 2>&1 || { tail -n 40 "$log" >&2; fail "$* (log: $log)"; }
}

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

step "configuring $src with -DBUILD_TESTING=OFF into $build"
logged configure cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_METIS=ON "$@"
[ ! -d "$build/tests" ] || fail "tests were configured with BUILD_TESTING=OFF"
targets="$(cmake --build "$build" --target help)"
for t in bench_dem_explicit_step bench_cost_growth solvers_test grainbridge_test_main; do
  ! grep -qw "$t" <<<"$targets" || fail "target $t exists with BUILD_TESTING=OFF"
done

if [ -n "${GB_INSTALL_CHECK_BUILD:-}" ]; then
  build="$(cd "$GB_INSTALL_CHECK_BUILD" && pwd)"
  step "installing the existing build $build (GB_INSTALL_CHECK_BUILD)"
else
  step "building (-j $jobs)"
  logged build cmake --build "$build" -j "$jobs"
  for t in bench_dem_explicit_step bench_cost_growth; do
    [ ! -e "$build/bin/$t" ] || fail "$t was built with BUILD_TESTING=OFF"
  done
fi

step "installing into $prefix"
logged install cmake --install "$build" --prefix "$prefix"
[ -x "$prefix/bin/grainbridge" ] || fail "no $prefix/bin/grainbridge"
config="$(find "$prefix" -name grainbridgeConfig.cmake)"
[ -n "$config" ] || fail "no grainbridgeConfig.cmake under $prefix"
for f in grainbridgeConfigVersion.cmake grainbridgeTargets.cmake; do
  [ -f "$(dirname "$config")/$f" ] || fail "no $f beside $config"
done
for m in core dem micropolar coupling io solvers; do
  [ -n "$(find "$prefix" -name "libgrainbridge_$m.*")" ] || fail "no library libgrainbridge_$m under $prefix"
  [ -n "$(find "$prefix/include/grainbridge/$m" -name '*.hpp' 2>/dev/null)" ] ||
    fail "no headers in $prefix/include/grainbridge/$m"
done
[ -f "$prefix/include/grainbridge/dem/ParticleChainModel.hpp" ] || fail "ParticleChainModel.hpp not installed"
# Nothing else: bin/ holds grainbridge alone, every library is a grainbridge module.
[ "$(ls "$prefix/bin")" = grainbridge ] || fail "bin/ holds more than grainbridge: $(ls "$prefix/bin")"
unexpected="$(find "$prefix" -name 'lib*' -type f ! -name 'libgrainbridge_*')"
[ -z "$unexpected" ] || fail "libraries other than grainbridge's installed: $unexpected"
if grep -rlF -e "$src" -e "$build" "$(dirname "$config")"; then
  fail "the installed CMake files name the source or build directory"
fi
step "install tree: $(find "$prefix" -type f | wc -l) files; package in ${config#"$prefix"/}"

step "running $prefix/bin/grainbridge on input/dem_axial_compression.xml"
logged run "$prefix/bin/grainbridge" "$src/input/dem_axial_compression.xml" --output "$work/out" --quiet
[ -f "$work/out/summary.json" ] || fail "the run wrote no summary.json"

step "configuring the consumer tests/install/consumer against -DCMAKE_PREFIX_PATH=$prefix"
logged consumer-configure cmake -S "$src/tests/install/consumer" -B "$consumer" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
found="$(sed -n 's/^grainbridge_DIR:PATH=//p' "$consumer/CMakeCache.txt")"
[ "$found" = "$(dirname "$config")" ] || fail "the consumer found grainbridge in '$found', not in the prefix"
step "building the consumer"
logged consumer-build cmake --build "$consumer" -j "$jobs"
step "running the consumer"
"$consumer/grainbridge_consumer" || fail "grainbridge_consumer exited with $?"
step "install tree OK"
