"""Linear systems with ``scipy.signal``'s signatures: :func:`c2d` (``cont2discrete``) and
:func:`lsim`."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from . import _turb

_F64 = npt.NDArray[np.float64]

def _matrices(system: tuple[npt.ArrayLike, ...]) -> tuple[_F64, _F64, _F64, _F64]:
    if len(system) != 4:
        raise ValueError("system must be (A, B, C, D)")
    a, b, c, d = (np.atleast_2d(np.asarray(m, dtype=np.float64)) for m in system)
    return a, b, c, d


def c2d(
    A: npt.ArrayLike, B: npt.ArrayLike, C: npt.ArrayLike, D: npt.ArrayLike, dt: float, method: str = "zoh"
) -> tuple[_F64, _F64, _F64, _F64, float]:
    """``(Ad, Bd, Cd, Dd, dt)``: the discretization of the continuous ``(A, B, C, D)`` at
    step ``dt`` (s), as ``scipy.signal.cont2discrete((A, B, C, D), dt, method)`` for
    ``method`` in ``zoh``, ``foh``, ``bilinear`` (``tustin``)."""
    a, b, c, d = _matrices((A, B, C, D))
    return _turb.c2d(a, b, c, d, float(dt), method)


def lsim(
    system: tuple[npt.ArrayLike, npt.ArrayLike, npt.ArrayLike, npt.ArrayLike],
    U: Any,
    T: npt.ArrayLike,
    X0: npt.ArrayLike | None = None,
    interp: bool = True,
) -> tuple[_F64, _F64, _F64]:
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
