#!/usr/bin/env python3
"""dyadsim trial --samples-format h5 holds samples.csv's columns and values: the same
names in the same order, every real bit for bit (NaN where the CSV has NA), every integer
(the dataset's `missing` where the CSV has NA), every text; a unit attribute per dataset;
stored as they are by default, shuffled and gzip-compressed with --samples-gzip. The rows
come in chunks of 4096 (scenarios/samples_writer.h), so the trial is longer than one.
Usage: samples_h5.py DYADSIM SCENARIO WORKDIR (needs h5py)."""
import csv
import math
import shutil
import struct
import subprocess
import sys
from pathlib import Path

try:
    import h5py
except ImportError:
    print("skipped: no h5py (scripts/install-deps installs python3-h5py)")
    sys.exit(77)

UNITS = {"tick": "", "time_s": "s", "h0_position_m": "m", "h0_velocity_m_s": "m/s", "h0_finger_force_N": "N",
         "h0_motor_torque_N_m": "N m", "segment": ""}


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def main(dyadsim, scenario, work):
    work = Path(work)
    shutil.rmtree(work, ignore_errors=True)
    runs = {"csv": ["--samples-format", "csv"], "h5": ["--samples-format", "h5"],
            "h5-gzip": ["--samples-format", "h5", "--samples-gzip", "1"]}
    for name, args in runs.items():
        subprocess.run([dyadsim, "trial", "--condition", "HRP", "--scenario", scenario, "--seed", "3", "--samples",
                        *args, "--out", str(work / name)],
                       check=True, capture_output=True)
    with open(work / "csv" / "samples.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    assert len(body) > 2 * 4096, len(body)
    assert not (work / "h5" / "samples.csv").exists() and not (work / "csv" / "samples.h5").exists()
    n = 0
    for name, compression in (("h5", None), ("h5-gzip", "gzip")):
        n += check(work / name / "samples.h5", header, body, compression)
    print(f"{n} passed, 0 failed")


def check(path, header, body, compression):
    n = 0
    with h5py.File(path, "r") as h5:
        assert text(h5.attrs["columns"]).split(",") == header
        assert list(h5) == sorted(header)  # a dataset per column, nothing else
        for i, name in enumerate(header):
            d = h5[name]
            assert d.compression == compression and d.shape == (len(body),), name
            if name in UNITS:
                assert text(d.attrs["unit"]) == UNITS[name], (name, d.attrs["unit"])
            values, cells = d[()], [r[i] for r in body]
            if d.dtype.kind == "f":
                for v, c in zip(values, cells):
                    assert (math.isnan(v) if c == "NA" else struct.pack("<d", v) == struct.pack("<d", float(c))), name
            elif d.dtype.kind == "i":
                missing = d.attrs.get("missing")
                assert [("NA" if missing is not None and v == missing else str(v)) for v in values] == cells, name
            else:
                assert [text(v) for v in values] == cells, name
            n += 1
    return n


if __name__ == "__main__":
    main(*sys.argv[1:4])
