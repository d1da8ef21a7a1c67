"""Correlated turbulence at many points of a vehicle: :func:`field` (the numbers of
``turb field``) and :func:`modal_field` (those of ``turb field`` with a rotor, modes or a
sweeping velocity: blade stations, hover)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from ._checks import count as _count
from ._gusts import turbulence
from ._turb import field as _field
from ._turb import modal_field as _modal_field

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


def modal_field(
    model: str,
    *,
    airspeed: float,
    span: float,
    dt: float,
    duration: float,
    points: PointsLike | None = None,
    rotor_radius: float | None = None,
    blades: int | None = None,
    rpm: float | None = None,
    stations: Sequence[float] | None = None,
    modes: int = 256,
    sweep_velocity: float = 0.0,
    seed: int = 0,
    realization: int = 0,
    common_noise: str | None = None,
    **description: Any,
) -> tuple[npt.NDArray[np.float64], list[str], npt.NDArray[np.float64]]:
    """``(time, names, values)``: the modal field (random Fourier modes) as ``turb field``
    writes it with ``--rotor-radius``, ``--modes`` or ``--sweep-velocity``.

    With ``rotor_radius`` (and ``blades``, ``rpm``, ``stations`` as fractions r / R in
    (0, 1]) the field is sampled at the blade stations of a rotor at each of ``points``
    (one at the origin without points; disk in the body x-y plane, a positive rpm turning
    from +x towards +y); without it, at the points. ``names[a]`` is station ``a``'s
    (``NAME_b{k}_s{j}``, ``b{k}_s{j}`` or the point's name); ``values[k, a, i]`` is its
    component ``i`` at ``time[k] = k dt`` s in ``units``/s: radial, along the blade's motion
    and normal to the disk (body z) for a blade station, u v w for a point. ``modes``
    Fourier modes per field; ``sweep_velocity`` (``units``/s) makes the field evolve (random
    sweeping), so ``airspeed=0`` (hover) is accepted; 0 is the frozen field. The noise is
    the stream ``common_noise`` (default ``"field-modes"``).
    """
    rotor = None
    if rotor_radius is not None:
        missing = [k for k, v in (("blades", blades), ("rpm", rpm), ("stations", stations)) if v is None]
        if missing:
            raise TypeError(f"rotor_radius needs {', '.join(missing)}")
        assert blades is not None and rpm is not None and stations is not None
        rotor = (float(rotor_radius), _count("blades", blades), float(rpm), [float(x) for x in stations])
    elif blades is not None or rpm is not None or stations is not None:
        raise TypeError("blades, rpm and stations need rotor_radius")
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    return _modal_field(
        t,
        dt=dt,
        duration=duration,
        points=None if points is None else _points(points),
        rotor=rotor,
        modes=_count("modes", modes),
        sweep_velocity=sweep_velocity,
        seed=_count("seed", seed),
        realization=_count("realization", realization),
        common_noise=common_noise,
    )
