"""An ensemble sweep over altitude x airspeed x seeds x realizations on dask.distributed
(a LocalCluster of worker processes) gives the same statistics, bit for bit, as the local
run."""

import numpy as np
import pytest

import turb
from turb import sweep

BASE = {"model": "dryden", "w20": 30.0, "span": 40.0, "dt": 0.01, "duration": 60.0, "method": "zoh"}


def points():
    return sweep.grid(BASE, altitude=[50.0, 400.0], airspeed=[30.0, 60.0], seed=[1, 2], realization=[0, 1])


def test_the_unit_of_work_is_a_record_reduced():
    p = points()[5]
    s = sweep.run_point(p)
    kw = {k: v for k, v in p["config"].items()}
    _, g, _ = turb.gust(seed=p["seed"], realization=p["realization"], **kw)
    np.testing.assert_allclose(s["std"], g.std(axis=0), rtol=1e-12)
    np.testing.assert_allclose(s["mean"], g.mean(axis=0), rtol=1e-9, atol=1e-12)
    assert s["n"] == g.shape[0] == 6001


def test_dask_sweep_equals_the_local_one():
    distributed = pytest.importorskip("dask.distributed")
    pts = points()
    assert len(pts) == 16
    local = [sweep.run_point(p) for p in pts]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = client.gather(client.map(sweep.run_point, pts, pure=False))
    assert remote == local, "statistics differ between the local run and the dask workers"
    # the points are distinct realizations: no two share their statistics
    assert len({tuple(s["rms"]) for s in local}) == len(local)
