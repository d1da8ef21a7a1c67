"""Type stubs of the compiled core ``turb._turb`` (see the Rust docs of turb-py for the
maths). Units: ``units="ft"`` gives ft and ft/s, ``"m"`` m and m/s; rates rad/s; times s."""

from typing import Any, Optional, final

import numpy as np
import numpy.typing as npt
from typing_extensions import Self

__version__: str
__all__ = [
    "CETI_MODELS",
    "GustBatch",
    "GustConfig",
    "GustGenerator",
    "PRESETS",
    "Turbulence",
    "Vehicle",
    "WindConfig",
    "WindEnvironment",
    "__version__",
    "ade",
    "c2d",
    "ceti",
    "coherence",
    "csd",
    "field",
    "modal_field",
    "iris_ade",
    "lsim",
    "run_scenario",
    "set_max_memory",
    "vehicle",
    "welch",
    "welch_complex",
]
PRESETS: list[str]
CETI_MODELS: list[str]

_F64 = npt.NDArray[np.float64]

@final
class Turbulence:
    def __new__(
        cls,
        model: str,
        *,
        airspeed: float,
        span: float,
        spec: str = "mil-f-8785c",
        altitude: Optional[float] = None,
        w20: Optional[float] = None,
        severity: Optional[str] = None,
        exceedance: Optional[str] = None,
        sigma: Optional[float] = None,
        length: Optional[float] = None,
        units: str = "ft",
    ) -> Self: ...
    @property
    def sigma(self) -> list[float]:
        """[sigma_u, sigma_v, sigma_w], length unit / s."""
    @property
    def length(self) -> list[float]:
        """[L_u, L_v, L_w], length unit."""
    @property
    def span(self) -> float: ...
    @property
    def airspeed(self) -> float: ...
    @property
    def units(self) -> str: ...
    def spectrum(self, component: str, omega_rad_s: _F64) -> _F64:
        """One-sided temporal PSD at omega (rad/s): integral over 0..inf = sigma^2."""
    def config(
        self, *, dt: float, method: str = "zoh", seed: int = 0, signs: str = "+q-r", terms: int = 2048,
        common_noise: Optional[str] = None,
    ) -> GustConfig: ...

@final
class GustConfig:
    @property
    def dt(self) -> float: ...
    def record(self, duration: float, realization: int = 0) -> tuple[_F64, _F64, list[str]]:
        """(time s, (n, 6) gusts, names)."""
    def generator(self, realization: int = 0) -> GustGenerator: ...
    def predicted_variance(self, n_steps: Optional[int] = None) -> _F64: ...
    def statistics(self, duration: float, realization: int = 0) -> dict[str, Any]: ...
    def batch(self, lanes: int, first_realization: int = 0) -> GustBatch:
        """Realizations first .. first + lanes stepped together (state-space methods)."""
    def ensemble(
        self, n_steps: int, realizations: int, *, vehicle: Optional[Vehicle] = None,
        first_realization: int = 0, discard_steps: int = 0, lanes: int = 64,
        welch: Any = None, threads: Optional[int] = None,
    ) -> dict[str, Any]: ...

@final
class GustBatch:
    @property
    def lanes(self) -> int: ...
    def step(self) -> _F64:
        """(6, lanes): u v w p q r of every lane."""
    def fill(
        self, n: int, out: npt.NDArray[np.float64] | None = None
    ) -> npt.NDArray[np.float64]:
        """(n, 6, lanes); into `out` (C-contiguous float64 of that shape) when given."""

@final
class GustGenerator:
    def step(self) -> _F64: ...
    def fill(self, n: int) -> _F64: ...

@final
class WindConfig:
    def __new__(
        cls,
        model: str,
        *,
        span: float,
        dt: float,
        spec: str = "mil-f-8785c",
        w20: float | None = None,
        severity: str | None = None,
        exceedance: str | None = None,
        method: str = "zoh",
        seed: int = 0,
        signs: str = "+q-r",
        wind_from_deg: float = 0.0,
        mean_wind: float | None = None,
        shear: str = "none",
        flight_phase: str = "c",
        shear_exponent: float = ...,
        airspeed_floor: float | None = None,
        discrete_gusts: list[tuple[str, float, float, float]] = ...,
        units: str = "ft",
        common_noise: str | None = None,
    ) -> Self: ...
    dt: float
    units: str
    mean_wind_20ft: float
    def record(
        self,
        height: _F64,
        airspeed: _F64,
        phi: _F64,
        theta: _F64,
        psi: _F64,
        *,
        realization: int = 0,
        angles: str = "rad",
    ) -> dict[str, _F64]: ...
    def environment(
        self,
        height: float,
        airspeed: float,
        phi: float = 0.0,
        theta: float = 0.0,
        psi: float = 0.0,
        *,
        realization: int = 0,
    ) -> WindEnvironment: ...

