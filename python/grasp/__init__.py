"""grasp: exact optimal planar grasps of polygons, from Python.

The same computations as the ``grasp`` command line (one C++ library underneath), with
grasp's number kinds kept apart:

* exact numbers are :class:`fractions.Fraction` (vertices, area, centroid, rho^2, finger
  positions, exact qualities);
* enclosures are ``(lo, hi)`` pairs of floats rounded outward (``lo <= x <= hi``);
* floats are ``float`` (search values, float qualities, timings).

Every result has ``to_dict()``, equal to the command line's ``--json`` output (exact
numbers there are ``"p/q"`` strings; the ``exactness`` key lists the keys by kind).

>>> import grasp
>>> P = grasp.Polygon([(0, 0), (2, 0), (2, 1), (0, 1)])
>>> P.area, P.rho2
(Fraction(2, 1), Fraction(5, 12))
>>> r = P.optimize(metric="w")
>>> r.quality_exact          # M_w^2 of the optimal (rational) fingers, exact
>>> e = grasp.Polygon([(0, 0), (1, 0), (1, 1), (0, 1)]).eval(["0:1/2", "2:1/2"], friction="1/2")
>>> e.force_closure, e.eps_squared_exact, e.mu_star_exact, e.mu_star_attained
(True, Fraction(3, 23), Fraction(0, 1), False)

Bad input raises :class:`InputError` (``code`` is the CLI's error name, ``indices`` the
offending vertices/edges/fingers); certificates that cannot be read raise
:class:`CertificateError`. Long computations release the GIL; Ctrl-C interrupts the
global optimizers (between arc-search subtrees) with ``KeyboardInterrupt``; other
computations notice Ctrl-C when they return.
"""
from __future__ import annotations

import json as _json
import os as _os
from fractions import Fraction
from typing import Any, Dict, Optional, Sequence, Union

from . import _grasp
from ._grasp import (CertificateError, Evaluation, FrictionEvaluation, FrictionOptimum, InputError,
                     MfComplex, OptimizeResult, Polygon)

__all__ = ["Polygon", "Evaluation", "FrictionEvaluation", "FrictionOptimum", "OptimizeResult", "MfComplex", "CertifyResult",
           "InputError", "CertificateError", "certify", "generate", "batch"]
__version__ = "0.1.0"


def _eval(self: Polygon, fingers: Sequence[Any],
          friction: Union[float, int, str, Fraction, None] = None,
          precision: int = 128) -> Union[Evaluation, FrictionEvaluation]:
    """Evaluates a grasp, as ``grasp eval``.

    fingers: each ``(edge, s)`` (edge an int, s in [0, 1] as int, float, str or
    Fraction, read exactly) or a string ``"edge:s"`` as on the command line.

    Without friction: four fingers; returns an :class:`Evaluation` (exact force
    closure, M_w and M_f; ``to_dict()`` equals ``grasp eval --json``).

    friction: a Coulomb friction coefficient mu >= 0 (MATH.md §9): a float (taken at
    its exact binary value, so 0.1 is not 1/10), an int, a str (decimal or "p/q", read
    exactly) or a Fraction; then 2..6 fingers (point contacts with friction) and the
    result is a :class:`FrictionEvaluation`: exact force closure, eps_mu (float,
    enclosure, exact square on rational-normal polygons) and the minimal friction mu*
    (``to_dict()`` equals ``grasp eval --friction MU --json``). The GIL is released
    during the computation. A negative or non-numeric mu, or fewer than 2 or more than
    6 fingers, raises :class:`InputError` with the CLI's code (``bad-option``,
    ``bad-number``, ``bad-finger``).

    precision: MPFR bits of the enclosures (32..65536).
    """
    if friction is not None:
        return _grasp._eval_friction(self, list(fingers), friction, int(precision))
    return _grasp._eval(self, list(fingers), int(precision))


def _optimize(self: Polygon, metric: str = "w", method: str = "global",
              certificate: Union[str, "_os.PathLike[str]", None] = None, threads: int = 0,
              gap: Optional[float] = None, resolution: int = 50, precision: int = 128,
              exact: Optional[bool] = None, rel_accuracy: float = 1e-12,
              friction: Union[float, int, str, Fraction, None] = None,
              fingers: int = 3) -> Union[OptimizeResult, FrictionOptimum]:
    """The optimal grasp under M_w (``metric="w"``) or M_f (``metric="f"``).

    method: ``"discrete" | "paper" | "global"`` for w, ``"discrete" | "global" |
    "complex"`` for f (default ``"global"``). certificate: a path; the global methods
    write an optimality certificate there (format grasp-certificate-2, atomically).
    threads: worker threads, 0 = every core (results do not depend on it). gap: M_w
    certificates' relative gap (1e-30..1e-3; default 1e-15). resolution: discrete
    methods' boundary points (2..2000). precision: MPFR bits of enclosures. exact: M_w
    on a rational-normal polygon, the optimum as an algebraic number (default: on for
    M_w, as on the command line; False for the float optimum only).
    Returns an :class:`OptimizeResult` (``to_dict()`` equals ``grasp optimize --json``).
    The GIL is released; Ctrl-C raises KeyboardInterrupt.

    friction: a Coulomb coefficient mu >= 0 (as in :meth:`eval`): then the eps_mu-optimal
    grasp of ``fingers`` = 2..4 point contacts with friction (``grasp optimize --friction
    MU --fingers K``), a :class:`FrictionOptimum` (``to_dict()`` equals the CLI's
    ``--json``); certificate, threads and precision apply, metric, method, gap,
    resolution, exact and rel_accuracy must stay at their defaults.
    """
    if certificate is not None:
        certificate = _os.fspath(certificate)
    if friction is not None:
        if (metric, method, gap, resolution, exact, rel_accuracy) != ("w", "global", None, 50, None, 1e-12):
            err = InputError("with friction only certificate, threads, precision and fingers apply")
            err.code, err.indices = "bad-option", []
            raise err
        return _grasp._optimize_friction(self, friction, int(fingers), certificate, int(threads), int(precision))
    return _grasp._optimize(self, metric, method, certificate, int(threads), gap, int(resolution),
                            int(precision), metric == "w" if exact is None else bool(exact), float(rel_accuracy))


