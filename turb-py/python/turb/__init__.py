"""turb: atmospheric turbulence for rotorcraft and UAM flight simulation.

MIL-F-8785C / MIL-HDBK-1797 Dryden and von Karman turbulence (records, streams, spectra,
predicted variances, correlated fields over many points), spectral analysis and LTI with SciPy's names, defaults and layouts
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

from . import _turb
from ._ceti_ade import CETI_MODELS, ade, ceti, iris_ade
from ._ensemble import ensemble
from ._field import field, modal_field
from ._gusts import GustGenerator, gust, gust_config, turbulence
from ._lti import c2d, lsim
from ._spectra import coherence, csd, predicted_variance, spectrum, welch
from ._study import run_scenario, set_max_memory
from ._turb import GustBatch, GustConfig, Turbulence
from ._vehicles import PRESETS, Vehicle, vehicle
from ._wind import WindConfig, WindEnvironment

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
    "field",
    "modal_field",
    "spectrum",
    "predicted_variance",
    "welch",
    "csd",
    "coherence",
    "c2d",
    "lsim",
    "vehicle",
    "PRESETS",
    "ceti",
    "ade",
    "iris_ade",
    "CETI_MODELS",
    "run_scenario",
    "set_max_memory",
    "sweep",
]

__version__: str = _turb.__version__

from . import sweep  # noqa: E402  (after the names it uses)
