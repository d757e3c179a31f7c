"""The interpreted core: the same functions as the compiled core, run by Python, with hooks bound.

A jump with a model the core has no formula for (``PYTHON_MODEL``: a callable trigger, an
atmosphere or gravity class of one's own) cannot be compiled. It runs here instead: every
function of the core is rebuilt from its Python source into one namespace, in which the
:mod:`~skydyn.core.hooks` call that jump's models. The numbers are the compiled core's, the
speed that of Python (a few hundred times slower); the same machinery runs the whole core
uncompiled for debugging and coverage (``NUMBA_DISABLE_JIT=1`` does the same globally).
"""

from __future__ import annotations

import types
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from . import layout
from .jit import python_function
from .modules import core_modules
from .run import IntegrationError

_MODULES = core_modules()


def _is_core_function(value: Any) -> bool:
    function = python_function(value)
    return isinstance(function, types.FunctionType) and function.__module__.startswith(__package__)


def _namespace(overrides: dict[str, Callable[..., Any]]) -> dict[str, Any]:
    namespace: dict[str, Any] = {}
    functions: dict[str, Any] = {}
    for module in _MODULES:
        for name, value in vars(module).items():
            if _is_core_function(value):
                known = functions.setdefault(name, value)
                if python_function(known) is not python_function(value):  # pragma: no cover
                    raise RuntimeError(f"two core functions are named {name}")
            elif not name.startswith("__"):
                namespace.setdefault(name, value)
    for name, value in functions.items():
        source = python_function(value)
        namespace[name] = types.FunctionType(
            source.__code__, namespace, name, source.__defaults__, source.__closure__
        )
    namespace.update(overrides)
    return namespace


def model_hooks(scenario: Any) -> dict[str, Callable[..., Any]]:
    """The hooks that evaluate ``scenario``'s Python models (:mod:`skydyn.core.hooks`)."""
    from .pack import gravity_model

    atmosphere = scenario.air
    canopies: Sequence[Any] = scenario.canopies
    bound: dict[str, Callable[..., Any]] = {}
    if atmosphere.core_model().kind == layout.PYTHON_MODEL:
        bound["python_density"] = atmosphere.density_function()
        bound["python_sound"] = atmosphere.speed_of_sound_function()
    if gravity_model(scenario.gravity)[0] == layout.PYTHON_MODEL:
        bound["python_gravity"] = scenario.gravity

    def python_trigger(c: int, t: float, h: float, v: float) -> float:
        return float(canopies[c].trigger.value(t, (float(h), float(v))))

    def python_fraction(c: int, s: float) -> float:
        return float(canopies[c].inflation.fraction(float(s)))

    bound["python_trigger"] = python_trigger
    bound["python_fraction"] = python_fraction
    return bound


def interpreted_drivers(scenario: Any = None) -> types.SimpleNamespace:
    """The core's drivers (``simulate_jumps``, ``simulate_series``), interpreted, with the hooks of
    ``scenario``'s Python models bound (none without a scenario)."""
    namespace = _namespace(model_hooks(scenario) if scenario is not None else {})
    return types.SimpleNamespace(
        simulate_jumps=_quiet(namespace["simulate_jumps"]),
        simulate_series=_quiet(namespace["simulate_series"]),
    )


def interpreted_core(scenario: Any = None) -> types.SimpleNamespace:
    """Every function of the core, interpreted, with ``scenario``'s Python models' hooks bound."""
    namespace = _namespace(model_hooks(scenario) if scenario is not None else {})
    return types.SimpleNamespace(**{n: v for n, v in namespace.items() if isinstance(v, types.FunctionType)})


def _quiet(function: Callable[..., Any]) -> Callable[..., Any]:
    """``function`` with numpy's floating-point warnings off: compiled, the core gets inf and NaN
    silently (``error_model="numpy"``) and reports them by its status codes. Python's own floats
    raise instead where compiled code would get inf or NaN; that is reported as the compiled
    core reports a non-finite solution."""

    def quiet(*args: Any) -> Any:
        with np.errstate(all="ignore"):
            try:
                return function(*args)
            except (OverflowError, ZeroDivisionError) as error:
                raise IntegrationError(f"the solution became non-finite ({error})") from None

    return quiet
