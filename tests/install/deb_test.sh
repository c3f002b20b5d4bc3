#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` from the current build, `apt-get install ./biped_*.deb`,
# then the installed /usr/bin/biped walks flat.yaml from /, with the source and build trees
# hidden (private mount namespace) and its summary.json checked; the package is removed again
# on every exit. Needs root and apt-get (a failure otherwise, not a skip); no network when the
# runtime libraries are installed (they are, wherever the project builds).
# Usage: deb_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1
source_dir=$2

if [ "$(id -u)" != 0 ] || ! command -v apt-get > /dev/null; then
  echo "deb_test: FAIL: needs root and apt-get (it installs and removes the biped package)" >&2; exit 1
fi
if dpkg-query -W -f='${Status}' biped 2>/dev/null | grep -q "install ok installed"; then
  echo "deb_test: FAIL: a biped package is already installed; remove it first (apt-get remove biped)" >&2
  exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/biped-deb-test.XXXXXX")
installed=0
cleanup() {
  if [ "$installed" = 1 ]; then
    apt-get -o DPkg::Lock::Timeout=300 remove -y biped > "$tmp/remove.log" 2>&1 || cat "$tmp/remove.log" >&2
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "deb_test: FAIL: $*" >&2; exit 1; }

echo "== cpack -G DEB"
(cd "$build_dir" && cpack -G DEB -B "$tmp/pkg") > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; fail "cpack"; }
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build_dir/CPackConfig.cmake")
deb="$tmp/pkg/biped_${version}_amd64.deb"
[ -f "$deb" ] || { ls "$tmp/pkg"; fail "no $deb"; }
dpkg-deb -f "$deb" Package Version Architecture Depends
dpkg-deb -f "$deb" Depends | grep -q "libode" || fail "Depends does not name ODE's library"

echo "== apt-get install ./$(basename "$deb")"
installed=1
(cd "$tmp/pkg" && apt-get -o DPkg::Lock::Timeout=300 install -y --no-install-recommends "./$(basename "$deb")") \
  > "$tmp/apt.log" 2>&1 || { cat "$tmp/apt.log"; fail "apt-get install"; }
[ -x /usr/bin/biped ] || fail "/usr/bin/biped not installed"
[ -f /usr/share/biped/data/scenarios/flat.yaml ] || fail "data not installed under /usr/share/biped/data"

# The binary's shared libraries come from the system, none from the build.
ldd /usr/bin/biped > "$tmp/ldd.txt"
! grep -q "not found" "$tmp/ldd.txt" || { cat "$tmp/ldd.txt"; fail "missing shared libraries"; }
! grep -q -F -e "$source_dir" -e "$build_dir" "$tmp/ldd.txt" || { cat "$tmp/ldd.txt"; fail "links into the build"; }

echo "== biped walk (source and build trees hidden)"
walk=(/usr/bin/biped walk --scenario /usr/share/biped/data/scenarios/flat.yaml --set walk.steps=2
      --set duration_s=6 --out "$tmp/run" --no-plots)
if unshare -m --propagation private true 2>/dev/null; then
  unshare -m --propagation private bash -c '
    mount -t tmpfs tmpfs "$1"; [ -d "$2" ] && mount -t tmpfs tmpfs "$2"; shift 2; cd /; exec "$@"' \
    hide "$source_dir" "$build_dir" "${walk[@]}" > "$tmp/walk.log" 2>&1 || { cat "$tmp/walk.log"; fail "biped walk"; }
else
  echo "(unshare not allowed here: the source tree stays visible)"
  (cd / && "${walk[@]}") > "$tmp/walk.log" 2>&1 || { cat "$tmp/walk.log"; fail "biped walk"; }
fi
tail -5 "$tmp/walk.log"
[ -s "$tmp/run/summary.json" ] || fail "no summary.json"
[ -s "$tmp/run/walk.mcap" ] || fail "no walk.mcap"
grep -q '"fell": *false' "$tmp/run/summary.json" || { cat "$tmp/run/summary.json"; fail "summary.json: the robot fell"; }
echo "deb_test: PASS"
