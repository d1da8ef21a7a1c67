"""Batched Monte Carlo: :func:`ensemble` statistics with standard errors across
realizations (the batch itself is :class:`turb.GustBatch`, ``GustConfig.batch``)."""

from __future__ import annotations

from typing import Any

from ._checks import count as _count
from ._spectra import _welch_options
from ._turb import GustConfig, Vehicle

def ensemble(
    config: GustConfig,
    n_steps: int,
    realizations: int,
    *,
    vehicle: Vehicle | None = None,
    first_realization: int = 0,
    discard_steps: int = 0,
    lanes: int = 64,
    threads: int | None = None,
    nperseg: int | None = None,
    window: str = "hann",
    noverlap: int | None = None,
    nfft: int | None = None,
    detrend: str | bool = "constant",
) -> dict[str, Any]:
    """Statistics of ``realizations`` independent records of ``n_steps`` steps of a
    :class:`GustConfig` (realizations ``first_realization ...``, the numbers of
    ``config.generator(k)``), or of ``vehicle``'s outputs driven by them (ZOH at the gusts'
    step, at rest at the start; ``discard_steps`` leaves a warm-up out), computed in batches
    of ``lanes`` without storing the records.

    Returns a dict: ``names``, ``units``; per channel ``mean`` and ``rms`` (``sqrt`` of the
    mean of the realizations' mean squares) with ``mean_standard_error`` and
    ``rms_standard_error`` (from the spread over realizations: ``sd / sqrt(R)``, the RMS by the
    delta method); ``realization_means`` and ``realization_mean_squares`` as ``(R, channels)``
    arrays; with ``nperseg`` the realization-averaged Welch PSD (SciPy's options; ``fs`` is
    ``1 / dt``): ``frequency_hz``, ``psd`` and ``psd_standard_error`` as ``(channels, bins)``.
    The numbers do not depend on ``lanes`` or ``threads``.
    """
    welch_options = None
    if nperseg is not None:
        used = _count("n_steps", n_steps) - _count("discard_steps", discard_steps)
        welch_options = _welch_options(max(used, 1), 1.0 / config.dt, window, nperseg, noverlap, nfft, detrend, True, "density", "mean")
    return config.ensemble(
        _count("n_steps", n_steps),
        _count("realizations", realizations),
        vehicle=vehicle,
        first_realization=_count("first_realization", first_realization),
        discard_steps=_count("discard_steps", discard_steps),
        lanes=_count("lanes", lanes),
        welch=welch_options,
        threads=None if threads is None else _count("threads", threads),
    )
