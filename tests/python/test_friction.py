"""Polygon.eval(fingers, friction=MU) (issue 9 x issue 12, MATH.md §9): a
FrictionEvaluation whose to_dict() equals `grasp eval --friction MU --json`, hand-derived
values on the unit square, and bad input raising the CLI's error codes."""
import math
import os
from fractions import Fraction

import numpy as np
import pytest

import grasp
from conftest import SOURCE_DIR, cli, cli_json, drop_timings

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


def shape(name):
    return os.path.join(SOURCE_DIR, "datasets", "shapes", name)


def frac(s):
    return None if s is None else Fraction(s)


def mu_text(mu):
    """The CLI argument for the exact value the module takes `mu` at."""
    q = Fraction(mu) if not isinstance(mu, str) else Fraction(mu)
    return f"{q.numerator}/{q.denominator}"


# (shape file, fingers, mu): convex and non-convex, rational-normal and not, 2..6 contacts,
# mu = 0, rational, decimal string and a float taken at its binary value.
CASES = [
    ("square.txt", ["0:1/2", "2:1/2"], "1/2"),
    ("square.txt", ["0:1/2", "2:1/2"], 0),
    ("square.txt", ["0:1/4", "2:1/2"], "0.3"),
    ("triangle_345.txt", ["0:1/3", "1:1/2", "2:2/3"], 0.1),
    ("l_shape.txt", ["0:1/2", "2:1/2", "3:1/3", "5:1/2"], "1/5"),
    ("u_shape.txt", ["1:1/2", "3:1/2"], "1"),
    ("octagon_345.txt", ["0:1/2", "2:1/3", "4:1/2", "6:2/3", "1:1/2", "5:1/2"], "1/4"),
    ("pentagon_general.txt", ["0:1/2", "2:1/2", "3:1/2"], "1/2"),
    ("star5.txt", ["0:1/2", "5:1/2"], Fraction(1, 3)),
    # mu* irrational (a cubic's root), with and without force closure at mu.
    ("triangle_345.txt", ["0:1/2", "1:1/2", "2:1/3"], "1/2"),
    ("l_shape.txt", ["0:1/3", "1:3/4", "2:1/3"], "1/2"),
    # Coincident contacts: mu* = inf; a pinwheel closing without friction: attained.
    ("square.txt", ["0:1/2", "0:1/2"], 2),
    ("square.txt", ["0:1/4", "1:1/4", "2:1/4", "3:1/4"], 0),
]


@pytest.mark.parametrize("name,fingers,mu", CASES)
def test_issue12_friction_to_dict_equals_cli(name, fingers, mu):
    P = grasp.Polygon.read(shape(name))
    e = P.eval(fingers, friction=mu)
    assert isinstance(e, grasp.FrictionEvaluation)
    args = ["eval", shape(name), "--friction", mu_text(mu), "--json"]
    for f in fingers:
        args += ["--finger", f]
    d = e.to_dict()
    assert d == cli_json(*args)
    # The attributes say what the dictionary says, with grasp's number kinds.
    assert e.mu == Fraction(mu_text(mu)) and type(e.mu) is Fraction
    assert e.force_closure is d["force_closure"]
    assert type(e.eps) is float and e.eps == d["eps"]
    lo, hi = e.eps_enclosure
    assert type(lo) is float and type(hi) is float and lo <= e.eps <= hi
    assert Fraction(lo) <= Fraction(d["eps_enclosure"]["lo"]) and Fraction(d["eps_enclosure"]["hi"]) <= Fraction(hi)
    assert e.eps_squared_exact == frac(d["eps_squared_exact"])
    if e.eps_squared_exact is not None:
        assert type(e.eps_squared_exact) is Fraction
        assert Fraction(lo) ** 2 <= e.eps_squared_exact <= Fraction(hi) ** 2
    assert e.mu_star_exact == frac(d["mu_star_exact"])
    assert e.mu_star_attained is d["mu_star_attained"] and e.mu_star_infinite is d["mu_star_infinite"]
    if e.mu_star_infinite:
        assert d["mu_star"] == "inf" and e.mu_star == math.inf
    else:
        assert e.mu_star == d["mu_star"] and math.isfinite(e.mu_star)
    if d["mu_star_polynomial"] is None:
        assert e.mu_star_polynomial is None
    else:
        coeffs, (plo, phi) = e.mu_star_polynomial
        assert [str(c) for c in coeffs] == d["mu_star_polynomial"]["coefficients"]
        assert (plo, phi) == (Fraction(d["mu_star_polynomial"]["isolating_interval"]["lo"]),
                              Fraction(d["mu_star_polynomial"]["isolating_interval"]["hi"]))
        assert all(type(c) is int for c in coeffs) and type(plo) is Fraction and plo < phi
        # The float mu* is a float near the root (the interval is narrower than its ulp).
        assert abs(Fraction(e.mu_star) - plo) <= 4 * Fraction(math.ulp(e.mu_star)) + (phi - plo)
        # The polynomial changes sign on the isolating interval (its root is mu*), and mu
        # lies outside it: closure iff mu is above it.
        p = lambda x: sum(c * x ** (len(coeffs) - 1 - i) for i, c in enumerate(coeffs))
        assert p(plo) * p(phi) < 0
        assert not (plo <= e.mu <= phi) and e.force_closure == (e.mu > phi)
    # Force closure at mu iff mu > mu* (or mu >= mu* when attained): mu* separates.
    if e.mu_star_exact is not None and not e.mu_star_infinite:
        expect_fc = e.mu > e.mu_star_exact or (e.mu_star_attained and e.mu >= e.mu_star_exact)
        assert e.force_closure == expect_fc
    k = len(fingers)
    assert e.wrenches.shape == ((2 * k if e.mu > 0 else k), 3) and e.wrenches.dtype == np.float64
    assert np.array_equal(e.wrenches, np.array([w["wrench"] for w in d["primitive_wrenches"]]))
    assert [(f["edge"], Fraction(f["s"])) for f in d["fingers"]] == e.fingers
    assert [tuple(map(Fraction, f["point"])) for f in d["fingers"]] == e.points
    assert len(e.facets) == len(d["facets"])
    for f, g in zip(e.facets, d["facets"]):
        assert f["wrenches"] == g["wrenches"] and f["distance"] == g["distance"]
        assert f["distance_squared_exact"] == frac(g["distance_squared_exact"])
    assert e.precision == d["precision_bits"] == 128


