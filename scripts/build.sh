#!/usr/bin/env bash
# Configures and builds regrasp in Release into ./build (override with BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
# The Python module for Debian's python3 (scripts/deps.sh installs its NumPy and pytest) unless the
# caller names another: bash scripts/build.sh -DPython_EXECUTABLE=$(which python3)
python=()
if [ -x /usr/bin/python3 ] && [[ " $* " != *" -DPython_EXECUTABLE="* && " $* " != *" -DPython3_EXECUTABLE="* ]]; then
  python=(-DPython_EXECUTABLE=/usr/bin/python3)
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${python[@]}" "$@" >/dev/null
cmake --build "$BUILD_DIR" -j2
