"""Vehicles: :func:`vehicle` (a preset at a fidelity level, or a model file, as ``turb
vehicle``) and :class:`Vehicle` (A, B, C, D and the gust matrix Bt with names and units);
:data:`PRESETS`, the preset names."""

from __future__ import annotations

from ._turb import PRESETS, Vehicle, vehicle

__all__ = ["PRESETS", "Vehicle", "vehicle"]
