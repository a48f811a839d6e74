"""Ctrl-C interrupts a long optimize with KeyboardInterrupt (the GIL is released and
the arc search polls a cancellation flag)."""
import os
import signal
import subprocess
import sys
import time

CHILD = r"""
import math, sys, time
from fractions import Fraction
import grasp
n = 400  # a star polygon: a long M_f global search
pts = []
for k in range(2 * n):
    r = 1000 if k % 2 == 0 else 600
    a = math.pi * k / n
    pts.append((Fraction(round(r * math.cos(a) * 1000), 1000), Fraction(round(r * math.sin(a) * 1000), 1000)))
P = grasp.Polygon(pts)
print("ready", flush=True)
t = time.monotonic()
try:
    P.optimize(metric="f", threads=1)
    print("finished", time.monotonic() - t, flush=True)
except KeyboardInterrupt:
    print("interrupted", time.monotonic() - t, flush=True)
# The module stays usable after an interrupt.
sq = grasp.Polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
print("after", sq.optimize(metric="w", threads=1).quality_exact, flush=True)
"""


def test_issue9_sigint_interrupts_optimize():
    p = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=os.environ.copy())
    try:
        assert p.stdout.readline().strip() == "ready"
        time.sleep(1.0)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        latency = time.monotonic() - sent
    finally:
        if p.poll() is None:
            p.kill()
    assert out.startswith("interrupted"), (out, err)
    lines = out.splitlines()
    # The unit square's M_w optimum has M_w^2 = 3/14 (README's example grasp): the module
    # still computes correctly after a cancelled run.
    assert len(lines) == 2 and lines[1] == "after 3/14", out
    assert p.returncode == 0 and latency < 10, (latency, err)
