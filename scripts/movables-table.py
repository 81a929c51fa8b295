#!/usr/bin/env python3
"""Per-family table of a movables bench (regrasp bench --suite movables-dev|movables-test): feasible
problems solved and validated, plans on infeasible ones, median time, movables moved, moved twice;
then the time against the movables moved and against the movables in the room.

Usage: scripts/movables-table.py BENCH_OUT SCENE_DIR [PICTURE.svg]   (SCENE_DIR holds the MANIFEST)
PICTURE.svg: the time of every solved feasible problem against the movables it moved and against the
movables in its room (two panels, plain SVG; unsolved feasible problems drawn as red crosses at the limit)."""
import csv, json, os, statistics, sys
from collections import defaultdict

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
print("| movables moved | solved | median time (s) | max time (s) |")
print("|---|---|---|---|")
for k in sorted(by_moved):
    v = by_moved[k]
    print(f"| {k if k < 10 else '10+'} | {len(v)} | {statistics.median(v):.2f} | {max(v):.2f} |")
print()
print("| movables in the room | solved | median time (s) | max time (s) |")
print("|---|---|---|---|")
for k in sorted(by_room):
    v = by_room[k]
    print(f"| {k}-{k + 4} | {len(v)} | {statistics.median(v):.2f} | {max(v):.2f} |")


def svg(path, points, misses, limit=60.0):
    """Two scatter panels (time against movables moved, against movables in the room), plain SVG."""
    W, H, L, B, T = 380, 300, 52, 42, 24  # panel size, left and bottom margins, top margin (px)
    tmax = max([limit] + [p[2] for p in points])
    parts = []
    def panel(x0, title, xs, xmax, crosses):
        sx = lambda v: x0 + L + (W - L - 12) * v / max(xmax, 1)
        sy = lambda t: T + (H - T - B) * (1.0 - t / tmax)
        parts.append(f'<text x="{x0 + W / 2}" y="16" text-anchor="middle" font-size="13">{title}</text>')
        parts.append(f'<line x1="{x0 + L}" y1="{sy(0)}" x2="{x0 + W - 12}" y2="{sy(0)}" stroke="black"/>')
        parts.append(f'<line x1="{x0 + L}" y1="{sy(0)}" x2="{x0 + L}" y2="{T}" stroke="black"/>')
        for t in range(0, int(tmax) + 1, 10):
            parts.append(f'<text x="{x0 + L - 6}" y="{sy(t) + 4}" text-anchor="end" font-size="11">{t}</text>')
            parts.append(f'<line x1="{x0 + L}" y1="{sy(t)}" x2="{x0 + W - 12}" y2="{sy(t)}" stroke="#ddd"/>')
        step = 1 if xmax <= 10 else 5
        for v in range(0, xmax + 1, step):
            parts.append(f'<text x="{sx(v)}" y="{sy(0) + 16}" text-anchor="middle" font-size="11">{v}</text>')
        parts.append(f'<text x="{x0 + 14}" y="{(T + H - B) / 2}" font-size="11" transform="rotate(-90 {x0 + 14} {(T + H - B) / 2})" text-anchor="middle">time (s)</text>')
        for x, t in xs:
            parts.append(f'<circle cx="{sx(x):.1f}" cy="{sy(t):.1f}" r="3" fill="#1f5fbf" fill-opacity="0.55"/>')
        for x in crosses:
            cx, cy = sx(x), sy(limit)
            parts.append(f'<path d="M{cx - 4},{cy - 4}L{cx + 4},{cy + 4}M{cx - 4},{cy + 4}L{cx + 4},{cy - 4}" stroke="#c0392b" stroke-width="2"/>')
    moved_max = max([p[0] for p in points] + [1])
    room_max = max([p[1] for p in points] + misses + [1])
    panel(0, "time against movables moved", [(p[0], p[2]) for p in points], moved_max, [])
    panel(W, "time against movables in the room", [(p[1], p[2]) for p in points], room_max, misses)
    with open(path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W}" height="{H}" font-family="sans-serif">'
                f'<rect width="100%" height="100%" fill="white"/>' + "".join(parts) + "</svg>\n")

if len(sys.argv) > 3:
    svg(sys.argv[3], points, misses)
