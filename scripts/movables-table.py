#!/usr/bin/env python3
"""Per-family table of a movables bench (regrasp bench --suite movables-dev|movables-test): feasible
problems solved and validated, plans on infeasible ones, median time, movables moved, moved twice;
then the time against the movables moved and against the movables in the room.

Usage: scripts/movables-table.py BENCH_OUT SCENE_DIR [PICTURE.svg]   (SCENE_DIR holds the MANIFEST)
PICTURE.svg: the time of every solved feasible problem against the movables it moved and against the
movables in its room (two panels, plain SVG; unsolved feasible problems drawn as red crosses at the limit)."""
import csv, json, os, statistics, sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchplot import bucket_table, panels_svg  # noqa: E402

out, scenes = sys.argv[1], sys.argv[2]
label, count = {}, {}
for line in open(os.path.join(scenes, "MANIFEST")):
    if line.startswith("#") or not line.strip():
        continue
    f = line.split()
    label[f[0]], count[f[0]] = f[2], int(f[3])

def moves(plan_json):
    """Carries per movable (consecutive transfer phases of one object are one carry), target excluded."""
    try:
        d = json.load(open(plan_json))
    except (OSError, ValueError):
        return None
    carries, last = defaultdict(int), None
    for ph in d.get("phases", []):
        obj = ph.get("object") or "target"
        if ph.get("kind") == "transfer":
            if obj != last:
                carries[obj] += 1
            last = obj
    carries.pop("target", None)
    return carries

rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
fam = defaultdict(lambda: dict(n=0, ok=0, inf=0, plans=0, times=[], twice=0))
by_moved, by_room = defaultdict(list), defaultdict(list)
points, misses = [], []  # (moved, in room, time) of the solved; (in room,) of the unsolved feasible
for r in rows:
    name, f = r["scene"], r["group"].replace("-infeasible", "")
    ok = r["solved"] == "true" and r["validated"] == "true"
    e = fam[f]
    if label[name] == "infeasible":
        e["inf"] += 1
        e["plans"] += r["solved"] == "true"
        continue
    e["n"] += 1
    if not ok:
        misses.append(count[name])
        continue
    e["ok"] += 1
    t = float(r["time_s"])
    e["times"].append(t)
    c = moves(os.path.join(out, "runs", r["suite"], name, f"{r['method']}_s{r['seed']}.json")) or {}
    e["twice"] += any(v > 1 for v in c.values())
    by_moved[min(len(c), 10)].append(t)
    by_room[(count[name] - 1) // 5 * 5 + 1].append(t)
    points.append((len(c), count[name], t))

print("| family | feasible solved and validated | infeasible: plans returned | median time of the solved (s) | solved with a movable moved twice |")
print("|---|---|---|---|---|")
tot = dict(n=0, ok=0, inf=0, plans=0, times=[], twice=0)
for f in sorted(fam):
    e = fam[f]
    for k in tot:
        tot[k] += e[k]
    med = f"{statistics.median(e['times']):.2f}" if e["times"] else "-"
    print(f"| {f} | {e['ok']}/{e['n']} | {e['plans']}/{e['inf']} | {med} | {e['twice']}/{e['ok']} |")
med = f"{statistics.median(tot['times']):.2f}" if tot["times"] else "-"
print(f"| **all** | **{tot['ok']}/{tot['n']}** | **{tot['plans']}/{tot['inf']}** | {med} | {tot['twice']}/{tot['ok']} |")
print()
bucket_table("movables moved", by_moved, lambda k: k if k < 10 else "10+")
print()
bucket_table("movables in the room", by_room, lambda k: f"{k}-{k + 4}")

if len(sys.argv) > 3:
    panels_svg(sys.argv[3], [
        dict(title="time against movables moved", points=[(p[0], p[2]) for p in points]),
        dict(title="time against movables in the room", points=[(p[1], p[2]) for p in points], crosses=misses)])
