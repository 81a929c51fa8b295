#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: install packages, build (Release, -j2), run CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure -j2 --timeout 900
