"""Spectra: the analytic turbulence PSD (:func:`spectrum`), a realization method's
predicted variance (:func:`predicted_variance`), and spectral analysis with
``scipy.signal``'s signatures (:func:`welch`, :func:`csd`, :func:`coherence`)."""

from __future__ import annotations

import types
import warnings
from typing import Any

import numpy as np
import numpy.typing as npt

from . import _turb
from ._checks import count as _count
from ._gusts import gust_config, turbulence

def spectrum(
    component: str, omega: npt.ArrayLike, model: str, *, airspeed: float, span: float, **description: Any
) -> npt.NDArray[np.float64]:
    """The temporal PSD ``Phi(omega)`` of ``component`` (``u v w p q r``) at ``omega``
    (rad/s, > 0, scalar or array): (ft/s)^2 or (m/s)^2 per rad/s for ``u v w``, (rad/s)^2
    per rad/s for ``p q r``; one-sided in omega as MIL-F-8785C writes it (its integral over
    0..inf is the variance; ``Phi(omega) = Phi_spatial(omega / V) / V``), so the one-sided
    PSD per Hz that :func:`welch` estimates is ``2 pi Phi(2 pi f)``. As ``turb spectrum``."""
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    w = np.asarray(omega, dtype=np.float64)
    return t.spectrum(component, np.ascontiguousarray(w.ravel())).reshape(w.shape)


def predicted_variance(
    model: str,
    *,
    airspeed: float,
    span: float,
    dt: float,
    method: str = "zoh",
    n_steps: int | None = None,
    **options: Any,
) -> npt.NDArray[np.float64]:
    """The predicted variance of ``u v w p q r`` of a realization method (array of 6): the
    stationary variance of the discrete recursion (state-space methods), the line powers
    (``sinusoids``) or of an ``n_steps`` record (``fft``, which needs ``n_steps``)."""
    cfg = gust_config(model, airspeed=airspeed, span=span, dt=dt, method=method, **options)
    return cfg.predicted_variance(None if n_steps is None else _count("n_steps", n_steps))


def _welch_options(
    n: int,
    fs: float,
    window: str,
    nperseg: int | None,
    noverlap: int | None,
    nfft: int | None,
    detrend: str | bool,
    return_onesided: bool,
    scaling: str,
    average: str,
) -> types.SimpleNamespace:
    if not isinstance(window, str):
        raise ValueError("window must be a name: 'hann', 'hamming', 'blackman' or 'boxcar'")
    if nperseg is not None:
        nperseg = int(nperseg)
        if nperseg < 1:
            raise ValueError("nperseg must be a positive integer")
    length = 256 if nperseg is None else nperseg
    if length > n:
        warnings.warn(f"nperseg = {length} is greater than input length  = {n}, using nperseg = {n}", stacklevel=3)
    return types.SimpleNamespace(
        fs=float(fs),
        window=window,
        nperseg=length,  # the core cuts it to the record, as SciPy does
        noverlap=None if noverlap is None else int(noverlap),
        nfft=None if nfft is None else int(nfft),
        detrend=detrend,
        return_onesided=bool(return_onesided),
        scaling=scaling,
        average=average,
    )


def _rows(a: npt.ArrayLike, axis: int, dtype: Any = np.float64) -> tuple[Any, tuple[int, ...]]:
    """``a`` with ``axis`` moved last, as C-contiguous rows of ``dtype``, and the leading shape."""
    a = np.moveaxis(np.asarray(a, dtype=dtype), axis, -1)
    lead = a.shape[:-1]
    rows = int(np.prod(lead, dtype=np.int64))
    if rows == 0 or a.shape[-1] == 0:
        raise ValueError(f"x must hold at least one sample along axis {axis}, got shape {a.shape}")
    return np.ascontiguousarray(a.reshape(rows, a.shape[-1])), lead


def _stack(f: Any, values: list[Any], lead: tuple[int, ...], axis: int, ndim: int) -> tuple[Any, Any]:
    out = np.stack(values).reshape(lead + (f.shape[0],))
    return f, np.moveaxis(out, -1, axis if axis >= 0 else ndim + axis)


