"""Shared helpers of the Python suite (issue 9). ctest sets PYTHONPATH=build/python,
GRASP_EXE (the CLI built beside the module) and GRASP_SOURCE_DIR."""
import glob
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("GRASP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
GRASP_EXE = os.environ.get("GRASP_EXE", os.path.join(SOURCE_DIR, "build", "grasp"))
SHAPES = sorted(p for p in glob.glob(os.path.join(SOURCE_DIR, "datasets", "shapes", "*"))
                if p.endswith((".txt", ".json")))
BAD_DIR = os.path.join(SOURCE_DIR, "datasets", "bad")


def cli(*args, check=True):
    """Runs the grasp CLI; returns (exit status, stdout, stderr)."""
    p = subprocess.run([GRASP_EXE, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check and p.returncode != 0:
        raise AssertionError(f"grasp {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def drop_timings(d):
    """A result dict without its timings (the only keys two equal runs may differ in)."""
    d = dict(d)
    d.pop("seconds", None)
    return d


@pytest.fixture(scope="session")
def shapes():
    assert len(SHAPES) >= 20, "datasets/shapes not found"
    return SHAPES
