#!/usr/bin/env bash
# The release run (issue 33): every number the README reports, from one commit and one command.
#
#   scripts/release.sh OUT [--jobs J] [--parts LIST] [--shard I/N] [--dry-run] [--allow-dirty]
#
# Runs each part below as `regrasp bench ... --out OUT/PART` with build/regrasp, then writes the tables
# (scripts/release-tables.py OUT > OUT/TABLES.md). Resumable: rerun the same command and every part
# skips the runs it has (bench's resume), so a release can be spread over several sittings. Shardable:
# --shard I/N passes to every bench (one slice per machine; merge with `regrasp bench-merge`). One
# commit: OUT/RELEASE.json records the commit of build/regrasp at the first start, and a later start
# with another commit, or with uncommitted changes (`-dirty`, unless --allow-dirty), is refused.
# Every bench folder's bench.json and tables carry the commit and the machine too.
#
# Parts (--parts takes a comma-separated subset, in any order; default all, in this order):
#   paper         Tables I, II, Fig. 5: the paper suite, five methods, 60 s (800 runs)
#   strict        the paper suite with RMP under the strict replay (the held object drags on the floor)
#   ablation      every addition that is on by default switched off alone, and rmp+paper, with rmp beside:
#                 on the paper suite (RMP, 160 runs each) and on the generality dev set (100 each)
#   generality    the fresh generality test set (scenes/generality/test2, 200 problems), rmp, 60 s
#   movables      the fresh movables test set (scenes/movables/test2, 200 problems), rmp, 60 s
#   orientation   the fresh orientation test set (scenes/orientation/test3) and its 2-DoF twins, rmp, 60 s
#   puzzles       the public puzzles (../shared/benchmarks), rmp, 10 seeds, 60 s, comfort and contact
#   baselines     rnd and rndh on every 4th problem of each family of the generality and the movables test
#                 sets (bench --every 4: 52 problems each, rmp's results on the same problems beside them);
#                 they time out on most problems, so the full sets would cost about 5 h of 60 s timeouts
# Wall time on 2 cores, measured on 7aeb8a9: paper 34 min, strict 1 min, generality 10 min, movables 10 min,
# orientation 13 min, puzzles 38 min, ablation about 2 h (paper suite 11 min), baselines about 1.3 h (estimated).
# The additions are read from `regrasp plan --help` (its "Additions beyond the paper" list; opt-in ones,
# off by default, are not ablated), so a new addition is ablated without editing this file.
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 ]] || usage
case "$1" in -h|--help) usage ;; esac
OUT=$1; shift
JOBS=2 PARTS="paper,strict,generality,movables,orientation,puzzles,ablation,baselines" SHARD="0/1" DRY=0 DIRTY=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) JOBS=$2; shift 2 ;;
    --parts) PARTS=$2; shift 2 ;;
    --shard) SHARD=$2; shift 2 ;;
    --dry-run) DRY=1; shift ;;
    --allow-dirty) DIRTY=1; shift ;;
    -h|--help) usage ;;
    *) echo "release.sh: unknown option '$1'; see --help" >&2; exit 2 ;;
  esac
done
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${REGRASP:-$ROOT/build/regrasp}
[[ -x $BIN ]] || { echo "release.sh: $BIN not found; build first (bash scripts/build.sh) or set REGRASP" >&2; exit 2; }
COMMIT=$("$BIN" --version | sed -n 's/.*(commit \([^)]*\)).*/\1/p')
[[ -n $COMMIT ]] || { echo "release.sh: '$BIN --version' names no commit" >&2; exit 2; }
if [[ $COMMIT == *-dirty && $DIRTY == 0 ]]; then
  echo "release.sh: $BIN was built from a tree with uncommitted changes ($COMMIT): commit, rebuild, or pass --allow-dirty" >&2
  exit 2
