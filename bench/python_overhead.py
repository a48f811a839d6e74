#!/usr/bin/env python3
"""Python overhead over the CLI for `optimize` on a 30-gon (issue 9 target: <= 10%).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--grasp build/grasp] [--reps 7]

Times, per metric, the whole CLI process `grasp optimize POLY --json --threads 1 --quiet`
(start, read, optimize, JSON out) against `Polygon.read(POLY).optimize(threads=1).to_dict()`
in an already running interpreter; prints the medians and the overhead. A benchmark, not a
test (not in ctest). The 30-gon is a fixed star-shaped polygon with rational vertices.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

import grasp


def star30():
    pts = []
    for i in range(30):
        a = 2 * math.pi * (i + 0.3 * math.sin(7 * i)) / 30
        r = Fraction(500 + (i * 337) % 500, 1000)
        pts.append((r * Fraction(round(math.cos(a) * 10**6), 10**6), r * Fraction(round(math.sin(a) * 10**6), 10**6)))
    return pts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grasp", default=os.path.join(os.path.dirname(__file__), "..", "build", "grasp"))
    ap.add_argument("--reps", type=int, default=7)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "star30.txt")
        with open(path, "w") as f:
            for x, y in star30():
                f.write(f"{x} {y}\n")
        P = grasp.Polygon.read(path)
        assert len(P) == 30
        print(f"30-gon, {a.reps} repetitions each, medians (wall clock)")
        for metric in ("w", "f"):
            cli, inner, py = [], [], []
            for _ in range(a.reps):
                t = time.perf_counter()
                out = subprocess.run([a.grasp, "optimize", path, "--metric", metric, "--json", "--threads", "1",
                                      "--quiet"], check=True, capture_output=True, text=True).stdout
                cli.append(time.perf_counter() - t)
                inner.append(json.loads(out)["seconds"])  # the CLI's own optimize() time
                t = time.perf_counter()
                grasp.Polygon.read(path).optimize(metric=metric, threads=1).to_dict()
                py.append(time.perf_counter() - t)
            c, i, p = statistics.median(cli), statistics.median(inner), statistics.median(py)
            print(f"M_{metric}: CLI process {c * 1e3:8.1f} ms (optimize() inside: {i * 1e3:8.1f} ms)   "
                  f"Python read+optimize+to_dict {p * 1e3:8.1f} ms   overhead vs process {100 * (p / c - 1):+6.1f}%, "
                  f"vs optimize() alone {100 * (p / i - 1):+6.1f}%")


if __name__ == "__main__":
    sys.exit(main())
