"""Type stubs of ``turb`` (docstrings and units in ``__init__.py``)."""

from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

from . import sweep as sweep
from ._turb import GustBatch as GustBatch
from ._turb import GustConfig as GustConfig
from ._turb import Turbulence as Turbulence
from ._turb import Vehicle as Vehicle
from ._turb import WindConfig as WindConfig
from ._turb import WindEnvironment as WindEnvironment
from ._turb import ade as ade
from ._turb import ceti as ceti
from ._turb import iris_ade as iris_ade
from ._turb import run_scenario as run_scenario
from ._turb import set_max_memory as set_max_memory
from ._turb import vehicle as vehicle

__version__: str
F64 = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

def turbulence(model: str, *, airspeed: float, span: float, **description: Any) -> Turbulence: ...
def gust_config(
    model: str, *, airspeed: float, span: float, dt: float, method: str = ..., seed: int = ...,
    signs: str = ..., terms: int = ..., common_noise: Optional[str] = ..., **description: Any
) -> GustConfig: ...
def gust(
    model: str, *, airspeed: float, span: float, dt: float, duration: float, method: str = ...,
    seed: int = ..., signs: str = ..., terms: int = ..., realization: int = ...,
    common_noise: Optional[str] = ..., **description: Any
) -> tuple[F64, F64, list[str]]: ...

class GustGenerator:
    def __init__(self, model: str, *, realization: int = ..., **options: Any) -> None: ...
    @classmethod
    def from_config(cls, config: GustConfig, realization: int = ...) -> GustGenerator: ...
    def step(self) -> F64: ...
    def fill(self, n: int) -> F64: ...

def spectrum(component: str, omega: ArrayLike, model: str, *, airspeed: float, span: float, **description: Any) -> F64: ...
def predicted_variance(
    model: str, *, airspeed: float, span: float, dt: float, method: str = ..., n_steps: Optional[int] = ..., **options: Any
) -> F64: ...
def welch(
    x: ArrayLike, fs: float = ..., window: str = ..., nperseg: Optional[int] = ..., noverlap: Optional[int] = ...,
    nfft: Optional[int] = ..., detrend: Union[str, bool] = ..., return_onesided: bool = ..., scaling: str = ...,
    axis: int = ..., average: str = ...
) -> tuple[F64, F64]: ...
def csd(
    x: ArrayLike, y: ArrayLike, fs: float = ..., window: str = ..., nperseg: Optional[int] = ...,
    noverlap: Optional[int] = ..., nfft: Optional[int] = ..., detrend: Union[str, bool] = ...,
    return_onesided: bool = ..., scaling: str = ..., axis: int = ..., average: str = ...
) -> tuple[F64, npt.NDArray[np.complex128]]: ...
def coherence(
    x: ArrayLike, y: ArrayLike, fs: float = ..., window: str = ..., nperseg: Optional[int] = ...,
    noverlap: Optional[int] = ..., nfft: Optional[int] = ..., detrend: Union[str, bool] = ..., axis: int = ...
) -> tuple[F64, F64]: ...
def c2d(A: ArrayLike, B: ArrayLike, C: ArrayLike, D: ArrayLike, dt: float, method: str = ...) -> tuple[F64, F64, F64, F64, float]: ...
def lsim(system: tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike], U: Any, T: ArrayLike, X0: Optional[ArrayLike] = ..., interp: bool = ...) -> tuple[F64, F64, F64]: ...

def ensemble(
    config: GustConfig, n_steps: int, realizations: int, *, vehicle: Optional[Vehicle] = ...,
    first_realization: int = ..., discard_steps: int = ..., lanes: int = ...,
    threads: Optional[int] = ..., nperseg: Optional[int] = ..., window: str = ...,
    noverlap: Optional[int] = ..., nfft: Optional[int] = ..., detrend: Union[str, bool] = ...,
) -> dict[str, Any]: ...
