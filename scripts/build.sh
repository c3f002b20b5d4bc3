#!/usr/bin/env bash
# Configures and builds biped (Release) into build/ with two parallel jobs.
# BIPED_BUILD_DIR overrides the build folder; BIPED_JOBS the number of jobs (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${BIPED_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"${BIPED_JOBS:-2}"
