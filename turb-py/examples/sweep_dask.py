"""An ensemble sweep over altitude x airspeed x seeds x realizations on dask.distributed.

Each point is a pure function of plain data (turb.sweep.run_point), so dask ships the point
to a worker process, the worker computes the record's statistics in Rust, and the result is
the same bits as a local run. Here a LocalCluster stands in for a real cluster: give
`Client("tcp://scheduler:8786")` instead to use one.

    python turb-py/examples/sweep_dask.py
"""

import numpy as np
from dask.distributed import Client, LocalCluster

import turb
from turb import sweep

BASE = {"model": "dryden", "w20": 30.0, "span": 40.0, "dt": 0.01, "duration": 600.0, "method": "zoh"}


def main():
    points = sweep.grid(BASE, altitude=[50.0, 200.0, 800.0], airspeed=[20.0, 60.0], seed=[1, 2], realization=range(4))
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, Client(cluster) as client:
        stats = client.gather(client.map(sweep.run_point, points, pure=False))
    local = [sweep.run_point(p) for p in points]
    print(f"{len(points)} realizations of {stats[0]['n']} samples; dask == local: {stats == local}")
    print("altitude ft  airspeed ft/s  sigma_w predicted  rms_w mean +- s.e. over seeds x realizations")
    for alt in [50.0, 200.0, 800.0]:
        for v in [20.0, 60.0]:
            rms = np.array([s["rms"][2] for s in stats if s["config"]["altitude"] == alt and s["config"]["airspeed"] == v])
            pv = turb.predicted_variance("dryden", altitude=alt, w20=30.0, airspeed=v, span=40.0, dt=0.01)
            print(f"{alt:11.0f}  {v:13.0f}  {np.sqrt(pv[2]):17.3f}  {rms.mean():.3f} +- {rms.std(ddof=1) / np.sqrt(rms.size):.3f}")


if __name__ == "__main__":
    main()
