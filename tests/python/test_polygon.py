"""grasp.Polygon: every input form is read exactly; properties have grasp's number kinds."""
import math
from fractions import Fraction

import numpy as np
import pytest

import grasp
from conftest import SHAPES, cli, cli_json


def rect(w, h):
    return [(0, 0), (w, 0), (w, h), (0, h)]


def test_issue9_rectangle_hand_values():
    # 2 x 1 rectangle: area 2, centroid (1, 1/2), J = A (w^2 + h^2)/12 = 10/12, rho^2 = 5/12.
    P = grasp.Polygon(rect(2, 1))
    assert P.area == Fraction(2) and type(P.area) is Fraction
    assert P.centroid == (Fraction(1), Fraction(1, 2))
    assert P.polar_moment == Fraction(5, 6)
    assert P.rho2 == Fraction(5, 12)
    lo, hi = P.rho
    assert type(lo) is float and type(hi) is float
    assert Fraction(lo) ** 2 <= Fraction(5, 12) <= Fraction(hi) ** 2 and hi - lo < 1e-15
    assert P.rational_normal and not P.reversed and P.warnings == [] and len(P) == 4


def test_issue9_input_forms_are_exact():
    thirds = [("0", "0"), ("1", "0"), ("1", "1/3"), ("0", "1/3")]
    P = grasp.Polygon(thirds)
    assert P.exact_vertices[2] == (Fraction(1), Fraction(1, 3))
    assert P.area == Fraction(1, 3)
    Q = grasp.Polygon([(Fraction(0), Fraction(0)), (Fraction(1), 0), (1, Fraction(1, 3)), (0, Fraction(1, 3))])
    assert Q.exact_vertices == P.exact_vertices
    # Decimal strings are read exactly: "0.1" is 1/10, unlike the float 0.1.
    D = grasp.Polygon([("0", "0"), ("0.1", "0"), ("0.1", "0.1"), ("0", "0.1")])
    assert D.area == Fraction(1, 100)
    F = grasp.Polygon([(0.0, 0.0), (0.1, 0.0), (0.1, 0.1), (0.0, 0.1)])
    assert F.exact_vertices[1][0] == Fraction(0.1) != Fraction(1, 10)
    assert F.area == Fraction(0.1) ** 2


def test_issue9_numpy_arrays():
    a = np.array([[0.0, 0.0], [0.1, 0.0], [0.3, 0.7]], dtype=np.float64)
    P = grasp.Polygon(a)
    assert [tuple(map(Fraction, r)) for r in a.tolist()] == P.exact_vertices
    assert P.vertices.dtype == np.float64 and P.vertices.shape == (3, 2)
    assert np.array_equal(P.vertices, a)  # dyadic inputs come back exactly
    big = np.array([[0, 0], [2**62, 0], [0, 2**62 + 1]], dtype=np.int64)  # not representable as doubles
    B = grasp.Polygon(big)
    assert B.exact_vertices[2] == (0, Fraction(2**62 + 1))
    assert grasp.Polygon(np.array([[0, 0], [1, 0], [0, 1]], dtype=np.float32)).area == Fraction(1, 2)


def test_issue9_clockwise_is_reversed_with_a_warning():
    P = grasp.Polygon(list(reversed(rect(2, 1))))
    assert P.reversed and len(P.warnings) == 1 and P.area == 2


def test_issue9_properties_equal_cli_info(shapes):
    for path in shapes:
        P = grasp.Polygon.read(path)
        info = cli_json("info", path, "--json")
        assert [[str(x), str(y)] for x, y in P.exact_vertices] == info["vertices"], path
        assert P.input_index == info["input_index"] and P.warnings == info["warnings"], path
        assert P.area == Fraction(info["area"]), path
        assert P.rho2 == Fraction(info["rho2"]), path
        assert P.rational_normal == info["rational_normal"], path
        assert all(type(q) is Fraction for v in P.exact_vertices for q in v)


