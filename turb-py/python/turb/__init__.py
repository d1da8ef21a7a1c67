"""turb: atmospheric turbulence for rotorcraft and UAM flight simulation.

MIL-F-8785C / MIL-HDBK-1797 Dryden and von Karman turbulence (records, streams, spectra,
predicted variances), spectral analysis and LTI with SciPy's names, defaults and layouts
(``welch``, ``csd``, ``coherence``, ``c2d``, ``lsim``), linear vehicle models, the CETI
control-equivalent turbulence models and their atmospheric disturbance equivalents (ADE),
and whole scenario studies. The numbers are those of the ``turb`` command line with the same
options: both call the same Rust library.

Units are explicit: ``units="ft"`` (ft, ft/s; the specification's own) or ``units="m"``
(m, m/s); angles in rad, rates in rad/s, frequencies in Hz (spectral analysis) or rad/s
(turbulence spectra), times in s.

Errors raise ``ValueError`` (bad input) or ``OSError`` (files), with the command line's
one-line message.
"""

from __future__ import annotations

import types
import warnings

import numpy as np

from . import _turb
from ._turb import (
    GustBatch,
    GustConfig,
    Turbulence,
    Vehicle,
    WindConfig,
    WindEnvironment,
    ade,
    ceti,
    iris_ade,
    run_scenario,
    set_max_memory,
    vehicle,
)

__all__ = [
    "Turbulence",
    "GustConfig",
    "GustGenerator",
    "GustBatch",
    "ensemble",
    "Vehicle",
    "WindConfig",
    "WindEnvironment",
    "turbulence",
    "gust_config",
    "gust",
    "spectrum",
    "predicted_variance",
    "welch",
    "csd",
    "coherence",
    "c2d",
    "lsim",
    "vehicle",
    "ceti",
    "ade",
    "iris_ade",
    "run_scenario",
    "set_max_memory",
    "sweep",
]

__version__ = _turb.__version__

_TURBULENCE_KEYS = (
    "spec",
    "altitude",
    "w20",
    "severity",
    "exceedance",
    "sigma",
    "length",
    "units",
)


def turbulence(model, *, airspeed, span, **description):
    """A :class:`Turbulence` description (as ``turb gust``'s turbulence options).

    ``model``: ``"dryden"`` or ``"von-karman"``; ``airspeed``: true airspeed and ``span``:
    span or rotor diameter, in ``units`` (``"ft"``: ft/s and ft, or ``"m"``); one of
    ``altitude`` (above ground) with ``w20`` (wind at 20 ft) or ``severity`` (low altitude
    below 1000 ft, the exceedance table above 2000 ft with ``exceedance``, the transition
    between), or ``sigma`` and ``length`` given; ``spec``: ``"mil-f-8785c"`` or
    ``"mil-hdbk-1797"``.
    """
    unknown = set(description) - set(_TURBULENCE_KEYS)
    if unknown:
        raise TypeError(f"unknown turbulence option(s): {', '.join(sorted(unknown))}")
    return Turbulence(model, airspeed=airspeed, span=span, **description)


def _count(name, value):
    """``value`` as an integer >= 0, or ``ValueError`` naming ``name``."""
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise ValueError(f"{name} must be an integer >= 0, got {value}")
    return int(value)


def gust_config(model, *, airspeed, span, dt, method="zoh", seed=0, signs="+q-r", terms=2048, common_noise=None, **description):
    """A checked :class:`GustConfig`: the turbulence of :func:`turbulence` realized at step
    ``dt`` (s) by ``method`` (``zoh``, ``tustin``, ``recursive``, ``exact``, ``sinusoids``,
    ``fft``) from noise ``seed`` of the stream ``common_noise`` (default ``"gust"``, that of
    ``turb gust``; another command's tag or a scenario source's ``"sources.NAME"`` to draw
    its noise, a paired comparison), rate-filter ``signs`` (``+q-r``, ``+q+r``, ``-q+r``) and
    ``terms`` per channel for ``sinusoids``."""
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    return t.config(dt=dt, method=method, seed=_count("seed", seed), signs=signs, terms=_count("terms", terms), common_noise=common_noise)


def gust(model, *, airspeed, span, dt, duration, method="zoh", seed=0, signs="+q-r", terms=2048, realization=0, common_noise=None, **description):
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

    def __init__(self, model, *, realization=0, **options):
        self._inner = gust_config(model, **options).generator(_count("realization", realization))

    @classmethod
    def from_config(cls, config, realization=0):
        """The stream of realization ``realization`` of a :class:`GustConfig`."""
        g = cls.__new__(cls)
        g._inner = config.generator(_count("realization", realization))
        return g

    def step(self):
        """The next sample ``[u, v, w, p, q, r]`` (ft/s or m/s; rad/s)."""
        return self._inner.step()

    def fill(self, n):
        """The next ``n`` samples as an ``(n, 6)`` float64 array."""
        return self._inner.fill(_count("n", n))


def spectrum(component, omega, model, *, airspeed, span, **description):
    """The temporal PSD ``Phi(omega)`` of ``component`` (``u v w p q r``) at ``omega``
    (rad/s, > 0, scalar or array): (ft/s)^2 or (m/s)^2 per rad/s for ``u v w``, (rad/s)^2
    per rad/s for ``p q r``; one-sided in omega as MIL-F-8785C writes it (its integral over
    0..inf is the variance; ``Phi(omega) = Phi_spatial(omega / V) / V``), so the one-sided
    PSD per Hz that :func:`welch` estimates is ``2 pi Phi(2 pi f)``. As ``turb spectrum``."""
    t = turbulence(model, airspeed=airspeed, span=span, **description)
    w = np.asarray(omega, dtype=np.float64)
    return t.spectrum(component, np.ascontiguousarray(w.ravel())).reshape(w.shape)


