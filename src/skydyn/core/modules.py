"""The core's modules, listed once: what the compiled namespace (:func:`skydyn.core.run.core_functions`)
and the interpreted core (:mod:`skydyn.core.interpreted`) are built from, in the order their names
are bound."""

from __future__ import annotations

import importlib
from types import ModuleType

__all__ = ["CORE_MODULES", "core_modules"]

CORE_MODULES = (
    "layout",
    "hooks",
    "air",
    "airspeed",
    "gravity",
    "drag",
    "triggers",
    "schedule",
    "flight",
    "rhs",
    "rk4",
    "events",
    "maxima",
    "phases",
    "flightplan",
    "bookkeeping",
    "segment",
    "jump",
    "drivers",
)


def core_modules() -> tuple[ModuleType, ...]:
    """The modules of :data:`CORE_MODULES`, imported."""
    package = __package__ or "skydyn.core"
    return tuple(importlib.import_module(f"{package}.{name}") for name in CORE_MODULES)
