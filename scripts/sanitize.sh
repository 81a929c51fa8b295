#!/usr/bin/env bash
# Builds regrasp with AddressSanitizer + UBSan (including float-cast-overflow) into build-asan and runs
# the whole test suite there, LeakSanitizer on, with scripts/lsan.supp for leaks inside fontconfig and
# assimp (each justified there). Any sanitizer report fails the test that triggered it.
# Usage: scripts/sanitize.sh [ctest arguments, e.g. -R "scene|plan"]
#   TARGETS="test_core regrasp" scripts/sanitize.sh ...   builds only those targets first (then the
#   suite is partial: the executables not built have no test cases; the script says so)
# The whole suite is every Catch2 case of every test executable (nlp, planners, sim, the CLI and the
# bench included) less the Python and install tests, which a sanitized build leaves out. Test cases are
# listed when ctest runs (DISCOVERY_MODE PRE_TEST, tests/CMakeLists.txt), under the options below.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-asan}
JOBS=${JOBS:-2}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 -g1: sanitized builds compile slowly; this keeps them at about twice the Release build time.
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DREGRASP_SANITIZE=ON -DREGRASP_TEST_TIMEOUT=3000 "${launcher[@]}" >/dev/null
supp="$PWD/scripts/lsan.supp"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0
export LSAN_OPTIONS=suppressions=$supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
cmake --build "$BUILD_DIR" -j"$JOBS" ${TARGETS:+--target $TARGETS}
[ -n "${TARGETS:-}" ] && echo "sanitize.sh: only TARGETS=$TARGETS were built: a partial suite" >&2
# Sanitized code runs several times slower: a generous per-test timeout (REGRASP_TEST_TIMEOUT above;
# each test's TIMEOUT property overrides `ctest --timeout`).
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" "$@"