def _mf_complex(self: Polygon, edges: Sequence[int], pattern: str = "+",
                faces: bool = True) -> MfComplex:
    """The M_f cell complex C of one assignment (four edge indices, at most two per
    edge) and sign pattern ``"+"`` or ``"-"``, as ``grasp mf-complex`` computes it.
    faces=False skips the vertices, face lattice and adjacency."""
    return _grasp._mf_complex(self, [int(e) for e in edges], pattern, bool(faces))


def _polygon_to_dict(self: Polygon) -> Dict[str, Any]:
    """The polygon as a JSON-able dict: exact vertices as "p/q" strings, and its exact
    area, centroid and rho^2."""
    s = lambda q: str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
    return {"vertices": [[s(x), s(y)] for x, y in self.exact_vertices], "area": s(self.area),
            "centroid": [s(c) for c in self.centroid], "rho2": s(self.rho2),
            "rational_normal": self.rational_normal, "reversed": self.reversed,
            "warnings": list(self.warnings)}


Polygon.eval = _eval
Polygon.optimize = _optimize
Polygon.mf_complex = _mf_complex
Polygon.to_dict = _polygon_to_dict


class CertifyResult:
    """The independent checker's verdict (:func:`certify`).

    certified: bool; check: the first failed check (None when certified); data: what
    failed; lo, hi, epsilon: the claimed interval's exact bounds (Fractions; the
    certified range is [lo, hi + epsilon)); seconds: float. ``to_dict()`` equals
    ``grasp certify --json``; ``str()`` is the CLI's one-line summary."""

    __slots__ = ("certified", "check", "data", "lo", "hi", "epsilon", "seconds", "_summary", "_json")

    def __init__(self, d: Dict[str, Any]):
        for k in ("certified", "check", "data", "lo", "hi", "epsilon", "seconds"):
            setattr(self, k, d[k])
        self._summary = d["summary"]
        self._json = d["json"]

    def to_dict(self) -> Dict[str, Any]:
        """The same dictionary as ``grasp certify --json``."""
        return _json.loads(self._json)

    def __bool__(self) -> bool:
        """True when certified."""
        return bool(self.certified)

    def __str__(self) -> str:
        return self._summary

    def __repr__(self) -> str:
        return f"<grasp.CertifyResult {self._summary}>"


def certify(certificate: Union[str, "_os.PathLike[str]", Dict[str, Any], list], threads: int = 1,
            check: bool = False) -> CertifyResult:
    """Checks a certificate with the independent checker (``grasp certify``).

    certificate: a path, or the certificate itself: a dict (format 1) or the list of
    format 2's records (its JSON lines, header first). threads: format 2's records are verified by this many threads (0: every
    core; the verdict does not depend on it). A certificate that cannot be read or does
    not have the documented shape raises :class:`CertificateError`; a REJECTED verdict
    is returned (``certified`` False), or raised as CertificateError when check=True.
    """
    if isinstance(certificate, dict):
        d = _grasp._certify(None, _json.dumps(certificate), int(threads))
    elif isinstance(certificate, (list, tuple)):
        text = "\n".join(_json.dumps(r) for r in certificate) + "\n"
        d = _grasp._certify(None, text, int(threads))
    else:
        d = _grasp._certify(_os.fspath(certificate), None, int(threads))
    r = CertifyResult(d)
    if check and not r.certified:
        e = CertificateError(r._summary)
        e.code = "rejected"
        e.indices = []
        e.result = r
        raise e
    return r


def generate(lines: int = 100, count: int = 30, seed: int = 1, directions: str = "pythagorean",
             min_vertices: int = 6, max_vertices: int = 14, box: int = 1000,
             outdir: Union[str, "_os.PathLike[str]", None] = None) -> list:
    """Random polygons, as ``grasp generate``: closed walks on an arrangement of `lines`
    random lines (directions ``"pythagorean"``: rational-normal polygons, or
    ``"general"``). The same seed gives the same polygons as the command line. With
    outdir (created if missing) the files poly_000.txt ... are written there too, each
    atomically, as the command line writes them. Returns a list of :class:`Polygon`."""
    if outdir is not None:
        _os.makedirs(_os.fspath(outdir), exist_ok=True)
    return _grasp._generate(int(lines), int(count), int(seed), directions, int(min_vertices),
                            int(max_vertices), int(box),
                            None if outdir is None else _os.fspath(outdir))


from . import batch  # noqa: E402  (uses the names above)
