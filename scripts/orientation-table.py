#!/usr/bin/env python3
"""Per-family table of an orientation bench (regrasp bench --suite orientation-dev|orientation-test):
problems solved and validated, median time, then the time against the regrasps of the plan and against
how far the agent turned what it carried (the sum of |yaw change| over the transfers, in bins of the
turning seed's 5 degrees), as the issue asks ("median time against the number of regrasps and the yaw
bins").

Usage: scripts/orientation-table.py BENCH_OUT SCENE_DIR [PICTURE.svg]   (SCENE_DIR holds the MANIFEST)
PICTURE.svg: the time of every solved problem against its regrasps and against its turn (two panels,
plain SVG; unsolved problems drawn as red crosses at the time limit, at their MANIFEST min_regrasps in
the first panel and at 0 in the second)."""
import csv, json, math, os, statistics, sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchplot import bucket_table, panels_svg  # noqa: E402

BIN_DEG = 5.0  # the turning seed's yaw bin (planner/nlp/turning.h TurnSeedOptions::bins = 72)

out, scenes = sys.argv[1], sys.argv[2]
label, family = {}, {}
for line in open(os.path.join(scenes, "MANIFEST")):
    if line.startswith("#") or not line.strip():
        continue
    f = line.split()
    family[f[0]], label[f[0]] = f[1], f[2]


def turned_deg(plan_json):
    """Degrees the agent turned while carrying (sum over transfers of |yaw change| per step)."""
    try:
        d = json.load(open(plan_json))
    except (OSError, ValueError):
        return None
    total = 0.0
    for ph in d.get("phases", []):
        if ph.get("kind") != "transfer":
            continue
        path = ph.get("path", [])
        for a, b in zip(path, path[1:]):
            if len(a) > 3 and len(b) > 3:
                total += abs(b[3] - a[3])
    return math.degrees(total)


rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
fam = defaultdict(lambda: dict(n=0, ok=0, inf=0, plans=0, times=[]))
by_regrasps, by_bins = defaultdict(list), defaultdict(list)
pts_r, pts_t, miss_r = [], [], []
for r in rows:
    name = r["scene"]
    e = fam[family.get(name, r["group"])]
    ok = r["solved"] == "true" and r["validated"] == "true"
    if label.get(name) == "infeasible":
        e["inf"] += 1
        e["plans"] += r["solved"] == "true"
        continue
    e["n"] += 1
    if not ok:
        miss_r.append(max(0, int(r.get("min_regrasps") or 0)))
        continue
    e["ok"] += 1
    t, k = float(r["time_s"]), int(r["regrasps"])
    e["times"].append(t)
    deg = turned_deg(os.path.join(out, "runs", r["suite"], name, f"{r['method']}_s{r['seed']}.json")) or 0.0
    by_regrasps[min(k, 5)].append(t)
    bins = int(round(deg / BIN_DEG))
    by_bins[bins // 18 * 18].append(t)  # groups of 18 bins (90 degrees)
    pts_r.append((k, t))
    pts_t.append((deg, t))

print("| family | solved and validated | infeasible: plans returned | median time of the solved (s) |")
print("|---|---|---|---|")
tot = dict(n=0, ok=0, inf=0, plans=0, times=[])
for f in sorted(fam):
    e = fam[f]
    for k in tot:
        tot[k] += e[k]
    med = f"{statistics.median(e['times']):.2f}" if e["times"] else "-"
    print(f"| {f} | {e['ok']}/{e['n']} ({100.0 * e['ok'] / max(e['n'], 1):.1f} %) | {e['plans']}/{e['inf']} | {med} |")
med = f"{statistics.median(tot['times']):.2f}" if tot["times"] else "-"
print(f"| **all** | **{tot['ok']}/{tot['n']} ({100.0 * tot['ok'] / max(tot['n'], 1):.1f} %)** | **{tot['plans']}/{tot['inf']}** | {med} |")
print()
bucket_table("regrasps", by_regrasps, lambda k: k if k < 5 else "5+")
print()
bucket_table(f"turned while carrying ({BIN_DEG:g} degree bins)", by_bins,
             lambda k: f"{k}-{k + 17} ({k * BIN_DEG:g}-{(k + 18) * BIN_DEG:g} deg)")

if len(sys.argv) > 3:
    panels_svg(sys.argv[3], [
        dict(title="time against regrasps", points=pts_r, crosses=miss_r),
        dict(title="time against the turn while carrying (deg)", points=pts_t, crosses=[0] * (len(miss_r)))])
