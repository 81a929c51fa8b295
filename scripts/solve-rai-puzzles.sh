#!/usr/bin/env bash
# Plans and replays every published rai .g puzzle (benchmarks/rai-puzzles/ beside the clone, README
# there) with `regrasp plan FILE.g --method M --seed S --time-limit T` and prints one line per file
# (exit code, status, validated, time, the blockers moved) and the totals: how many solved and
# validated, the median time. Not a ctest (the suite never reads ../shared): run by hand.
# Usage: scripts/solve-rai-puzzles.sh [-j JOBS] [-o OUTDIR] [-- EXTRA PLAN FLAGS...]
#   REGRASP=path/to/regrasp (default build/regrasp), DIR (default ../shared/benchmarks/rai-puzzles),
#   METHOD (rmp), SEED (1), LIMIT (60). JOBS at most 2 on the shared machine (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=2 out=""
while [[ $# -gt 0 ]]; do
  case $1 in
    -j) jobs=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "usage: $0 [-j JOBS] [-o OUTDIR] [-- EXTRA PLAN FLAGS...]" >&2; exit 2 ;;
  esac
done
dir=${DIR:-../shared/benchmarks/rai-puzzles}
bin=$(realpath "${REGRASP:-build/regrasp}")
out=${out:-$(mktemp -d /tmp/rai-puzzles.XXXXXX)}
mkdir -p "$out"
export bin out METHOD=${METHOD:-rmp} SEED=${SEED:-1} LIMIT=${LIMIT:-60}
extra=("$@")
export EXTRA="${extra[*]:-}"

run_one() {
  local file=$1 tag rc
  tag=$(basename "$file" .g)
  # shellcheck disable=SC2086
  nice "$bin" plan "$file" --method "$METHOD" --seed "$SEED" --time-limit "$LIMIT" -o "$out/$tag.json" \
    $EXTRA >"$out/$tag.log" 2>&1 && rc=0 || rc=$?
  echo "$rc" >"$out/$tag.rc"
}
export -f run_one
find "$dir" -name '*.g' ! -name 'base-walls-min.g' | sort >"$out/files"
xargs -a "$out/files" -P "$jobs" -I{} bash -c 'run_one "$1"' _ {}

n=0 ok=0 times=()
printf '%-16s %3s %-10s %-9s %7s  %s\n' file rc status validated time_s moved
while read -r file; do
  tag=$(basename "$file" .g); n=$((n + 1))
  rc=$(cat "$out/$tag.rc")
  status=$(grep -o '"status": "[a-z]*"' "$out/$tag.json" 2>/dev/null | cut -d'"' -f4 || true)
  validated=$(grep -o '"validated": [a-z]*' "$out/$tag.json" 2>/dev/null | awk '{print $2}' || true)
  t=$(grep -o '"time_s": [0-9.e+-]*' "$out/$tag.json" 2>/dev/null | head -n 1 | awk '{print $2}' || true)
  moved=$(grep '^moved blockers:' "$out/$tag.log" | cut -d: -f2- || true)
  [[ $rc == 0 ]] && ok=$((ok + 1))
  [[ -n $t ]] && times+=("$t")
  printf '%-16s %3s %-10s %-9s %7.2f %s\n' "$tag" "$rc" "${status:--}" "${validated:--}" "${t:-0}" "${moved:- -}"
done <"$out/files"
median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "-"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2}')
echo "solved and validated: $ok/$n  median time_s: $median  (method $METHOD, seed $SEED, limit $LIMIT s; logs in $out)"
