#!/usr/bin/env bash
# Installs everything biped needs on Debian 12 (bookworm): the Debian packages for building and
# testing, then the reference MCAP reader (Node.js packages) used by the recorder tests.
# Idempotent: apt is skipped entirely when every package is already installed, and `npm ci` is
# skipped when tests/recorder/node/node_modules matches package-lock.json, so reruns are fast and
# work offline. Run as root (or with sudo available) on a fresh machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  build-essential cmake pkg-config git ca-certificates python3
  libeigen3-dev libode-dev liburdfdom-dev liburdfdom-tools libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libzstd-dev zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev libopencv-dev
  libceres-dev liborocos-kdl-dev libkdl-parser-dev libtinyxml2-dev
  slurm-wlm munge
)
# Node.js runs the reference MCAP reader. A node/npm already on the machine (e.g. NodeSource's
# nodejs, which bundles npm) is kept: Debian's nodejs/npm would replace or conflict with it.
if command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
  echo "install-deps: using the installed node $(node --version) and npm $(npm --version)"
else
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
  [[ "$status" == ii* ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} Debian packages are installed; skipping apt"
else
  echo "install-deps: installing ${missing[*]}"
  sudo=()
  if ((EUID != 0)); then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "install-deps: error: packages missing (${missing[*]}) and not root; rerun as root" >&2
      exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The reference MCAP reader for the recorder conformance tests.
node_dir=tests/recorder/node
if [[ -f "$node_dir/package-lock.json" ]]; then
  stamp="$node_dir/node_modules/.biped-install-stamp"
  want="$(sha256sum "$node_dir/package-lock.json" | cut -d' ' -f1) node $(node --version)"
  if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
    echo "install-deps: $node_dir/node_modules is up to date; skipping npm ci"
  else
    echo "install-deps: npm ci --prefix $node_dir"
    npm ci --prefix "$node_dir" --no-audit --no-fund
    echo "$want" >"$stamp"
  fi
fi
echo "install-deps: done"
