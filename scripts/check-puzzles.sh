#!/usr/bin/env bash
# Loads every scene of a puzzle folder (its MANIFEST) with `regrasp info`, checks the agent radius
# its URDF gives (lgp_*: 0.15 m, the others 0.2 m), then plans each with RMP (seed 1, 60 s) and
# requires every plan solved and validated in the physics replay. Usage: scripts/check-puzzles.sh DIR
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:?usage: scripts/check-puzzles.sh DIR}
bin=${REGRASP:-build/regrasp}
n=0
while read -r name _; do
  [[ -z $name || $name == \#* ]] && continue
  want=0.200; [[ $name == lgp_* ]] && want=0.150
  info=$("$bin" info "$dir/$name.yaml")
  grep -q "disc r $want m" <<<"$info" || { echo "FAIL $name: agent radius is not $want m"; echo "$info"; exit 1; }
  n=$((n + 1))
done <"$dir/MANIFEST"
echo "$n puzzle scenes load, agent radii as their URDFs say"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$bin" bench --scenes "$dir" --methods rmp --runs 1 --time-limit 60 --jobs 2 --out "$out" >/dev/null
python3 - "$out/results.csv" "$n" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bad = [r["scene"] + ": " + r["status"] for r in rows if not (r["solved"] == "true" and r["validated"] == "true")]
print(f"{len(rows) - len(bad)} of {len(rows)} puzzles solved and validated by RMP (seed 1, 60 s)")
if bad or len(rows) != int(sys.argv[2]):
    sys.exit("FAIL: " + ", ".join(bad) if bad else f"FAIL: {len(rows)} runs, expected {sys.argv[2]}")
PY
