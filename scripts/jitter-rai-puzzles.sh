#!/usr/bin/env bash
# A held-out check for the planner on published rai .g puzzles that were used to develop it (the
# escape of planners/escape.h was developed on four-blocks, wall-hard, lock and p4-four-blocks): do
# nearby variants solve too, or only the exact files? Copies the puzzles (benchmarks/rai-puzzles/
# beside the clone) to OUTDIR/worlds and writes N variants of each named file beside it (NAME-jK.g):
# every blocker frame `objN` shifted by a uniform draw in +-DM metres along x and y (a compound moves
# as a whole: its parts are relative to it), the agent by +-DA. The target, walls and goal stay.
# Then plans each variant once (--seed 1) and prints one line per variant and the totals. A variant
# whose movables start in collision is reported as such (exit 2 of the loader) and not counted.
# Not a ctest (the suite never reads ../shared): run by hand.
# Usage: scripts/jitter-rai-puzzles.sh [-n N] [-m DM] [-a DA] [-s SEED] [-o OUTDIR] FILE.g...
#   FILE.g relative to the rai-puzzles folder, e.g. segman/config/lock/lock.g; defaults: the four
#   above, N 10, DM 0.015, DA 0.03, SEED 1. REGRASP (the binary), LIMIT (s, default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
n=10 dm=0.015 da=0.03 seed=1 out=""
while [[ $# -gt 0 ]]; do
  case $1 in
    -n) n=$2; shift 2 ;;
    -m) dm=$2; shift 2 ;;
    -a) da=$2; shift 2 ;;
    -s) seed=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    -*) echo "usage: $0 [-n N] [-m DM] [-a DA] [-s SEED] [-o OUTDIR] FILE.g..." >&2; exit 2 ;;
    *) break ;;
  esac
done
files=("$@")
[[ ${#files[@]} -gt 0 ]] || files=(segman/config/four-blocks/four-blocks.g segman/config/wall-hard/wall-hard.g
                                   segman/config/lock/lock.g manipulation-puzzles/puzzles/p4-four-blocks.g)
src=${DIR:-../shared/benchmarks/rai-puzzles}
[[ -d $src ]] || { echo "$0: $src not found (set DIR)" >&2; exit 2; }
regrasp=${REGRASP:-build/regrasp}
[[ -x $regrasp ]] || { echo "$0: $regrasp not found (build first or set REGRASP)" >&2; exit 2; }
out=${out:-$(mktemp -d /tmp/rai-jitter.XXXXXX)}
rm -rf "$out/worlds"
mkdir -p "$out"
cp -r "$src" "$out/worlds"
python3 - "$out/worlds" "$n" "$dm" "$da" "$seed" "${files[@]}" <<'PY'
import pathlib, random, re, sys
root, n, dm, da, seed = pathlib.Path(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5])
header = re.compile(r'^\s*([A-Za-z0-9_]+)\s*\(')
q = re.compile(r'Q:\s*\[\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)')
for rel in sys.argv[6:]:
    path = root / rel
    text = path.read_text().splitlines(keepends=True)
    for k in range(1, n + 1):
        rng = random.Random(f"{seed}:{rel}:{k}")
        out, frame, done = [], None, set()
        for line in text:
            m = header.match(line)
            if m: frame = m.group(1)
            blocker = frame is not None and re.fullmatch(r'obj[0-9]+', frame)
            agent = frame in ('ego', 'egoJoint')
            mq = q.search(line)
            if mq and (blocker or agent) and frame not in done and (blocker or float(mq.group(1)) or float(mq.group(2))):
                d = dm if blocker else da
                x = float(mq.group(1)) + rng.uniform(-d, d)
                y = float(mq.group(2)) + rng.uniform(-d, d)
                line = line[:mq.start()] + f"Q:[{x:.4f} {y:.4f}" + line[mq.end():]
                done.add(frame if blocker else 'agent')
            out.append(line)
        (path.parent / f"{path.stem}-j{k:02d}.g").write_text(''.join(out))
PY
ok=0 ran=0 bad=0
for rel in "${files[@]}"; do
  base=$out/worlds/${rel%.g}
  for f in "$base"-j*.g; do
    set +e
    line=$("$regrasp" plan "$f" --seed 1 --time-limit "${LIMIT:-60}" 2>&1)
    rc=$?
    set -e
    status=$(sed -n 's/^status: //p' <<<"$line" | head -1)
    t=$(sed -n 's/^time_s: \([0-9.]*\).*/\1/p' <<<"$line" | head -1)
    if [[ $rc -eq 2 ]]; then
      bad=$((bad + 1)); echo "$(basename "$f"): bad input ($(tail -1 <<<"$line"))"; continue
    fi
    ran=$((ran + 1))
    [[ $rc -eq 0 ]] && ok=$((ok + 1))
    echo "$(basename "$f"): exit $rc, ${status:-?}, ${t:-?} s"
  done
done
echo "variants: $ran planned, $ok solved and validated, $bad not loadable (movables starting in collision)"
