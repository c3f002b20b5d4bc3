#!/usr/bin/env bash
# Quick start: installs the dependencies, builds, then walks the default scenario
# (`biped walk`; any arguments are passed through, e.g. --scenario data/scenarios/flat.yaml).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec "${BIPED_BUILD_DIR:-build}/app/biped" walk "$@"
