#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: install packages, build (Release, -j2), run CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
log=$(mktemp)
ctest --test-dir "$BUILD_DIR" --output-on-failure -j2 --timeout 900 | tee "$log"
# deps.sh installed everything the tests need, so a skipped test (the Python tests skip where the
# interpreter has no pytest) means the set-up is broken: fail loudly instead of passing with fewer tests.
if grep -q -- '\*\*\*Skipped' "$log"; then
  echo "scripts/test.sh: tests were skipped (see '***Skipped' above); install what they name" >&2
  exit 1
fi
