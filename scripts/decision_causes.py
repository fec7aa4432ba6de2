#!/usr/bin/env python3
"""Why the humans left their wait in each choice: the causes of their decisions, and when.

Usage: scripts/decision_causes.py TRIAL [TRIAL ...]
TRIAL: a `dyadsim trial --out TRIAL` folder (its events.csv). The folders may mix
conditions; each is counted under the condition and decision type of its choices.

For each condition x decision type, every human's transition out of `waiting` (handles
0 and 1: the humans, in HFOP and HRP alike) is counted by its cause (the decision table's
vocabulary, docs/humans.md), and for those that started at their own start time, the mean
time from the CHOICE start. Used in docs/robot_condition.md and docs/robot_condition_dominance.md ("session 32"). Standard
library only.
"""
import csv
import json
import sys
from collections import Counter, defaultdict

count = defaultdict(Counter)  # (condition, type) -> cause -> n
start = defaultdict(list)     # (condition, type) -> start times, s from the CHOICE start
for folder in sys.argv[1:]:
    condition = json.load(open(f"{folder}/trial.json"))["condition"]
    t0, kind = None, None
    for e in csv.DictReader(open(f"{folder}/events.csv")):
        if e["kind"] == "choice_start":
            t0, kind = float(e["time_s"]), e["decision_type"]
        elif e["kind"] == "mode" and e["handle"] in ("0", "1") and e["from"] == "waiting" and t0 is not None:
            count[(condition, kind)][e["cause"]] += 1
            if e["cause"] == "start time":
                start[(condition, kind)].append(float(e["time_s"]) - t0)

for key in sorted(count):
    s = start[key]
    when = f", own start at {sum(s) / len(s):.3f} s" if s else ""
    print(f"{key[0]} {key[1]}: {sum(count[key].values())} decisions{when}")
    for cause, n in count[key].most_common():
        print(f"    {n:4d}  {cause}")
