"""Bad input raises grasp.InputError with the CLI's error code, never a crash."""
import math
import os
from fractions import Fraction

import numpy as np
import pytest

import grasp
from conftest import BAD_DIR, SHAPES, cli


def manifest():
    rows = []
    with open(os.path.join(BAD_DIR, "expected.tsv")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            name, code, message = line.rstrip("\n").split("\t")
            rows.append((name, code, message))
    return rows


def test_issue9_bad_files_raise_the_cli_code():
    rows = manifest()
    assert len(rows) >= 20
    errors = 0
    for name, code, message in rows:
        path = os.path.join(BAD_DIR, name)
        status, _, err = cli("info", path, check=False)
        if code == "warning":
            P = grasp.Polygon.read(path)
            assert status == 0 and any(message in w for w in P.warnings), name
            continue
        errors += 1
        with pytest.raises(grasp.InputError) as e:
            grasp.Polygon.read(path)
        assert e.value.code == code, name
        assert message in str(e.value), name
        assert isinstance(e.value.indices, list)
        assert status == 2 and message in err, name  # the CLI: exit 2 with the same message
    assert errors >= 15


def expect(code, f, *args, **kw):
    with pytest.raises(grasp.InputError) as e:
        f(*args, **kw)
    assert e.value.code == code, (code, e.value.code, str(e.value))
    assert len(str(e.value)) <= 200
    return e.value


def test_issue9_python_inputs():
    assert expect("bad-number", grasp.Polygon, [(0, 0), (1, 0), (float("nan"), 1)]).indices == [2]
    expect("bad-number", grasp.Polygon, [(0, 0), (1, 0), (math.inf, 1)])
    expect("bad-number", grasp.Polygon, [(0, 0), (1, 0), ("1/0", 1)])
    expect("bad-number", grasp.Polygon, [(0, 0), (1, 0), (True, 1)])
    expect("bad-number", grasp.Polygon, [(0, 0), (1, 0), (None, 1)])
    expect("bad-syntax", grasp.Polygon, [(0, 0), (1, 0), (1,)])
    expect("bad-syntax", grasp.Polygon, [(0, 0), (1, 0), "ab"])
    expect("bad-syntax", grasp.Polygon, np.zeros((3, 3)))
    assert expect("bad-number", grasp.Polygon, np.array([[0, 0], [1, 0], [np.nan, 1]])).indices == [2]
    expect("too-few-vertices", grasp.Polygon, [(0, 0), (1, 0)])
    expect("empty-input", grasp.Polygon, [])
    expect("self-intersection", grasp.Polygon, [(0, 0), (1, 1), (1, 0), (0, 1)])
    expect("file-not-found", grasp.Polygon.read, "/nonexistent/polygon.txt")


def test_issue9_bad_fingers_and_options():
    P = grasp.Polygon([(0, 0), (2, 0), (2, 1), (0, 1)])
    expect("bad-finger", P.eval, ["0:1/2", "1:1/2", "2:1/2"])
    expect("bad-finger", P.eval, ["0:1/2", "1:1/2", "2:1/2", "9:1/2"])
    expect("bad-finger", P.eval, ["0:1/2", "1:1/2", "2:1/2", (3, Fraction(3, 2))])
    expect("bad-finger", P.eval, ["0:1/2", "1:1/2", "2:1/2", ("3", 0)])
    expect("bad-option", P.optimize, metric="x")
    expect("bad-option", P.optimize, method="nonsense")
    expect("bad-option", P.optimize, resolution=1)
    expect("bad-option", P.optimize, threads=-1)
    expect("bad-option", P.optimize, metric="f", gap=1e-10)
    expect("bad-option", P.optimize, method="discrete", certificate="/tmp/never-written.json")
    expect("bad-option", P.mf_complex, [0, 0, 0, 1])
    expect("bad-option", P.mf_complex, [0, 1, 2, 3], "*")
    expect("bad-option", grasp.generate, lines=1)
    expect("file-not-found", P.optimize, certificate="/nonexistent/dir/cert.json")
    assert not os.path.exists("/tmp/never-written.json")
