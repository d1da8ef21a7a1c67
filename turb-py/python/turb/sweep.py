"""Ensemble sweeps on any executor.

The unit of work is a pure function of plain data, :func:`realization_statistics`
``(config, seed, realization) -> statistics``: the gust record of realization
``realization`` of the noise streams of ``seed`` under the turbulence and realization
options ``config`` (a dict of :func:`turb.gust`'s keyword arguments), reduced to per-channel
mean, standard deviation and RMS. It holds no state and returns plain lists and numbers,
so the same call gives the same bits in this process, a thread pool, a process pool or a
``dask.distributed`` worker on another machine; an ensemble is ``map`` over its points::

    points = turb.sweep.grid(base, altitude=[100, 500], airspeed=[30, 60], seed=[1, 2], realization=range(4))
    stats = list(map(turb.sweep.run_point, points))                  # local
    stats = client.gather(client.map(turb.sweep.run_point, points))  # dask.distributed

Sums run in sample order inside the Rust core, so the result does not depend on where it
ran.
"""

from __future__ import annotations

import inspect
import itertools
from typing import Any

from ._gusts import TURBULENCE_KEYS, gust, gust_config

_POINT_KEYS = ("seed", "realization")


def realization_statistics(config: dict[str, Any], seed: int, realization: int) -> dict[str, Any]:
    """Statistics of one realization: ``config`` holds :func:`turb.gust`'s keyword
    arguments (``model``, ``airspeed``, ``span``, ``dt``, ``duration``, the turbulence
    description, ``method``, ...), without ``seed`` and ``realization``. Returns a dict with
    the ``config``, ``seed``, ``realization``, the channel ``names`` and ``units``, the sample
    count ``n`` and per-channel ``mean``, ``std`` (population) and ``rms`` lists."""
    options = dict(config)
    duration = options.pop("duration")
    for key in _POINT_KEYS:
        if key in options:
            raise ValueError(f"config must not hold '{key}': it is an argument")
    cfg = gust_config(seed=int(seed), **options)
    stats = cfg.statistics(duration, int(realization))
    return {"config": dict(config), "seed": int(seed), "realization": int(realization), **stats}


def run_point(point: dict[str, Any]) -> dict[str, Any]:
    """:func:`realization_statistics` of one point of :func:`grid`."""
    return realization_statistics(point["config"], point["seed"], point["realization"])


def grid(base: dict[str, Any], *, seed: Any, realization: Any, **axes: Any) -> list[dict[str, Any]]:
    """The points of the sweep over the product of ``axes`` (config keys mapped to value
    lists, e.g. ``altitude=[...]``, ``airspeed=[...]``), the seeds and the realizations, in
    a fixed order (axes in the order given, then seed, then realization); each point is a
    dict ``{"config", "seed", "realization"}`` with ``config`` = ``base`` updated by the
    axes' values."""
    options = set(inspect.signature(gust).parameters) | set(TURBULENCE_KEYS)
    for name in axes:
        if name not in options:
            raise TypeError(f"grid() got an unexpected keyword argument '{name}' (not an option of turb.gust)")
    names = list(axes)
    points = []
    for values in itertools.product(*(axes[k] for k in names)):
        config = dict(base, **dict(zip(names, values)))
        for s in seed:
            for r in realization:
                points.append({"config": config, "seed": int(s), "realization": int(r)})
    return points
