"""Whole studies: :func:`run_scenario` (as ``turb run``) and the memory cap of the module
(:func:`set_max_memory`, as ``--max-memory``)."""

from __future__ import annotations

from ._turb import run_scenario, set_max_memory

__all__ = ["run_scenario", "set_max_memory"]
