#!/usr/bin/env python3
"""Issue 10's sweep of random thin polygons (docs/ROBUSTNESS.md, "A sweep of thin polygons").

Writes COUNT star-shaped polygons (3..8 vertices, exact rationals) squashed to a thinness
10^-U(THIN_MIN, THIN_MAX), mapped by x (q, p) + y (-p, q) (a rotation times a scale), scaled
by 10^U(-SCALE, SCALE) and shifted, then runs `grasp optimize` (and, with --certificate,
`grasp certify` on what it wrote) for both metrics and prints the exit statuses counted.
A valid polygon must end in 0 (or 2 when the rounding of its vertices made it non-simple);
3 is an internal error (reported), anything else a crash.

usage: tools/sweep-thin.py GRASP SEED COUNT THIN_MIN THIN_MAX SCALE [--certificate]
"""
import math
import os
import random
import subprocess
import sys
import tempfile
from collections import Counter
from fractions import Fraction as F


def polygon(rng, thin_min, thin_max, scale_max):
    n = rng.randint(3, 8)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    pts = []
    for a in angles:
        r = rng.uniform(0.3, 1.0)
        pts.append((F(round(r * math.cos(a) * 1000), 1000), F(round(r * math.sin(a) * 1000), 1000)))
    thin = F(1, 10 ** rng.randint(thin_min, thin_max))
    p, q = rng.randint(-5, 5), rng.randint(1, 5)
    scale = F(10) ** rng.randint(-scale_max, scale_max)
    shift = F(rng.randint(-10, 10)) * F(10) ** rng.randint(-5, 50) * scale
    out = []
    for x, y in pts:
        y = y * thin
        out.append(((x * q - y * p) * scale + shift, (x * p + y * q) * scale - shift))
    return out if len(set(out)) == len(out) else None


def main():
    if len(sys.argv) < 7:
        sys.exit(__doc__)
    grasp, seed, count, tmin, tmax, smax = sys.argv[1], *map(int, sys.argv[2:7])
    cert = "--certificate" in sys.argv[7:]
    rng = random.Random(seed)
    counts = {"w": Counter(), "f": Counter()}
    with tempfile.TemporaryDirectory() as d:
        for t in range(count):
            pts = polygon(rng, tmin, tmax, smax)
            if pts is None:
                continue
            path = os.path.join(d, f"p{t}.txt")
            with open(path, "w") as f:
                f.writelines(f"{x.numerator}/{x.denominator} {y.numerator}/{y.denominator}\n" for x, y in pts)
            for m in "wf":
                args = [grasp, "optimize", path, "--metric", m]
                c = os.path.join(d, "c.jsonl")
                if cert:
                    args += ["--certificate", c]
                rc = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600).returncode
                if rc == 0 and cert:
                    rc = 9 if subprocess.run([grasp, "certify", c], stdout=subprocess.DEVNULL,
                                             stderr=subprocess.DEVNULL).returncode else 0
                counts[m][rc] += 1
    for m in "wf":
        print(f"metric {m}: " + ", ".join(f"exit {k}: {v}" for k, v in sorted(counts[m].items())))


if __name__ == "__main__":
    main()