def test_issue12_unit_square_hand_values():
    # MATH.md §9: fingers at the midpoints of two opposite edges squeeze along a line
    # through the centre: force closure for every mu > 0 but not mu = 0, mu* = 0 not
    # attained, eps^2 = 3 mu^2 / (3 mu^2 + 5) (rho^2 = 1/6).
    P = grasp.Polygon(SQUARE)
    e = P.eval(["0:1/2", "2:1/2"], friction=Fraction(1, 2))
    assert e.force_closure is True
    assert e.eps_squared_exact == Fraction(3, 23)
    assert e.mu_star_exact == 0 and type(e.mu_star_exact) is Fraction
    assert e.mu_star == 0.0 and e.mu_star_attained is False and e.mu_star_infinite is False
    lo, hi = e.eps_enclosure
    assert Fraction(lo) ** 2 <= Fraction(3, 23) <= Fraction(hi) ** 2 and hi - lo < 1e-15
    assert abs(e.eps - math.sqrt(3 / 23)) < 1e-15
    assert e.wrenches.shape == (4, 3)
    # Every number form of mu gives the same exact answer as 1/2 ...
    for mu in (0.5, "0.5", "1/2", Fraction(1, 2), np.float64(0.5)):
        assert P.eval([(0, Fraction(1, 2)), (2, "1/2")], friction=mu).to_dict() == e.to_dict()

    def eps_sq(m):
        return 3 * m * m / (3 * m * m + 5)

    # ... and a float is taken at its exact binary value: 0.1 is not 1/10.
    f = P.eval(["0:1/2", "2:1/2"], friction=0.1)
    assert f.mu == Fraction(0.1) != Fraction(1, 10)
    assert f.eps_squared_exact == eps_sq(Fraction(0.1))
    assert P.eval(["0:1/2", "2:1/2"], friction="0.1").eps_squared_exact == eps_sq(Fraction(1, 10))
    assert P.eval(["0:1/2", "2:1/2"], friction=Fraction(1, 3)).eps_squared_exact == Fraction(1, 16)
    # mu = 0: the two normals are collinear; no force closure, eps = 0 exactly, same mu*.
    z = P.eval(["0:1/2", "2:1/2"], friction=0)
    assert z.force_closure is False and z.eps == 0.0 and z.eps_squared_exact == 0
    assert z.mu_star_exact == 0 and not z.mu_star_attained and z.facets == []
    assert z.wrenches.shape == (2, 3)


def test_issue12_friction_coincident_fingers_never_close():
    # Two contacts at one point: every primitive wrench lies in a half-space (mu* = inf).
    e = grasp.Polygon(SQUARE).eval(["0:1/2", "0:1/2"], friction=2)
    assert not e.force_closure and e.mu_star_infinite and e.mu_star == math.inf
    assert e.mu_star_exact is None and e.mu_star_polynomial is None and not e.mu_star_attained


