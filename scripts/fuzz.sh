#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz and runs each for SECONDS
# (default 60), seeded with the project's own files. Findings (crash-*, leak-*, timeout-*) land in
# build-fuzz/findings/TARGET/; the script exits 1 if any target found something.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: fuzz_scene fuzz_plan fuzz_urdf fuzz_mesh
# fuzz_rai_g)
# Needs: apt-get install -y clang-14 libclang-rt-14-dev
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_scene fuzz_plan fuzz_urdf fuzz_mesh fuzz_rai_g)
BUILD_DIR=${BUILD_DIR:-build-fuzz}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREGRASP_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 \
  "${launcher[@]}" >/dev/null
cmake --build "$BUILD_DIR" -j"${JOBS:-2}" --target "${targets[@]}"

# Seed corpora from the project's files (copied: libFuzzer adds new inputs to the first corpus dir).
seed() {
  local dir=$1; shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$dir/" || true; done
}
corpus=$BUILD_DIR/corpus
seed "$corpus/fuzz_scene" scenes/*.yaml scenes/test/*.yaml $(ls scenes/maze_sets/*/*.yaml 2>/dev/null | head -20)
seed "$corpus/fuzz_plan" tests/fuzz/seeds/*.json
seed "$corpus/fuzz_urdf" robots/*.urdf
seed "$corpus/fuzz_mesh" scenes/meshes/*
seed "$corpus/fuzz_rai_g" tests/data/rai/*.g

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
status=0
for t in "${targets[@]}"; do
  findings=$BUILD_DIR/findings/$t
  mkdir -p "$findings"
  log=$BUILD_DIR/$t.log
  echo "== $t: ${SECONDS_PER_TARGET} s"
  if "$BUILD_DIR/tests/fuzz/$t" "$corpus/$t" -max_total_time="$SECONDS_PER_TARGET" -max_len=65536 -timeout=10 \
      -rss_limit_mb=4096 -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1; then
    echo "   no findings"
  else
    echo "   FINDINGS: see $log and $findings/"
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$log" | sed 's/^/   /' || true
done
exit $status