def test_issue9_eval_equals_cli():
    path = [p for p in SHAPES if p.endswith("square.txt")][0]
    P = grasp.Polygon.read(path)
    fingers = [(0, 1), (1, Fraction(0)), (2, "1"), "3:0"]
    e = P.eval(fingers)
    cli_e = cli_json("eval", path, "--finger", "0:1", "--finger", "1:0", "--finger", "2:1",
                     "--finger", "3:0", "--json")
    assert e.to_dict() == cli_e
    assert e.force_closure and e.sign_pattern in ("+", "-")
    # README's example: on the unit square these fingers have M_w^2 = 3/14 and M_f = 1/3.
    assert e.mw_squared_exact == Fraction(3, 14) and e.mf_exact == Fraction(1, 3)
    lo, hi = e.mw_enclosure
    assert Fraction(lo) ** 2 <= e.mw_squared_exact <= Fraction(hi) ** 2
    lo, hi = e.mf_enclosure
    assert Fraction(lo) <= e.mf_exact <= Fraction(hi)
    assert e.wrenches.shape == (4, 3) and all(type(d) is Fraction for d in e.det)
    assert e.fingers == [(0, 1), (1, 0), (2, 1), (3, 0)] and all(type(s) is Fraction for _, s in e.fingers)
    # Not force closure: the four edge midpoints' normals all pass through the centre.
    m = P.eval([(j, Fraction(1, 2)) for j in range(4)])
    assert not m.force_closure and m.mw_squared_exact is None and m.sign_pattern is None


def test_issue9_friction_gives_a_friction_evaluation():
    # Issue 12 (tests/python/test_friction.py): the four edge midpoints' normals all pass
    # through the centre, so no force closure at mu = 0 and force closure for every mu > 0.
    P = grasp.Polygon(rect(2, 1))
    e = P.eval(["0:1/2", "1:1/2", "2:1/2", "3:1/2"], friction=0.5)
    assert isinstance(e, grasp.FrictionEvaluation) and e.force_closure
    assert e.mu_star_exact == 0 and not e.mu_star_attained


def test_issue9_generate_equals_cli(tmp_path):
    out = tmp_path / "gen"
    cli("generate", "--outdir", out, "--count", 3, "--seed", 7, "--lines", 30, "--quiet")
    polys = grasp.generate(lines=30, count=3, seed=7, outdir=tmp_path / "py")
    assert len(polys) == 3
    for k, P in enumerate(polys):
        assert P.exact_vertices == grasp.Polygon.read(out / f"poly_{k:03d}.txt").exact_vertices
        assert (tmp_path / "py" / f"poly_{k:03d}.txt").read_text() == (out / f"poly_{k:03d}.txt").read_text()
        assert P.rational_normal


def test_issue9_mf_complex_equals_cli():
    path = [p for p in SHAPES if p.endswith("rectangle_2x1.txt")][0]
    P = grasp.Polygon.read(path)
    X = P.mf_complex([0, 1, 2, 3], "+")
    j = cli_json("mf-complex", path, "--edges", "0,1,2,3", "--pattern", "+", "--json")
    assert len(X.cells) == len(j["cells"])
    assert [list(c["labels"]) for c in X.cells] == [c["labels"] for c in j["cells"]]
    assert list(X.f_vector[:4]) == [j["skeleton"]["counts"][k] for k in "0123"]
    assert X.euler_characteristic == j["skeleton"]["euler_characteristic"]
    assert [[str(q) for q in c["interior_point"]] for c in X.cells] == [c["interior_point"] for c in j["cells"]]
    assert X.to_dict() == j
    lean = P.mf_complex([0, 1, 2, 3], "-", faces=False)
    assert lean.to_dict() == cli_json("mf-complex", path, "--edges", "0,1,2,3", "--pattern", "-", "--no-faces", "--json")