def test_issue12_frictionless_eval_unchanged():
    # Without friction the four-finger Evaluation is returned as before.
    e = grasp.Polygon(SQUARE).eval(["0:1/2", "1:1/2", "2:1/2", "3:1/2"])
    assert isinstance(e, grasp.Evaluation) and not isinstance(e, grasp.FrictionEvaluation)


def expect(code, *args, **kw):
    with pytest.raises(grasp.InputError) as e:
        grasp.Polygon(SQUARE).eval(*args, **kw)
    assert e.value.code == code, (code, e.value.code, str(e.value))
    assert len(str(e.value)) <= 200 and "\n" not in str(e.value)
    return e.value


def cli_rejects(mu, fingers):
    args = ["eval", shape("square.txt"), "--friction", mu]
    for f in fingers:
        args += ["--finger", f]
    status, out, err = cli(*args, check=False)
    assert status == 2 and out == "" and err.count("\n") == 1, (args, status, err)
    return err


def test_issue12_friction_bad_input_raises_the_cli_code():
    two = ["0:1/2", "2:1/2"]
    # Negative mu: bad-option, the CLI's message.
    e = expect("bad-option", two, friction=-1)
    assert str(e) in cli_rejects("-1", two)
    expect("bad-option", two, friction="-1/3")
    expect("bad-option", two, friction=Fraction(-1, 3))
    expect("bad-option", two, friction=-0.0001)
    # Non-numeric mu: bad-number, as the CLI's.
    for bad in ("abc", "1/0", "", "nan"):
        expect("bad-number", two, friction=bad)
    cli_rejects("abc", two)
    expect("bad-number", two, friction=math.nan)
    expect("bad-number", two, friction=math.inf)
    expect("bad-number", two, friction=True)
    expect("bad-number", two, friction=[1])
    # Fewer than 2 or more than 6 fingers: bad-finger.
    expect("bad-finger", ["0:1/2"], friction="1/2")
    cli_rejects("1/2", ["0:1/2"])
    seven = [f"{j % 4}:{Fraction(j + 1, 8)}" for j in range(7)]
    expect("bad-finger", seven, friction="1/2")
    cli_rejects("1/2", seven)
    expect("bad-finger", [], friction="1/2")
    # Bad fingers and precision as in the frictionless eval.
    expect("bad-finger", ["0:1/2", "9:1/2"], friction="1/2")
    expect("bad-option", two, friction="1/2", precision=8)


# ---- Polygon.optimize(friction=MU, fingers=K): the frictional optimum (issue 12) ----

@pytest.mark.parametrize("name,mu,K", [("square.txt", "1/2", 2), ("l_shape.txt", "1/2", 3),
                                        ("triangle_345.txt", "1", 2)])
def test_issue12_friction_optimum_equals_the_cli(name, mu, K, tmp_path):
    P = grasp.Polygon.read(shape(name))
    cert = tmp_path / "f.cert"
    r = P.optimize(friction=mu, fingers=K, certificate=cert, threads=1)
    assert isinstance(r, grasp.FrictionOptimum)
    assert r.found and r.certified and r.fingers_count == K and r.mu == Fraction(mu)
    cli_cert = tmp_path / "cli.cert"
    j = cli_json("optimize", shape(name), "--friction", mu, "--fingers", K, "--json", "--certificate", cli_cert,
                 "--threads", 1)
    d = r.to_dict()
    d["certificate"].pop("path")
    j["certificate"].pop("path")
    assert drop_timings(d) == drop_timings(j)
    # the certificate is the same file, and certifies; its interval holds the grasp
    assert cert.read_bytes() == cli_cert.read_bytes()
    v = grasp.certify(cert)
    assert v.certified and v.lo == r.certificate_lo
    assert r.certificate_lo <= Fraction(r.quality_enclosure[0]) and Fraction(r.quality_enclosure[1]) < r.certificate_k
    assert r.evaluation.force_closure and r.evaluation.mu == Fraction(mu)
    assert [(e, s) for e, s in r.fingers] == [(f["edge"], Fraction(f["s"])) for f in j["fingers"]]


def test_issue12_friction_optimum_bad_input_raises_the_cli_code():
    P = grasp.Polygon(SQUARE)
    for kwargs, code in [({"friction": -1}, "bad-option"), ({"friction": "x"}, "bad-number"),
                         ({"friction": 1, "fingers": 5}, "bad-option"), ({"friction": 1, "fingers": 1}, "bad-option"),
                         ({"friction": 1, "metric": "f"}, "bad-option"), ({"friction": 1, "gap": 1e-9}, "bad-option")]:
        with pytest.raises(grasp.InputError) as e:
            P.optimize(**kwargs)
        assert e.value.code == code, kwargs
    # without friction nothing changes: an OptimizeResult
    assert isinstance(P.optimize(), grasp.OptimizeResult)
