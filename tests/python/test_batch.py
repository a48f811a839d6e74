"""grasp.batch: serial, on a Dask LocalCluster with 2 worker processes, and
`grasp experiment` through it; all equal the single-process runs."""
import json
import os
import shutil

import pytest

import grasp
from conftest import SHAPES, cli, cli_json, drop_timings

FEW = [p for p in SHAPES if os.path.basename(p) in
       ("square.txt", "triangle_345.txt", "L.txt", "star5.txt", "octagon_345.txt", "sliver_quad.txt")]


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_issue9_serial_batch_equals_cli():
    assert len(FEW) == 6
    res = grasp.batch.run(FEW, metric="f")
    for path, r in zip(FEW, res):
        assert drop_timings(r) == drop_timings(cli_json("optimize", path, "--metric", "f", "--json",
                                                        "--threads", "1", "--quiet")), path


def test_issue9_dask_batch_equals_serial(client, tmp_path):
    serial = grasp.batch.run(FEW, metric="w", certificates_dir=tmp_path / "serial")
    dask = grasp.batch.run(FEW, metric="w", certificates_dir=tmp_path / "dask", client=client)
    assert [drop_timings(r) for r in dask] == [drop_timings(r) for r in serial]
    for p in FEW:
        stem = os.path.splitext(os.path.basename(p))[0]
        a, b = tmp_path / "serial" / f"{stem}.w.cert.json", tmp_path / "dask" / f"{stem}.w.cert.json"
        assert a.read_bytes() == b.read_bytes()  # certificates are deterministic
        assert grasp.certify(b).certified


def test_issue9_experiment_through_batch_equals_cli(client, tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    for p in FEW[:4]:
        shutil.copy(p, data)
    cli("experiment", data, "--resolution", "10", "-o", tmp_path / "cli", "--quiet")
    with open(tmp_path / "cli" / "results.json") as f:
        single = grasp.batch.without_timings(json.load(f))
    serial = grasp.batch.experiment(data, outdir=tmp_path / "py", resolutions=[10])
    assert grasp.batch.without_timings(serial) == single
    assert (tmp_path / "py" / "report.md").read_text() == (tmp_path / "cli" / "report.md").read_text()
    dask = grasp.batch.experiment(data, resolutions=[10], shards=2, client=client)
    assert grasp.batch.without_timings(dask) == single
