"""Polygon.optimize equals `grasp optimize --json` on every datasets/shapes polygon."""
from fractions import Fraction

import pytest

import grasp
from conftest import SHAPES, cli_json, drop_timings


@pytest.mark.parametrize("metric", ["w", "f"])
def test_issue9_optimize_equals_cli_on_every_shape(metric):
    assert len(SHAPES) >= 20
    for path in SHAPES:
        r = grasp.Polygon.read(path).optimize(metric=metric, threads=1)
        j = cli_json("optimize", path, "--metric", metric, "--json", "--threads", "1", "--quiet")
        assert drop_timings(r.to_dict()) == drop_timings(j), path
        # The attributes carry the same numbers with Python types.
        assert r.found == j["found"] and r.quality == j["quality"]
        assert [(f["edge"], Fraction(f["s"])) for f in j["fingers"]] == r.fingers
        assert all(type(s) is Fraction for _, s in r.fingers)
        lo, hi = r.quality_enclosure
        assert type(lo) is float and lo <= r.quality <= hi
        if j["quality_exact"] is not None:
            exact = r.quality_exact
            assert type(exact) is Fraction
            assert exact == Fraction(j["quality_exact"]["squared" if metric == "w" else "value"])
            # The enclosure contains the exact value (M_w: its square root).
            assert Fraction(lo) ** (2 if metric == "w" else 1) <= exact <= Fraction(hi) ** (2 if metric == "w" else 1)
        else:
            assert r.quality_exact is None


def test_issue9_optimize_methods_and_evaluation():
    P = grasp.Polygon.read([p for p in SHAPES if p.endswith("triangle_345.txt")][0])
    g = P.optimize(metric="w", method="global", threads=1)
    d = P.optimize(metric="w", method="discrete", resolution=20, threads=1)
    assert d.quality <= g.quality * (1 + 1e-12)  # the discretization never beats the optimum
    e = g.evaluation
    assert e.force_closure and e.mw_squared_exact == g.quality_exact
    assert P.eval(g.fingers).to_dict() == e.to_dict()


def test_issue9_threads_do_not_change_results():
    P = grasp.Polygon.read([p for p in SHAPES if p.endswith("octagon_345.txt")][0])
    a = drop_timings(P.optimize(metric="f", threads=1).to_dict())
    b = drop_timings(P.optimize(metric="f", threads=2).to_dict())
    assert a == b
