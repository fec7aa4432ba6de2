"""Shared by the Python tests: the command line, the scenarios, and CSV reading.

ctest sets PYTHONPATH to build/python, DYADSIM_CLI to the dyadsim program and
DYADSIM_SOURCE_DIR to the repository (tests/CMakeLists.txt)."""
import csv
import math
import os
import struct
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("DYADSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("DYADSIM_CLI", str(SOURCE / "build" / "apps" / "dyadsim"))
SMOKE = SOURCE / "scenarios" / "smoke.yaml"


def cli(*args, check=True):
    """Runs the dyadsim command line; returns the CompletedProcess."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"dyadsim {' '.join(map(str, args))}: exit {r.returncode}\n{r.stderr}")
    return r


def read_csv(path):
    """{column: [cell text]} of a CSV file, in column order (Python's csv module: the
    files are RFC 4180, text with commas quoted)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [row[i] for row in body] for i, name in enumerate(header)}


def bits(x):
    """A double's 64 bits: equal bits are the same number, -0.0 and every NaN apart."""
    return struct.pack("<d", x)


def same_real(values, texts, na="nan"):
    """True if each value is the one its text reads back to, bit for bit (NaN: any NaN)."""
    if len(values) != len(texts):
        return False
    for v, t in zip(values, texts):
        v = float(v)
        if t == na:
            if not math.isnan(v):
                return False
        elif bits(v) != bits(float(t)):
            return False
    return True


@pytest.fixture(scope="session")
def dyadsim():
    import dyadsim as module
    return module
