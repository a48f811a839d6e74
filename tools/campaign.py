#!/usr/bin/env python3
"""A campaign of random polygons (docs/ROBUSTNESS.md, eleventh session).

For each polygon of `grasp generate` (both direction kinds, the given seeds):
  - M_w and M_f with certificates on 1 and 2 threads: results (but `seconds`) and
    certificate bytes must be identical;
  - `grasp certify` of both must say CERTIFIED;
  - M_w `--method paper` must not beat global (by more than 1e-9 relative);
  - M_f `--method complex` must agree with global: the same exact polynomial on
    rational-normal polygons, within 1e-9 relative otherwise (up to --complex-max vertices).
Every disagreement is one line on stdout; the exit status is 1 if there was any.

  tools/campaign.py --grasp build/grasp --seeds 1 60 --outdir /tmp/campaign
"""
import argparse
import glob
import json
import os
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasp", default="build/grasp")
    ap.add_argument("--seeds", type=int, nargs=2, default=[1, 60], metavar=("FIRST", "END"))
    ap.add_argument("--outdir", default="/tmp/grasp_campaign")
    ap.add_argument("--count", type=int, default=6, help="polygons per seed and direction kind")
    ap.add_argument("--complex-max", type=int, default=14, help="most vertices for --method complex")
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    bad = 0

    def run(*args):
        try:
            p = subprocess.run([a.grasp, *args], capture_output=True, text=True, timeout=a.timeout)
            return p.returncode, p.stdout, p.stderr.strip()[:200]
        except subprocess.TimeoutExpired:
            return "timeout", "", ""

    def report(msg):
        nonlocal bad
        bad += 1
        print(msg, flush=True)

    for seed in range(*a.seeds):
        for kind in ("--general", "--pythagorean"):
            d = os.path.join(a.outdir, f"seed{seed}{kind[2]}")
            run("generate", "--outdir", d, "--count", str(a.count), "--seed", str(seed), kind,
                "--min-vertices", "4", "--max-vertices", "28", "--lines", "150", "-q")
            for f in sorted(glob.glob(os.path.join(d, "poly_*.txt"))):
                n = sum(1 for l in open(f) if l.strip() and not l.startswith("#"))
                best = {}
                for m in ("w", "f"):
                    outs = []
                    for t in ("1", "2"):
                        cert = f"{f}.{m}{t}.cert"
                        rc, so, se = run("optimize", f, "--metric", m, "--json", "--quiet", "--threads", t,
                                         "--certificate", cert)
                        if rc != 0:
                            report(f"{f} {m} threads {t}: optimize exit {rc}: {se}")
                            break
                        r = json.loads(so)
                        r.pop("seconds", None)
                        outs.append((r, open(cert, "rb").read()))
                    if len(outs) < 2:
                        continue
                    if outs[0][0] != outs[1][0] or outs[0][1] != outs[1][1]:
                        report(f"{f} {m}: 1 and 2 threads differ")
                    rc, so, se = run("certify", f"{f}.{m}1.cert")
                    if rc != 0 or not so.startswith("CERTIFIED"):
                        report(f"{f} {m}: certify exit {rc}: {so[:200]}")
                    best[m] = outs[0][0]
                if "w" in best:
                    rc, so, se = run("optimize", f, "--metric", "w", "--method", "paper", "--json", "--quiet")
                    if rc != 0:
                        report(f"{f} w paper: exit {rc}: {se}")
                    elif json.loads(so)["quality"] > best["w"]["quality"] * (1 + 1e-9):
                        report(f"{f} w: paper {json.loads(so)['quality']} > global {best['w']['quality']}")
                if "f" in best and n <= a.complex_max:
                    rc, so, se = run("optimize", f, "--metric", "f", "--method", "complex", "--json", "--quiet")
                    if rc != 0:
                        report(f"{f} f complex: exit {rc}: {se}")
                    else:
                        c, g = json.loads(so), best["f"]
                        pc = c.get("quality_algebraic", {}).get("polynomial")
                        pg = g.get("quality_algebraic", {}).get("polynomial")
                        if (pc or pg) and pc != pg or abs(c["quality"] - g["quality"]) > 1e-9 * g["quality"]:
                            report(f"{f} f: complex {c['quality']} against global {g['quality']}")
    print(f"campaign: {bad} disagreement(s)", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
