#!/usr/bin/env bash
# Install and reuse: `cmake --install` of the current build into a temporary prefix, then a small
# project outside the tree (tests/install/consumer) configured with find_package(biped) against
# that prefix, built, and run for one controller tick. Also runs the installed `biped` once, so
# that it is seen to read the installed data (with the source tree hidden when the system allows
# a private mount namespace).
# Usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR SOURCE_DIR [CXX_COMPILER]
set -euo pipefail
build_dir=$1
consumer_src=$2
source_dir=$3
cxx=${4:-}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/biped-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

echo "== cmake --install $build_dir --prefix $prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }

# What must be there, and what must not (tests, benchmarks).
for f in bin/biped include/biped/controller/walking_controller.h include/biped/robot/robot_model.h \
         lib/libbiped_controller.a lib/libbiped_robot.a lib/cmake/biped/bipedConfig.cmake \
         lib/cmake/biped/bipedConfigVersion.cmake lib/cmake/biped/bipedTargets.cmake \
         share/biped/data/hrp2/hrp2.urdf share/biped/data/params share/biped/data/scenarios/flat.yaml \
         share/biped/data/suites; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
extra=$(find "$prefix/bin" -type f ! -name biped)
[ -z "$extra" ] || fail "unexpected programs installed: $extra"
! grep -q -i -E '_test$|bench' <(find "$prefix" -type f -printf '%f\n') || fail "a test or benchmark was installed"

echo "== consumer: configure against $prefix"
cxx_arg=()
[ -n "$cxx" ] && cxx_arg=(-DCMAKE_CXX_COMPILER="$cxx")
cmake -S "$consumer_src" -B "$tmp/consumer-build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" "${cxx_arg[@]}" > "$tmp/configure.log" 2>&1 \
  || { cat "$tmp/configure.log"; fail "consumer configure"; }
grep -q "biped_DIR:PATH=$prefix/lib/cmake/biped" "$tmp/consumer-build/CMakeCache.txt" \
  || fail "find_package(biped) did not find the temporary install tree"

echo "== consumer: build"
cmake --build "$tmp/consumer-build" -j1 > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "consumer build"; }

# Hide a directory for one command: a private mount namespace with an empty tmpfs over it
# (root only; the hiding is skipped where unshare is not allowed).
hide_and_run() {
  if [ "$(id -u)" = 0 ] && unshare -m --propagation private true 2>/dev/null; then
    unshare -m --propagation private bash -c '
      mount -t tmpfs tmpfs "$1"; [ -d "$2" ] && mount -t tmpfs tmpfs "$2"; shift 2; cd /; exec "$@"' \
      hide "$source_dir" "$build_dir" "$@"
  else
    (cd / && "$@")
  fi
}

if hide_and_run test -e "$source_dir/data/params"; then
  echo "(the source tree stays visible: no private mount namespace here)"
else
  echo "(source and build trees hidden while the installed programs run)"
fi

echo "== consumer: run"
out=$(hide_and_run "$tmp/consumer-build/biped_consumer") || { echo "$out"; fail "consumer exited non-zero"; }
echo "$out"
grep -q "^tick 0 ok$" <<<"$out" || fail "consumer did not report 'tick 0 ok'"
grep -q "^footprints planned: 5$" <<<"$out" || fail "consumer did not plan the 2-step walk"

echo "== installed biped reads the installed data"
sim_out=$(hide_and_run "$prefix/bin/biped" sim --scenario "$prefix/share/biped/data/scenarios/stand.yaml" --duration 0.05 2>&1) \
  || { echo "$sim_out"; fail "installed biped sim exited non-zero"; }
echo "$sim_out" | tail -3
echo "install_test: PASS"