def welch(
    x: npt.ArrayLike,
    fs: float = 1.0,
    window: str = "hann",
    nperseg: int | None = None,
    noverlap: int | None = None,
    nfft: int | None = None,
    detrend: str | bool = "constant",
    return_onesided: bool = True,
    scaling: str = "density",
    axis: int = -1,
    average: str = "mean",
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``(f, Pxx)``: Welch's PSD estimate, as ``scipy.signal.welch`` (same defaults and
    layout; windows by name). ``f`` in Hz; ``Pxx`` in unit^2/Hz (``density``) or unit^2
    (``spectrum``), one-sided by default."""
    if np.iscomplexobj(x):
        return _complex_welch("psd", x, x, axis, (fs, window, nperseg, noverlap, nfft, detrend, scaling, average))
    rows, lead = _rows(x, axis)
    opt = _welch_options(rows.shape[1], fs, window, nperseg, noverlap, nfft, detrend, return_onesided, scaling, average)
    results = [_turb.welch(r, opt) for r in rows]
    return _stack(results[0][0], [p for _, p in results], lead, axis, np.ndim(x))


def _complex_welch(kind: str, x: npt.ArrayLike, y: npt.ArrayLike, axis: int, options: tuple[Any, ...]) -> tuple[Any, Any]:
    """SciPy's result for complex input: two-sided, all ``nfft`` bins in ``fftfreq`` order
    (with SciPy's warning); ``psd`` and ``coherence`` real, ``csd`` complex."""
    fs, window, nperseg, noverlap, nfft, detrend, scaling, average = options
    warnings.warn("Input data is complex, switching to return_onesided=False", stacklevel=3)
    xr, lead = _rows(x, axis, np.complex128)
    yr, _ = _rows(y, axis, np.complex128)
    if xr.shape != yr.shape:
        raise ValueError(f"x and y must have the same shape, got {np.shape(x)} and {np.shape(y)}")
    opt = _welch_options(xr.shape[1], fs, window, nperseg, noverlap, nfft, detrend, False, scaling, average)
    results = [_turb.welch_complex(kind, a, b, opt) for a, b in zip(xr, yr)]
    values = [p if kind == "csd" else p.real for _, p in results]
    return _stack(results[0][0], values, lead, axis, np.ndim(x))


def csd(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    fs: float = 1.0,
    window: str = "hann",
    nperseg: int | None = None,
    noverlap: int | None = None,
    nfft: int | None = None,
    detrend: str | bool = "constant",
    return_onesided: bool = True,
    scaling: str = "density",
    axis: int = -1,
    average: str = "mean",
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.complex128]]:
    """``(f, Pxy)``: the cross spectral density ``conj(X) Y``, as ``scipy.signal.csd``
    (complex; ``x`` and ``y`` of one shape)."""
    if np.iscomplexobj(x) or np.iscomplexobj(y):
        return _complex_welch("csd", x, y, axis, (fs, window, nperseg, noverlap, nfft, detrend, scaling, average))
    xr, lead = _rows(x, axis)
    yr, _ = _rows(y, axis)
    if xr.shape != yr.shape:
        raise ValueError(f"x and y must have the same shape, got {np.shape(x)} and {np.shape(y)}")
    opt = _welch_options(xr.shape[1], fs, window, nperseg, noverlap, nfft, detrend, return_onesided, scaling, average)
    results = [_turb.csd(a, b, opt) for a, b in zip(xr, yr)]
    return _stack(results[0][0], [p for _, p in results], lead, axis, np.ndim(x))


def coherence(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    fs: float = 1.0,
    window: str = "hann",
    nperseg: int | None = None,
    noverlap: int | None = None,
    nfft: int | None = None,
    detrend: str | bool = "constant",
    axis: int = -1,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``(f, Cxy)``: the magnitude-squared coherence ``|Pxy|^2 / (Pxx Pyy)`` (0..1), as
    ``scipy.signal.coherence``."""
    if np.iscomplexobj(x) or np.iscomplexobj(y):
        return _complex_welch("coherence", x, y, axis, (fs, window, nperseg, noverlap, nfft, detrend, "density", "mean"))
    xr, lead = _rows(x, axis)
    yr, _ = _rows(y, axis)
    if xr.shape != yr.shape:
        raise ValueError(f"x and y must have the same shape, got {np.shape(x)} and {np.shape(y)}")
    opt = _welch_options(xr.shape[1], fs, window, nperseg, noverlap, nfft, detrend, True, "density", "mean")
    results = [_turb.coherence(a, b, opt) for a, b in zip(xr, yr)]
    return _stack(results[0][0], [c for _, c in results], lead, axis, np.ndim(x))
