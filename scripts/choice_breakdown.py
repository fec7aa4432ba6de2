#!/usr/bin/env python3
"""Breaks a run's choices.csv down by condition, decision type and who was informed.

Usage: scripts/choice_breakdown.py OUT/choices.csv [more choices.csv ...]

For each condition x decision type: n, mean performance, and for ONE the split by which
partner had the information (partner 0 is the human, partner 1 the other human or the
hidden robot); for OPPO, who won (whose side was taken). Also the mean start time of
leaders and followers and the 1C crossing -> completion time. Standard library only.
"""
import csv
import math
import sys
from collections import defaultdict


def num(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except ValueError:
        return None


def mean(xs):
    xs = [x for x in xs if x is not None]
    return (sum(xs) / len(xs), len(xs)) if xs else (float("nan"), 0)


rows = []
for path in sys.argv[1:]:
    with open(path, newline="") as f:
        rows += [r for r in csv.DictReader(f) if r["training"] == "0"]

groups = defaultdict(list)
for r in rows:
    cond, typ = r["condition"], r["decision_type"]
    groups[(cond, typ, "all")].append(r)
    if typ == "ONE":
        who = "partner 0 informed" if r["told_0"] != "0" else "partner 1 informed"
        groups[(cond, typ, who)].append(r)
    if typ == "OPPO" and r["chosen"] not in ("0", ""):
        who = "partner 0's side taken" if r["chosen"] == r["told_0"] else "partner 1's side taken"
        groups[(cond, typ, who)].append(r)

print("| condition | type | subset | n | performance | RMS (mm) | 1C time (s) | completion (s) |")
print("|---|---|---|---|---|---|---|---|")
for key in sorted(groups):
    g = groups[key]
    p, n = mean(num(r["performance"]) for r in g)
    c, _ = mean(num(r["first_crossing_time_s"]) for r in g)
    d, _ = mean(num(r["completion_time_s"]) for r in g)
    e, _ = mean(num(r["rms_m"]) for r in g)
    print(f"| {key[0]} | {key[1]} | {key[2]} | {n} | {p:.3f} | {1000 * e:.2f} | {c:.3f} | {d:.3f} |")

print()
print("| condition | leader start (s) | follower start (s) | partner 0 leads |")
print("|---|---|---|---|")
for cond in sorted({r["condition"] for r in rows if r["leader"] in ("0", "1")}):
    lead, foll, zero = [], [], []
    for r in rows:
        if r["condition"] != cond or r["leader"] not in ("0", "1"):
            continue
        l = int(r["leader"])
        lead.append(num(r[f"start_time_{l}_s"]))
        foll.append(num(r[f"start_time_{1 - l}_s"]))
        zero.append(1.0 if l == 0 else 0.0)
    print(f"| {cond} | {mean(lead)[0]:.3f} | {mean(foll)[0]:.3f} | {mean(zero)[0]:.1%} |")