def predicted_variance(model, *, airspeed, span, dt, method="zoh", n_steps=None, **options):
    """The predicted variance of ``u v w p q r`` of a realization method (array of 6): the
    stationary variance of the discrete recursion (state-space methods), the line powers
    (``sinusoids``) or of an ``n_steps`` record (``fft``, which needs ``n_steps``)."""
    cfg = gust_config(model, airspeed=airspeed, span=span, dt=dt, method=method, **options)
    return cfg.predicted_variance(None if n_steps is None else _count("n_steps", n_steps))


def ensemble(config, n_steps, realizations, *, vehicle=None, first_realization=0, discard_steps=0, lanes=64, threads=None, nperseg=None, window="hann", noverlap=None, nfft=None, detrend="constant"):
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


# --- spectral analysis: scipy.signal's signatures ---------------------------------------


def _welch_options(n, fs, window, nperseg, noverlap, nfft, detrend, return_onesided, scaling, average):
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


def _rows(a, axis, dtype=np.float64):
    """``a`` with ``axis`` moved last, as C-contiguous rows of ``dtype``, and the leading shape."""
    a = np.moveaxis(np.asarray(a, dtype=dtype), axis, -1)
    lead = a.shape[:-1]
    rows = int(np.prod(lead, dtype=np.int64))
    if rows == 0 or a.shape[-1] == 0:
        raise ValueError(f"x must hold at least one sample along axis {axis}, got shape {a.shape}")
    return np.ascontiguousarray(a.reshape(rows, a.shape[-1])), lead


def _stack(f, values, lead, axis, ndim):
    out = np.stack(values).reshape(lead + (f.shape[0],))
    return f, np.moveaxis(out, -1, axis if axis >= 0 else ndim + axis)


def welch(x, fs=1.0, window="hann", nperseg=None, noverlap=None, nfft=None, detrend="constant", return_onesided=True, scaling="density", axis=-1, average="mean"):
    """``(f, Pxx)``: Welch's PSD estimate, as ``scipy.signal.welch`` (same defaults and
    layout; windows by name). ``f`` in Hz; ``Pxx`` in unit^2/Hz (``density``) or unit^2
    (``spectrum``), one-sided by default."""
    if np.iscomplexobj(x):
        return _complex_welch("psd", x, x, axis, (fs, window, nperseg, noverlap, nfft, detrend, scaling, average))
    rows, lead = _rows(x, axis)
    opt = _welch_options(rows.shape[1], fs, window, nperseg, noverlap, nfft, detrend, return_onesided, scaling, average)
    results = [_turb.welch(r, opt) for r in rows]
    return _stack(results[0][0], [p for _, p in results], lead, axis, np.ndim(x))


def _complex_welch(kind, x, y, axis, options):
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


def csd(x, y, fs=1.0, window="hann", nperseg=None, noverlap=None, nfft=None, detrend="constant", return_onesided=True, scaling="density", axis=-1, average="mean"):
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


def coherence(x, y, fs=1.0, window="hann", nperseg=None, noverlap=None, nfft=None, detrend="constant", axis=-1):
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


# --- linear systems: scipy.signal's cont2discrete and lsim ------------------------------


def _matrices(system):
    if len(system) != 4:
        raise ValueError("system must be (A, B, C, D)")
    a, b, c, d = (np.atleast_2d(np.asarray(m, dtype=np.float64)) for m in system)
    return a, b, c, d


def c2d(A, B, C, D, dt, method="zoh"):
    """``(Ad, Bd, Cd, Dd, dt)``: the discretization of the continuous ``(A, B, C, D)`` at
    step ``dt`` (s), as ``scipy.signal.cont2discrete((A, B, C, D), dt, method)`` for
    ``method`` in ``zoh``, ``foh``, ``bilinear`` (``tustin``)."""
    a, b, c, d = _matrices((A, B, C, D))
    return _turb.c2d(a, b, c, d, float(dt), method)


def lsim(system, U, T, X0=None, interp=True):
    """``(T, yout, xout)``: the response of ``system = (A, B, C, D)`` to the input ``U``
    (``(len(T), m)``, or 1-D for one input; ``None`` or 0 for none) at the uniformly spaced
    times ``T`` (s, ``T[0] = 0``), from the state ``X0``; the input linear between samples
    (``interp=True``, SciPy's default) or held (``False``). As ``scipy.signal.lsim``,
    outputs squeezed the same way."""
    a, b, c, d = _matrices(system)
    t = np.ascontiguousarray(np.atleast_1d(np.asarray(T, dtype=np.float64)))
    if t.ndim != 1:
        raise ValueError("T must be a rank-1 array.")
    if t.size and t[0] != 0.0:
        raise ValueError(f"T[0] must be 0 (X0 is the state at T[0]), got {t[0]}")
    m = b.shape[1]
    if U is None or (np.isscalar(U) and U == 0):
        u = np.zeros((t.size, m))
    else:
        u = np.atleast_1d(np.asarray(U, dtype=np.float64))
        if u.ndim == 1:
            u = u[:, np.newaxis]
        if u.shape[0] != t.size:
            raise ValueError("U must have the same number of rows as elements in T.")
        if u.shape[1] != m:
            raise ValueError("System does not define that many inputs.")
    x0 = None if X0 is None else np.ascontiguousarray(np.atleast_1d(np.asarray(X0, dtype=np.float64)))
    yout, xout = _turb.lsim(a, b, c, d, np.ascontiguousarray(u), t, x0, "foh" if interp else "zoh")
    return t, np.squeeze(yout), np.squeeze(xout)
from . import sweep  # noqa: E402  (uses gust_config above)
