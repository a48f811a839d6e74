"""Batches of polygon files, serially or on a Dask cluster (docs/BATCH.md).

``run(paths, ...)`` maps ``Polygon.read(path).optimize(...)`` (and certificate writing)
over polygon files and returns the results in input order, each the dictionary of
``grasp optimize --json``. Without a client it runs in this process; with a
``dask.distributed.Client`` every file is one task on the cluster (workers import
``grasp`` themselves: install it on every host, and give paths every worker can read).

``experiment(dataset, ...)`` is ``grasp experiment`` through the same machinery: shard
i/N of the data set is one task, the shards' documents are joined by the library's own
merge, so the result equals a single-process run up to timings.
"""
from __future__ import annotations

import os
from typing import Any, Dict, List, Optional, Sequence

__all__ = ["run", "experiment", "optimize_file"]


def _cert_path(certificates_dir: str, path: str, metric: str) -> str:
    stem = os.path.splitext(os.path.basename(path))[0]
    return os.path.join(certificates_dir, f"{stem}.{metric}.cert.json")


def optimize_file(path: str, metric: str = "w", certificate: Optional[str] = None,
                  method: str = "global", threads: int = 1, **options: Any) -> Dict[str, Any]:
    """One task of :func:`run`: the ``grasp optimize --json`` dictionary of one file
    (a plain dict, so that it travels between processes)."""
    import grasp
    P = grasp.Polygon.read(path)
    r = P.optimize(metric=metric, method=method, certificate=certificate, threads=threads, **options)
    return r.to_dict()


def run(paths: Sequence[str], metric: str = "w", certificates_dir: Optional[str] = None,
        client: Any = None, method: str = "global", threads: int = 1,
        **options: Any) -> List[Dict[str, Any]]:
    """Optimizes every polygon file in `paths`; returns the ``grasp optimize --json``
    dictionaries in input order.

    metric, method, threads and further keyword options (gap, resolution, precision,
    ...) are those of :meth:`grasp.Polygon.optimize`; threads is per task (default 1:
    one core per task, the cluster gives the parallelism). certificates_dir: write each
    file's certificate there as ``<stem>.<metric>.cert.json`` (created if missing; on a
    cluster it must be a folder every worker writes to). client: a
    ``dask.distributed.Client``; None runs serially in this process. A bad file raises
    its :class:`grasp.InputError` (on a cluster, when the results are gathered).
    """
    paths = [os.fspath(p) for p in paths]
    certs: List[Optional[str]] = [None] * len(paths)
    if certificates_dir is not None:
        certificates_dir = os.fspath(certificates_dir)
        os.makedirs(certificates_dir, exist_ok=True)
        certs = [_cert_path(certificates_dir, p, metric) for p in paths]
        if len(set(certs)) != len(certs):
            raise ValueError("two input files share a name: their certificates would collide")
    if client is None:
        return [optimize_file(p, metric, c, method, threads, **options) for p, c in zip(paths, certs)]
    futures = client.map(optimize_file, paths, [metric] * len(paths), certs, [method] * len(paths),
                         [threads] * len(paths), pure=False, **options)
    return client.gather(futures)


def _experiment_shard(dataset: str, resolutions: List[int], index: int, count: int) -> str:
    from grasp import _grasp
    return _grasp._run_experiment(dataset, resolutions, index, count, 1)


def experiment(dataset: str, outdir: Optional[str] = None, resolutions: Sequence[int] = (25, 50),
               shards: Optional[int] = None, client: Any = None) -> Dict[str, Any]:
    """``grasp experiment DATASET -o OUTDIR`` as a batch: shard i/N (the files k, sorted
    by name, with k mod N = i) is one task, serially or on the Dask `client`; the
    shard documents are merged as ``grasp experiment --merge`` does. shards: N (default:
    one per polygon file). With outdir, results.json, report.md and figures/ are written
    there. Returns the results document (format grasp-experiment-2) as a dict; it
    equals the single-process run's up to timings (see :func:`without_timings`).
    """
    import json
    from grasp import _grasp
    dataset = os.fspath(dataset)
    files = _grasp._dataset_files(dataset)
    n = int(shards) if shards is not None else max(1, len(files))
    if n < 1:
        raise ValueError("shards must be at least 1")
    res = [int(r) for r in resolutions]
    if client is None:
        docs = [_experiment_shard(dataset, res, i, n) for i in range(n)]
    else:
        docs = client.gather(client.map(_experiment_shard, [dataset] * n, [res] * n, list(range(n)),
                                        [n] * n, pure=False))
    merged = _grasp._merge_experiments(docs)
    if outdir is not None:
        os.makedirs(os.fspath(outdir), exist_ok=True)
        _grasp._write_experiment(merged, os.fspath(outdir))
    return json.loads(merged)


def without_timings(doc: Dict[str, Any]) -> Dict[str, Any]:
    """An experiment document without its timings ("run" and every "seconds"), as the
    library compares two runs."""
    import json
    from grasp import _grasp
    return json.loads(_grasp._without_timings(json.dumps(doc)))
