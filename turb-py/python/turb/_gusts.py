"""Turbulence descriptions and gust records: :func:`turbulence`, :func:`gust_config`,
:func:`gust` and the stream :class:`GustGenerator` (the numbers of ``turb gust``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from ._checks import count as _count
from ._turb import GustConfig, Turbulence

TURBULENCE_KEYS = (
    "spec",
    "altitude",
    "w20",
    "severity",
    "exceedance",
    "sigma",
    "length",
    "units",
)


def turbulence(model: str, *, airspeed: float, span: float, **description: Any) -> Turbulence:
    """A :class:`Turbulence` description (as ``turb gust``'s turbulence options).

    ``model``: ``"dryden"`` or ``"von-karman"``; ``airspeed``: true airspeed and ``span``:
    span or rotor diameter, in ``units`` (``"ft"``: ft/s and ft, or ``"m"``); one of
    ``altitude`` (above ground) with ``w20`` (wind at 20 ft) or ``severity`` (low altitude
    below 1000 ft, the exceedance table above 2000 ft with ``exceedance``, the transition
    between), or ``sigma`` and ``length`` given; ``spec``: ``"mil-f-8785c"`` or
    ``"mil-hdbk-1797"``.
    """
    unknown = set(description) - set(TURBULENCE_KEYS)
    if unknown:
        raise TypeError(f"unknown turbulence option(s): {', '.join(sorted(unknown))}")
    return Turbulence(model, airspeed=airspeed, span=span, **description)


def gust_config(
    model: str,
    *,
    airspeed: float,
    span: float,
    dt: float,
    method: str = "zoh",
    seed: int = 0,
    signs: str = "+q-r",
    terms: int = 2048,
    common_noise: str | None = None,
    **description: Any,
) -> GustConfig:
    """A checked :class:`GustConfig`: the turbulence of :func:`turbulence` realized at step
    ``dt`` (s) by ``method`` (``zoh``, ``tustin``, ``recursive``, ``exact``, ``sinusoids``,
    ``fft``) from noise ``seed`` of the stream ``common_noise`` (default ``"gust"``, that of
    ``turb gust``; another command's tag or a scenario source's ``"sources.NAME"`` to draw
    its noise, a paired comparison), rate-filter ``signs`` (``+q-r``, ``+q+r``, ``-q+r``) and
    ``terms`` per channel for ``sinusoids``."""
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    return t.config(dt=dt, method=method, seed=_count("seed", seed), signs=signs, terms=_count("terms", terms), common_noise=common_noise)


def gust(
    model: str,
    *,
    airspeed: float,
    span: float,
    dt: float,
    duration: float,
    method: str = "zoh",
    seed: int = 0,
    signs: str = "+q-r",
    terms: int = 2048,
    realization: int = 0,
    common_noise: str | None = None,
    **description: Any,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], list[str]]:
    """``(time, gusts, names)``: a gust record as ``turb gust`` writes it, bit for bit.

    ``time`` (s) has ``n = round(duration / dt) + 1`` samples; ``gusts`` is an ``(n, 6)``
    float64 array of ``u v w`` (ft/s or m/s) and ``p q r`` (rad/s); ``names`` are the six
    channel names. Options as :func:`gust_config` and :func:`turbulence`; ``realization``
    picks an independent stream of the same seed (``turb gust`` writes realization 0).
    """
    cfg = gust_config(model, airspeed=airspeed, span=span, dt=dt, method=method, seed=seed, signs=signs, terms=terms, common_noise=common_noise, **description)
    return cfg.record(duration, _count("realization", realization))


class GustGenerator:
    """A gust stream: ``step()`` gives the next ``[u, v, w, p, q, r]``, ``fill(n)`` the next
    ``n`` samples as an ``(n, 6)`` array; the numbers of :func:`gust` with the same options.

    ``GustGenerator(model, airspeed=..., span=..., dt=..., seed=..., ...)`` takes the
    options of :func:`gust_config`, or ``GustGenerator.from_config(config, realization)``.
    """

    def __init__(self, model: str, *, realization: int = 0, **options: Any) -> None:
        self._inner = gust_config(model, **options).generator(_count("realization", realization))

    @classmethod
    def from_config(cls, config: GustConfig, realization: int = 0) -> GustGenerator:
        """The stream of realization ``realization`` of a :class:`GustConfig`."""
        g = cls.__new__(cls)
        g._inner = config.generator(_count("realization", realization))
        return g

    def step(self) -> npt.NDArray[np.float64]:
        """The next sample ``[u, v, w, p, q, r]`` (ft/s or m/s; rad/s)."""
        return self._inner.step()

    def fill(self, n: int) -> npt.NDArray[np.float64]:
        """The next ``n`` samples as an ``(n, 6)`` float64 array."""
        return self._inner.fill(_count("n", n))
