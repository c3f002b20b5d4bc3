#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite with ctest. Exits non-zero
# when any test fails. BIPED_TEST_JOBS overrides the number of parallel tests.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir "${BIPED_BUILD_DIR:-build}" --output-on-failure -j"${BIPED_TEST_JOBS:-2}"
