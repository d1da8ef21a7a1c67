"""CETI control histories and their gust equivalents: :func:`ceti` (as ``turb ceti``),
:func:`ade` (the ADE through a vehicle's gust matrix, as ``turb ade``) and :func:`iris_ade`
(the Iris ADE, as ``turb ade --ceti iris-plus``); :data:`CETI_MODELS`, the CETI model
names."""

from __future__ import annotations

from ._turb import CETI_MODELS, ade, ceti, iris_ade

__all__ = ["CETI_MODELS", "ade", "ceti", "iris_ade"]
