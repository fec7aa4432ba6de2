#!/usr/bin/env python3
"""Largest difference, column by column, between two samples.csv files of one trial.

Usage: scripts/compare_samples.py A/samples.csv B/samples.csv [COLUMN ...]

Compares the rows that both files have, by row (the same 1 kHz ticks). Without columns
it compares every numeric column they share. Prints, for each column, the largest
absolute difference, the time at which it occurs and the column's largest magnitude in
A; then how many rows each file has. Python standard library only.
"""
import csv
import itertools
import sys


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1], newline="") as fa, open(argv[2], newline="") as fb:
        ra, rb = csv.DictReader(fa), csv.DictReader(fb)
        shared = [c for c in ra.fieldnames if c in rb.fieldnames and c not in ("tick", "time_s")]
        cols = argv[3:] or shared
        for c in cols:
            if c not in shared:
                print(f"compare_samples: column {c!r} is not in both files", file=sys.stderr)
                return 2
        worst = {c: (0.0, None) for c in cols}
        scale = {c: 0.0 for c in cols}
        numeric = set(cols)
        na = nb = 0
        for a, b in itertools.zip_longest(ra, rb):
            na += a is not None
            nb += b is not None
            if a is None or b is None:
                continue
            for c in list(numeric):
                try:
                    x, y = float(a[c]), float(b[c])
                except ValueError:
                    numeric.discard(c)
                    continue
                d = abs(x - y)
                if d > worst[c][0]:
                    worst[c] = (d, a["time_s"])
                scale[c] = max(scale[c], abs(x))
    print("column,max_abs_difference,at_time_s,max_abs_in_A")
    for c in cols:
        if c in numeric:
            d, t = worst[c]
            print(f"{c},{d:.6g},{t if t is not None else '-'},{scale[c]:.6g}")
    print(f"rows: A {na}, B {nb}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
