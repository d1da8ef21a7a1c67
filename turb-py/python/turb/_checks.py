"""Argument checks shared by the Python layer."""

from __future__ import annotations

from typing import Any


def count(name: str, value: Any) -> int:
    """``value`` as an integer >= 0, or ``ValueError`` naming ``name``."""
    if isinstance(value, bool) or int(value) != value or value < 0:
        raise ValueError(f"{name} must be an integer >= 0, got {value}")
    return int(value)
