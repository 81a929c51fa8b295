#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz and runs each for SECONDS
# (default 60), seeded with the project's own files. Findings (crash-*, leak-*, timeout-*) land in
# build-fuzz/findings/TARGET/; the script exits 1 if any target found something.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: fuzz_scene fuzz_plan fuzz_urdf fuzz_mesh
# fuzz_rai_g fuzz_rai_includes)
#   PARALLEL=2 scripts/fuzz.sh 600   runs two targets at a time (the machine is shared: at most 2)
# Needs: apt-get install -y clang-14 libclang-rt-14-dev
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_scene fuzz_plan fuzz_urdf fuzz_mesh fuzz_rai_g fuzz_rai_includes)
PARALLEL=${PARALLEL:-1}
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
seed "$corpus/fuzz_rai_includes" tests/fuzz/seeds/rai_includes/*

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
# One target for SECONDS_PER_TARGET; its summary goes to BUILD_DIR/TARGET.summary, exit 1 on findings.
run_target() {
  local t=$1 findings=$BUILD_DIR/findings/$1 log=$BUILD_DIR/$1.log
  mkdir -p "$findings"
  local verdict="no findings" rc=0
  if ! "$BUILD_DIR/tests/fuzz/$t" "$corpus/$t" -max_total_time="$SECONDS_PER_TARGET" -max_len=65536 -timeout=10 \
      -rss_limit_mb=4096 -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1; then
    verdict="FINDINGS: see $log and $findings/"
    rc=1
  fi
  { echo "== $t: ${SECONDS_PER_TARGET} s"; echo "   $verdict"
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$log" | sed 's/^/   /' || true; } >"$BUILD_DIR/$t.summary"
  return $rc
}
status=0
pids=()
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$PARALLEL" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
for t in "${targets[@]}"; do cat "$BUILD_DIR/$t.summary"; done
exit $status