fi
for p in ${PARTS//,/ }; do
  case "$p" in paper|strict|ablation|generality|movables|orientation|puzzles|baselines) ;;
    *) echo "release.sh: --parts: unknown part '$p'; use paper, strict, ablation, generality, movables, orientation, puzzles, baselines" >&2; exit 2 ;;
  esac
done
[[ $DRY == 1 ]] || mkdir -p "$OUT"
if [[ $DRY == 1 ]]; then
  :
elif [[ -f $OUT/RELEASE.json ]]; then
  had=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["commit"])' "$OUT/RELEASE.json")
  if [[ $had != "$COMMIT" ]]; then
    echo "release.sh: $OUT was started with commit $had, this build is $COMMIT: one release, one commit (use a new OUT)" >&2
    exit 2
  fi
else
  python3 - "$OUT/RELEASE.json" "$COMMIT" <<'EOF'
import json, os, platform, sys, time
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.processor())
json.dump({"commit": sys.argv[2], "started": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
           "machine": f"{os.cpu_count()} cores, {cpu}, {platform.system()} {platform.release()}", "parts": {}},
          open(sys.argv[1], "w"), indent=2)
EOF
fi

# The additions on by default, from the planner's own help.
additions() {
  "$BIN" plan --help | sed -n '/^Additions beyond the paper/,$p' | grep -- '--no-' | grep -v 'opt-in' |
    sed -n 's/^ *--no-\([a-z-]*\).*/\1/p'
}

bench() {  # bench PART ARGS...: one bench folder of the release, timed into RELEASE.json
  local part=$1; shift
  local cmd=("$BIN" bench "$@" --jobs "$JOBS" --shard "$SHARD" --root "$ROOT" --out "$OUT/$part")
  echo "== $part: ${cmd[*]}"
  [[ $DRY == 1 ]] && return 0
  local t0; t0=$(date +%s)
  "${cmd[@]}"
  python3 - "$OUT/RELEASE.json" "$part" "$t0" "$(date +%s)" "${cmd[*]}" <<'EOF'
import json, sys, time
f, part, t0, t1, cmd = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
d = json.load(open(f))
p = d["parts"].setdefault(part, {"command": cmd, "wall_s": 0, "sittings": 0})
p["wall_s"] += t1 - t0
p["sittings"] += 1
p["finished"] = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(t1))
json.dump(d, open(f, "w"), indent=2)
EOF
}

for p in ${PARTS//,/ }; do
  case "$p" in
    paper) bench paper --suite paper --time-limit 60 --methods rmp,rmpfix,rmpfree,rnd,rndh ;;
    strict) bench strict --suite paper --time-limit 60 --methods rmp --strict-replay ;;
    ablation)
      methods="rmp,rmp+paper"
      for a in $(additions); do methods+=",rmp+no-$a"; done
      bench ablation-paper --suite paper --time-limit 60 --methods "$methods"
      bench ablation-generality --suite generality-dev --time-limit 60 --methods "$methods" ;;
    generality) bench generality --suite generality-test2 --time-limit 60 --methods rmp ;;
    movables) bench movables --suite movables-test2 --time-limit 60 --methods rmp ;;
    baselines)
      bench generality-baselines --suite generality-test2 --time-limit 60 --methods rnd,rndh --every 4
      bench movables-baselines --suite movables-test2 --time-limit 60 --methods rnd,rndh --every 4 ;;
    orientation)
      bench orientation --suite orientation-test3 --time-limit 60 --methods rmp
      bench orientation-2dof --scenes "$ROOT/scenes/orientation/test3/2dof" --time-limit 60 --methods rmp ;;
    puzzles)
      bench puzzles --suite puzzles --time-limit 60 --methods rmp
      bench puzzles-contact --suite puzzles --time-limit 60 --methods rmp --clearance contact ;;
  esac
done
[[ $DRY == 1 ]] && exit 0
python3 "$ROOT/scripts/release-tables.py" "$OUT" > "$OUT/TABLES.md"
echo "release.sh: tables in $OUT/TABLES.md (commit $COMMIT)"