@final
class WindEnvironment:
    steps: int
    def step(
        self, height: float, airspeed: float, phi: float = 0.0, theta: float = 0.0, psi: float = 0.0
    ) -> dict[str, _F64 | float | bool]: ...

@final
class Vehicle:
    name: str
    provenance: str
    A: _F64
    B: _F64
    C: _F64
    D: _F64
    Bt: _F64
    state_names: list[str]
    state_units: list[str]
    input_names: list[str]
    input_units: list[str]
    output_names: list[str]
    output_units: list[str]
    gust_units: list[str]
    trim: dict[str, float]
    def modes(self) -> list[tuple[str, complex]]:
        """[(mode name, eigenvalue rad/s)]."""
    def stabilize_mirror(self) -> tuple[Vehicle, _F64]:
        """(closed loop, gain K (m, n)), delta = -K x."""
    def stabilize_acah(self) -> tuple[Vehicle, _F64]:
        """(closed loop by attitude command / attitude hold, gain K (m, n)), delta = -K x."""
    def to_json(self) -> str: ...

def field(
    turbulence: Turbulence,
    points: list[tuple[str, float, float, float]],
    *,
    dt: float,
    duration: float,
    seed: int = 0,
    coherence: str = "isotropic",
    decay: float = 7.0,
    block: Optional[float] = None,
    realization: int = 0,
    common_noise: Optional[str] = None,
) -> tuple[_F64, _F64]: ...
def modal_field(
    turbulence: Turbulence,
    *,
    dt: float,
    duration: float,
    points: Optional[list[tuple[str, float, float, float]]] = None,
    rotor: Optional[tuple[float, int, float, list[float]]] = None,
    modes: int = 256,
    sweep_velocity: float = 0.0,
    seed: int = 0,
    realization: int = 0,
    common_noise: Optional[str] = None,
) -> tuple[_F64, list[str], _F64]: ...
def welch(x: _F64, options: Any) -> tuple[_F64, _F64]: ...
def csd(x: _F64, y: _F64, options: Any) -> tuple[_F64, npt.NDArray[np.complex128]]: ...
def coherence(x: _F64, y: _F64, options: Any) -> tuple[_F64, _F64]: ...
def welch_complex(kind: str, x: npt.NDArray[np.complex128], y: npt.NDArray[np.complex128], options: Any) -> tuple[_F64, npt.NDArray[np.complex128]]: ...
def c2d(a: _F64, b: _F64, c: _F64, d: _F64, dt: float, method: str = "zoh") -> tuple[_F64, _F64, _F64, _F64, float]: ...
def lsim(
    a: _F64, b: _F64, c: _F64, d: _F64, u: _F64, t: _F64, x0: Optional[_F64] = None, interp: str = "foh"
) -> tuple[_F64, _F64]: ...
def vehicle(spec: str, fidelity: Optional[str] = None) -> Vehicle: ...
def ceti(
    model: str = "uh60",
    *,
    dt: float,
    duration: float,
    sigma: Optional[float] = None,
    u0: Optional[float] = None,
    length: float = 26.83,
    alternative: bool = False,
    seed: int = 0,
    noise: str = "unit-intensity",
    common_noise: Optional[str] = None,
) -> tuple[_F64, _F64, list[str]]: ...
def ade(controls: _F64, vehicle: Vehicle, *, bt: str = "columns", weighting: str = "none") -> tuple[_F64, dict[str, Any]]: ...
def iris_ade(lon: _F64, dt: float) -> tuple[_F64, dict[str, Any]]: ...
def run_scenario(path: Any, out: Any, quick: Optional[float] = None) -> dict[str, Any]: ...
def set_max_memory(size: Optional[str] = None) -> int: ...
