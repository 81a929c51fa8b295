#!/usr/bin/env python3
"""Ablation table from `regrasp bench` results: one row per method (option set, e.g. rmp+no-premap),
one column per column key, each cell `successes/runs, median s` (a success = solved and validated;
median over the successful runs of `--time`: time_s, the total including the map, by default, or
refine_time_s, the refinement alone, which a shared grasp cache does not bias). Columns: `--by suite`
(default), `group` (Table I rows) or `family` (groups of the paper suite folded: the six scenes, the
maze sets).

Usage: scripts/ablation-table.py [--by suite|group|family] [--time time_s|refine_time_s] RESULTS.csv...
"""
import argparse
import csv
import statistics
import sys
from collections import OrderedDict

NAMED = {"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"}


def column(row, by):
    if by == "suite":
        return row["suite"]
    if by == "family" and row["suite"] in ("scenes", "maze"):
        return "six scenes" if row["group"] in NAMED else "maze sets r1-r4"
    return row["group"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--by", choices=["suite", "group", "family"], default="suite")
    ap.add_argument("--time", choices=["time_s", "refine_time_s"], default="time_s")
    ap.add_argument("csv", nargs="+")
    a = ap.parse_args()
    cells = OrderedDict()  # method -> column -> [runs, times of successes]
    columns = []
    for path in a.csv:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                col = column(r, a.by)
                if col not in columns:
                    columns.append(col)
                cell = cells.setdefault(r["method"], {}).setdefault(col, [0, []])
                cell[0] += 1
                if r["solved"] == "true" and r["validated"] == "true":
                    cell[1].append(float(r[a.time]))
    if not cells:
        sys.exit("no runs in " + ", ".join(a.csv))
    print("| method | " + " | ".join(columns) + " | all |")
    print("|---" * (len(columns) + 2) + "|")
    for method, by_col in cells.items():
        out, runs, times = [], 0, []
        for col in columns:
            n, t = by_col.get(col, [0, []])
            runs += n
            times += t
            out.append(f"{len(t)}/{n}, {statistics.median(t):.2f} s" if t else (f"0/{n}" if n else "-"))
        total = f"{len(times)}/{runs}, {statistics.median(times):.2f} s" if times else f"0/{runs}"
        print(f"| {method} | " + " | ".join(out) + f" | {total} |")


if __name__ == "__main__":
    main()
