#!/usr/bin/env python3
"""dyadsim trial --run DIR --trial ID regenerates the trials a reproduce or batch folder
analysed: for every choice of every trial its choices.csv names, the side recomputed from
the regenerated samples.csv is the `chosen` of choices.csv.

Usage: regenerate.py DYADSIM SCENARIO WORKDIR. Python standard library only."""
import csv
import shutil
import subprocess
import sys
from pathlib import Path

WINDOW_TICKS = 2000  # analysis.window, 2 s at 1 kHz (smoke.yaml keeps both defaults)


def run(*args, expect=0):
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if r.returncode != expect:
        sys.exit(f"FAIL: {' '.join(map(str, args))}: exit {r.returncode}, expected {expect}\n{r.stderr}")
    return r


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def side(x):
    return (x > 0) - (x < 0)


def check(dyadsim, run_dir, choices_csv, work, replication):
    """Regenerates every trial of choices_csv from run_dir; returns the choices checked."""
    choices = rows(choices_csv)
    trials = sorted({c["trial"] for c in choices})
    checked = 0
    for trial in trials:
        out = work / f"{run_dir.name}-{replication}-{trial}"
        run(dyadsim, "trial", "--run", run_dir, "--trial", trial, "--replication", replication, "--samples",
            "--out", out)
        samples = {int(s["tick"]): s for s in rows(out / "samples.csv")}
        starts = {int(e["choice"]): int(e["tick"]) for e in rows(out / "events.csv") if e["kind"] == "choice_start"}
        for c in (c for c in choices if c["trial"] == trial):
            # The window's last sample; the unit's cursor is its first handle's, whose
            # index is the unit's in every condition (docs/data.md, "Handles").
            last = samples[starts[int(c["choice"])] + WINDOW_TICKS]
            got = side(float(last[f"h{c['unit']}_cursor_m"]))
            if got != int(c["chosen"]):
                sys.exit(f"FAIL: {run_dir.name} replication {replication} {trial} choice {c['choice']} unit "
                         f"{c['unit']}: regenerated side {got}, choices.csv {c['chosen']}")
            checked += 1
    print(f"{run_dir.name} replication {replication}: {len(trials)} trials, {checked} choices, every side the same")
    return checked


def main(dyadsim, scenario, work):
    work = Path(work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    run(dyadsim, "reproduce", "--scenario", scenario, "-j", 2, "--out", work / "reproduce")
    n = check(dyadsim, work / "reproduce", work / "reproduce" / "choices.csv", work, 0)
    run(dyadsim, "batch", "--scenario", scenario, "-n", 2, "-j", 2, "--out", work / "batch")
    n += check(dyadsim, work / "batch", work / "batch" / "rep_0001" / "choices.csv", work, 1)
    # A trial that is not in the run, and a replication of a reproduce folder: usage errors.
    r = run(dyadsim, "trial", "--run", work / "reproduce", "--trial", "d99-t1-HFOP", "--out", work / "x", expect=2)
    assert "--trial d99-t1-HFOP" in r.stderr, r.stderr
    r = run(dyadsim, "trial", "--run", work / "reproduce", "--trial", "d00-t1-HFOP", "--replication", 1,
            "--out", work / "x", expect=2)
    assert "not a batch folder" in r.stderr, r.stderr
    print(f"{n} passed, 0 failed")


if __name__ == "__main__":
    main(*sys.argv[1:4])
