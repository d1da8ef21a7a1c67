"""Correlated turbulence at many points of a vehicle: :func:`field` (the numbers of
``turb field``)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from ._checks import count as _count
from ._gusts import turbulence
from ._turb import field as _field

PointsLike = Mapping[str, Sequence[float]] | Sequence[tuple[str, float, float, float]]


def _points(points: PointsLike) -> list[tuple[str, float, float, float]]:
    """``(name, x, y, z)`` rows from a mapping ``name -> (x, y, z)`` or rows as given."""
    rows: list[Any] = (
        [(name, *xyz) for name, xyz in points.items()] if isinstance(points, Mapping) else list(points)
    )
    out = []
    for i, row in enumerate(rows):
        if len(row) != 4 or not isinstance(row[0], str):
            raise TypeError(f"points[{i}]: expected (name, x, y, z), got {row!r}")
        out.append((row[0], float(row[1]), float(row[2]), float(row[3])))
    return out


def field(
    points: PointsLike,
    model: str,
    *,
    airspeed: float,
    span: float,
    dt: float,
    duration: float,
    seed: int = 0,
    coherence: str = "isotropic",
    decay: float = 7.0,
    block: float | None = None,
    realization: int = 0,
    common_noise: str | None = None,
    **description: Any,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``(time, values)``: the turbulence each point sees, as ``turb field`` writes it.

    ``points``: ``{name: (x, y, z)}`` or ``[(name, x, y, z), ...]``, body axes (x forward,
    y right, z down) in ``units``; the turbulence as :func:`turbulence` takes it (``model``,
    ``airspeed``, ``span`` and the description). ``values[k, a, i]`` is component ``i``
    (u, v, w) at point ``a`` at ``time[k] = k dt`` s, in ``units``/s: a frozen field
    advected at the airspeed with the exact isotropic coherence (``coherence="isotropic"``)
    or IEC 61400-1 (``"iec"``) or Davenport (``"davenport"``, ``decay``), synthesized in
    blocks of ``block`` s. Each point draws its own noise of the stream ``common_noise``
    (default ``"field"``).
    """
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    return _field(
        t,
        _points(points),
        dt=dt,
        duration=duration,
        seed=_count("seed", seed),
        coherence=coherence,
        decay=decay,
        block=block,
        realization=_count("realization", realization),
        common_noise=common_noise,
    )
