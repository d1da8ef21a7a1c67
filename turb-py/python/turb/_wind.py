"""The wind environment along a flight path: :class:`WindConfig` (as ``turb wind``'s
options) and the streaming :class:`WindEnvironment` of a simulator loop."""

from __future__ import annotations

from ._turb import WindConfig, WindEnvironment

__all__ = ["WindConfig", "WindEnvironment"]
