#!/usr/bin/env python3
"""The tables of a release run (scripts/release.sh OUT), in Markdown on stdout: the commit, the machine and
each part's command and wall time from OUT/RELEASE.json, then per part present in OUT:

  paper        the bench's Table I and Table II (OUT/paper/table1.md, table2.md), and the medians
  strict       the bench's Table I of the paper suite under the strict replay
  ablation     scripts/ablation-table.py over the paper suite (by family) and the generality dev set
  generality   per family and method: solved and validated, median time; then RMP by label (proven by
               the reference search / map-only) and on the problems whose map has no path (min_regrasps -1)
  movables     scripts/movables-table.py (time picture OUT/movables/time.svg)
  orientation  scripts/orientation-table.py (time picture OUT/orientation/time.svg) and the 2-DoF twins
  puzzles      per puzzle under the comfort and the contact clearance: solved and validated, other outcomes
  baselines    per family of the generality and the movables test set: RND and RNDh on their sample (every
               4th problem) with RMP on the same problems beside them

Usage: scripts/release-tables.py OUT [--root PROJECT_DIR]"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def ok(r):
    return r["solved"] == "true" and r["validated"] == "true"


def good_times(rs):
    """The times (s) of the runs solved and validated."""
    return [float(r["time_s"]) for r in rs if ok(r)]


def header(first, columns):
    """A Markdown table's header row and rule: `first`, then one column each."""
    return f"| {first} | " + " | ".join(columns) + " |\n|---|" + "---|" * len(columns) + "\n"


def cell(rs):
    good = good_times(rs)
    med = f", {statistics.median(good):.2f} s" if good else ""
    return f"{len(good)}/{len(rs)} ({100.0 * len(good) / len(rs):.1f} %{med})" if rs else "-"


def script(name, *args):
    res = subprocess.run([sys.executable, os.path.join(HERE, name), *args], capture_output=True, text=True)
    if res.returncode != 0:
        return f"({name} failed: {res.stderr.strip()})\n"
    return res.stdout


def include(path):
    return open(path).read() if os.path.exists(path) else f"({path} missing: the part has not finished)\n"


def manifest(path):
    """name -> (min_regrasps, label) of a generality MANIFEST (label empty in an unlabelled one)."""
    out, labelled = {}, False
    for line in open(path):
        if line.startswith("# name"):
            labelled = " label " in line
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        out[f[0]] = (int(f[2]), f[4] if labelled else "")
    return out


def generality(out, root):
    rs = rows(os.path.join(out, "generality", "results.csv"))
    man = manifest(os.path.join(root, "scenes", "generality", "test2", "MANIFEST"))
    methods = list(dict.fromkeys(r["method"] for r in rs))
    fams = list(dict.fromkeys(r["group"] for r in rs))
    s = header("family", methods)
    for fam in fams + ["**all**"]:
        sel = [r for r in rs if fam == "**all**" or r["group"] == fam]
        s += f"| {fam} | " + " | ".join(cell([r for r in sel if r["method"] == m]) for m in methods) + " |\n"
    rmp = [r for r in rs if r["method"] == methods[0]]
    s += f"\n{methods[0]} by who labelled the problem (the reference search proves a way; map-only: the reference is\n"
    s += "undecided and the map has a path) and on the problems the map calls infeasible (min_regrasps -1):\n\n"
    s += "| problems | " + methods[0] + " |\n|---|---|\n"
    for name, pick in (("proven by the reference", lambda k: man[k][1] == "reference"),
                       ("map-only", lambda k: man[k][1] == "map-only"),
                       ("map: no path, reference: a way", lambda k: man[k][0] < 0 and man[k][1] == "reference")):
        s += f"| {name} | {cell([r for r in rmp if r['scene'] in man and pick(r['scene'])])} |\n"
    return s


def baselines(out, part):
    """RND and RNDh on their sample of a test set (OUT/PART-baselines) beside RMP on the same problems
    (OUT/PART); groups ending in -infeasible count plans returned (there must be none)."""
    base = rows(os.path.join(out, part + "-baselines", "results.csv"))
    sample = {r["scene"] for r in base}
    rmp = [r for r in rows(os.path.join(out, part, "results.csv"))
           if r["scene"] in sample] if os.path.exists(os.path.join(out, part, "results.csv")) else []
    rs = rmp + base
    methods = list(dict.fromkeys(r["method"] for r in rs))
    groups = list(dict.fromkeys(r["group"] for r in rs))
    s = header("family", methods)
    def entry(sel, group):
        if group.endswith("-infeasible"):
            return f"{sum(r['solved'] == 'true' for r in sel)}/{len(sel)} plans returned" if sel else "-"
        return cell(sel)
    for g in groups:
        s += f"| {g} | " + " | ".join(entry([r for r in rs if r["group"] == g and r["method"] == m], g)
                                      for m in methods) + " |\n"
    feas = [r for r in rs if not r["group"].endswith("-infeasible")]
    s += "| **all feasible** | " + " | ".join(cell([r for r in feas if r["method"] == m]) for m in methods) + " |\n"
    return s


def paper_medians(out):
    """Median time (s) of the successful runs per scene (the maze sets per set) and method, with the
    successes where not every run succeeded; RMP's include its map."""
    rs = rows(os.path.join(out, "paper", "results.csv"))
    methods = list(dict.fromkeys(r["method"] for r in rs))
    groups = list(dict.fromkeys(r["group"] for r in rs))
    rset = lambda g: len(g) == 2 and g[0] == "r" and g[1].isdigit()
    groups = [g for g in groups if not rset(g)] + sorted(g for g in groups if rset(g))  # scenes, then r1-r4
    s = header("scene", methods)
    for g in groups:
        cells = []
        for m in methods:
            sel = [r for r in rs if r["group"] == g and r["method"] == m]
            good = good_times(sel)
            med = f"{statistics.median(good):.2f}" if good else "-"
            cells.append(med if len(good) == len(sel) else f"{med} ({len(good)}/{len(sel)})")
        s += f"| {g} | " + " | ".join(cells) + " |\n"
    return s


def puzzles(out):
    """One row per public puzzle: under each clearance that ran, the runs solved and validated (of the
    seeds) with their median time, and the other outcomes by status."""
    parts = [p for p in ("puzzles", "puzzles-contact") if os.path.exists(os.path.join(out, p, "results.csv"))]
    data = {p: rows(os.path.join(out, p, "results.csv")) for p in parts}
    scenes = list(dict.fromkeys(r["scene"] for p in parts for r in data[p]))
    names = {"puzzles": "comfort", "puzzles-contact": "contact"}
    s = "| puzzle | " + " | ".join(f"{names[p]}: solved and validated | {names[p]}: other outcomes" for p in parts)
    s += " |\n|---|" + "---|---|" * len(parts) + "\n"
    totals = {p: [0, 0] for p in parts}
    for sc in scenes:
        s += f"| {sc} |"
        for p in parts:
            sel = [r for r in data[p] if r["scene"] == sc]
            good = good_times(sel)
            totals[p][0] += len(good)
            totals[p][1] += len(sel)
            other = defaultdict(int)
            for r in sel:
                if not ok(r):
                    other[r["status"]] += 1
            med = f", {statistics.median(good):.2f} s" if good else ""
            s += f" {len(good)}/{len(sel)}{med} | {', '.join(f'{k} {v}' for k, v in sorted(other.items()))} |"
        s += "\n"
    s += "| **all** |" + "".join(f" **{totals[p][0]}/{totals[p][1]}** | |" for p in parts) + "\n"
    return s


def load_line(out):
    """Per part: how busy the machine was when its runs ended (results.csv load_avg, the 1-minute load
    average; the bench's own --jobs workers count in it)."""
    s = "| part | runs | load at run end: median | max | runs above 3.0 |\n|---|---|---|---|---|\n"
    any_part = False
    for d in sorted(os.listdir(out)):
        path = os.path.join(out, d, "results.csv")
        if not os.path.exists(path):
            continue
        loads = [float(r["load_avg"]) for r in rows(path) if r.get("load_avg")]
        if not loads:
            continue
        any_part = True
        s += (f"| {d} | {len(loads)} | {statistics.median(loads):.2f} | {max(loads):.2f} | "
              f"{sum(x > 3.0 for x in loads)} |\n")
    return s if any_part else ""


def twins(out):
    rs = rows(os.path.join(out, "orientation-2dof", "results.csv"))
    plans = sum(r["solved"] == "true" for r in rs)
    infeasible = sum(r["status"] == "infeasible" or r["exit_code"] == "1" and r["solved"] != "true" for r in rs)
    return f"2-DoF twins: {infeasible}/{len(rs)} reported unsolved (exit 1), {plans} plans returned.\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--root", default=os.path.dirname(HERE))
    a = ap.parse_args()
    out = a.out
    rel = json.load(open(os.path.join(out, "RELEASE.json")))
    print(f"# Release tables\n\nCommit {rel['commit']}; machine: {rel['machine']}; started {rel['started']}.\n")
    print("| part | command | wall (s) | sittings |\n|---|---|---|---|")
    for part, p in rel["parts"].items():
        print(f"| {part} | `{p['command']}` | {p['wall_s']} | {p['sittings']} |")
    print(f"\nTotal wall time: {sum(p['wall_s'] for p in rel['parts'].values())} s.\n")
    busy = load_line(out)
    if busy:
        print("How busy the machine was (2 workers of the bench itself make about 2):\n\n" + busy)
    have = lambda d: os.path.exists(os.path.join(out, d, "results.csv"))
    if have("paper"):
        print("## Paper suite: Table I\n\n" + include(os.path.join(out, "paper", "table1.md")))
        print("## Paper suite: Table II\n\n" + include(os.path.join(out, "paper", "table2.md")))
        print("Medians of the same runs (s, successful runs):\n\n" + paper_medians(out))
    if have("strict"):
        print("## Paper suite under the strict replay (RMP)\n\n" + include(os.path.join(out, "strict", "table1.md")))
    if have("ablation-paper"):
        print("## Ablation: each addition switched off alone, paper suite (RMP)\n")
        print(script("ablation-table.py", "--by", "family", "--time", "refine_time_s",
                     os.path.join(out, "ablation-paper", "results.csv")))
    if have("ablation-generality"):
        print("## Ablation: generality dev set (RMP)\n")
        print(script("ablation-table.py", "--by", "group", os.path.join(out, "ablation-generality", "results.csv")))
    if have("generality"):
        print("## Generality test set 2 (scenes/generality/test2)\n\n" + generality(out, a.root))
    if have("movables"):
        print("## Movables test set 2 (scenes/movables/test2)\n")
        print(script("movables-table.py", os.path.join(out, "movables"), os.path.join(a.root, "scenes", "movables", "test2"),
                     os.path.join(out, "movables", "time.svg")))
    if have("orientation"):
        print("## Orientation test set 3 (scenes/orientation/test3)\n")
        print(script("orientation-table.py", os.path.join(out, "orientation"),
                     os.path.join(a.root, "scenes", "orientation", "test3"), os.path.join(out, "orientation", "time.svg")))
        if have("orientation-2dof"):
            print(twins(out))
    if have("puzzles") or have("puzzles-contact"):
        print("## Public puzzles (10 seeds each), comfort and contact clearance\n\n" + puzzles(out))
    for part, title in (("generality", "generality test set 2"), ("movables", "movables test set 2")):
        if have(part + "-baselines"):
            print(f"## Baselines on the {title}: every 4th problem of each family, RMP on the same problems\n\n"
                  + baselines(out, part))


if __name__ == "__main__":
    main()
