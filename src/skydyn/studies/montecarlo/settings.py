"""A scenario file's ``[montecarlo]`` table: its distributions, samples, seed and thresholds.

The table declares the study::

    [montecarlo]
    samples = 100000
    seed = 1
    thresholds = { impact_speed = "7 m/s", peak_deceleration_g = 6 }
    mass = { distribution = "normal", mean = "190 lb", sd = "10 lb" }
    deploy_altitude = { distribution = "truncnormal", mean = "3000 ft", sd = "200 ft", low = "2000 ft" }
    canopy_area = { distribution = "choice", values = ["150 sqft", "170 sqft", "190 sqft"] }
    wind_levels = { speed_sd = "5 kt", direction_sd = 20 }

``wind_levels`` varies a winds table's or a bulletin's every level (:mod:`.wind_levels`).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ...checks import ParameterError, as_float, shown_number
from ...io.scenario_file import in_units, read_value
from ...io.units import parse_quantity
from ...results import STANDARD_GRAVITY
from ...spec import FIELDS
from .distributions import DISTRIBUTIONS, Distribution, suggest
from .outputs import OUTPUTS
from .wind_levels import WindLevels, parse_wind_levels

__all__ = ["MAX_SAMPLES", "MonteCarloSettings", "parse_montecarlo", "parse_threshold"]

#: The most samples a study takes: the summary table holds about 201 bytes a sample, and the
#: columns gathered from it as much again, so 10 million samples need some 4 GB of memory; more
#: would exhaust a workstation (and run for hours) before printing anything.
MAX_SAMPLES = 10_000_000

_IN_G = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*g?\s*$")


@dataclass(frozen=True)
class MonteCarloSettings:
    """A ``[montecarlo]`` table, parsed: the distributions, and samples, seed and thresholds if given."""

    distributions: tuple[Distribution, ...]
    samples: int | None = None
    seed: int | None = None
    thresholds: Mapping[str, float] = field(default_factory=dict)
    wind_levels: WindLevels | None = None


def _shown_list(values: Sequence[Any]) -> str:
    return "[" + ", ".join(shown_number(v) for v in values) + "]"


def _kind(where: str, table: Mapping[str, Any]) -> str:
    """The table's distribution, checked to be known and to take each of the table's keys."""
    kind = table.get("distribution")
    if not isinstance(kind, str) or kind not in DISTRIBUTIONS:
        close = (
            difflib.get_close_matches(kind, list(DISTRIBUTIONS), n=1, cutoff=0.5)
            if isinstance(kind, str)
            else []
        )
        hint = f"; did you mean {close[0]!r}?" if close else ""
        what = "" if isinstance(kind, str) or kind is None else " (a name in quotes, not a list or table)"
        raise ParameterError(
            f"{where}.distribution = {shown_number(kind)} is not one of: "
            f"{', '.join(DISTRIBUTIONS)}{what}{hint}"
        )
    allowed = DISTRIBUTIONS[kind]
    for key in table:
        if key != "distribution" and key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else f"; a {kind} takes: {', '.join(allowed)}"
            raise ParameterError(f"unknown key {where}.{key}{hint}")
    return kind


def _choice(name: str, table: Mapping[str, Any], system: str) -> Distribution:
    """A ``"choice"`` from its table: values with units (bare in ``system``'s), plain weights."""
    where = f"montecarlo.{name}"
    values = table.get("values")
    if not isinstance(values, list) or not values:
        raise ParameterError(f'{where}.values must be a list of values, e.g. ["150 sqft", "170 sqft"]')
    weights = table.get("weights", [])
    if not isinstance(weights, list):
        raise ParameterError(f"{where}.weights must be a list of numbers")
    read = [read_value(FIELDS[name], v, f"{where}.values", system) for v in values]
    numbers = []
    for weight in weights:
        if isinstance(weight, bool) or not isinstance(weight, int | float):
            raise ParameterError(f"{where}.weights = {_shown_list(weights)} must be numbers")
        numbers.append(as_float(f"{where}.weights", weight, "the valid range [0, 1.8e308]"))
    return Distribution.choice(name, read, numbers)


def _distribution(name: str, table: Any, system: str = "si") -> Distribution:
    """A :class:`Distribution` from its scenario-file table (values with units; bare in ``system``'s)."""
    where = f"montecarlo.{name}"
    if name not in FIELDS or FIELDS[name].dimension is None:
        raise ParameterError(f"{where}: {name!r} is not a numeric parameter" + suggest(name))
    if not isinstance(table, Mapping):
        raise ParameterError(f'{where} = {table!r} must be a table, e.g. {{ distribution = "normal", ... }}')
    spec_field = FIELDS[name]
    kind = _kind(where, table)
    if kind == "choice":
        return _choice(name, table, system)

    def need(key: str) -> Any:
        if key not in table:
            raise ParameterError(f"{where}: a {kind} distribution needs {key}")
        return table[key]

    def quantity(key: str) -> float:
        # Values in the field's own units; the spread of an offset-free unit scales like the value.
        return float(read_value(spec_field, need(key), f"{where}.{key}", system))

    def number(key: str) -> float:
        value = need(key)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ParameterError(f"{where}.{key} = {shown_number(value)} must be a plain number (of ln x)")
        return as_float(f"{where}.{key}", value)

    if kind == "normal":
        return Distribution.normal(name, quantity("mean"), quantity("sd"))
    if kind == "truncnormal":
        return Distribution.truncnormal(
            name,
            quantity("mean"),
            quantity("sd"),
            quantity("low") if "low" in table else None,
            quantity("high") if "high" in table else None,
        )
    if kind == "uniform":
        return Distribution.uniform(name, quantity("low"), quantity("high"))
    if kind == "triangular":
        return Distribution.triangular(name, quantity("low"), quantity("mode"), quantity("high"))
    if "median" in table or "sigma" in table:
        if "mean" in table or "sd" in table:
            raise ParameterError(f"{where}: give a lognormal median and sigma, or mean and sd, not both")
        return Distribution.lognormal(name, quantity("median"), number("sigma"))
    return Distribution.lognormal_mean_sd(name, quantity("mean"), quantity("sd"))


def parse_threshold(name: str, value: Any, system: str = "si") -> float:
    """A threshold in the outcome's SI unit (g for the deceleration): a number, or text with a unit."""
    if name not in OUTPUTS:
        close = difflib.get_close_matches(name, list(OUTPUTS), n=1, cutoff=0.5)
        hint = f"; did you mean {close[0]!r}?" if close else f"; choose one of: {', '.join(OUTPUTS)}"
        raise ParameterError(f"threshold {name!r} is not a Monte Carlo outcome{hint}")
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise ParameterError(f"threshold {name} = {value!r} must be a number, with or without a unit")
    dimension = OUTPUTS[name]
    if dimension is None:
        # A number of g ("6", "6 g"), or an acceleration in another unit ("60 m/s^2"), in g.
        in_g = _IN_G.match(value) if isinstance(value, str) else None
        if not isinstance(value, str) or in_g:
            number = as_float(f"threshold {name}", in_g.group(1) if in_g else value)
        else:
            number = parse_quantity(f"threshold {name}", value, "acceleration") / STANDARD_GRAVITY
    else:
        where = f"threshold {name}"
        number = parse_quantity(
            where,
            in_units(as_float(where, value) if isinstance(value, int) else value, dimension, system),
            dimension,
        )
    if not math.isfinite(number):
        raise ParameterError(f"threshold {name} = {shown_number(value)} is not a finite number")
    return number


def _whole(name: str, value: Any, low: int) -> int:
    high = MAX_SAMPLES if name == "samples" else 2**64 - 1  # a seed: numpy's SeedSequence takes any
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        shown = shown_number(value)
        bounds = f"in [{low}, {high}]" if name == "samples" else f">= {low} and < 2^64"
        raise ParameterError(f"montecarlo.{name} = {shown} must be a whole number {bounds}")
    return value


def parse_montecarlo(table: Mapping[str, Any], system: str = "si") -> MonteCarloSettings:
    """Parse a scenario file's ``[montecarlo]`` table (see the module docstring).

    Keys are ``samples``, ``seed``, ``thresholds`` (outcome -> value, units allowed),
    ``wind_levels`` (:func:`~.wind_levels.parse_wind_levels`) and one table per varied
    :class:`~skydyn.spec.JumpSpec` field; bare numbers are in the units of
    ``system`` (the file's ``units``). Unknown names are one-line
    :class:`~skydyn.checks.ParameterError` s suggesting the nearest valid one.
    """
    distributions = []
    thresholds: dict[str, float] = {}
    samples = seed = None
    wind_levels = None
    for name, value in table.items():
        if name == "wind_levels":
            wind_levels = parse_wind_levels(value, system)
        elif name == "samples":
            samples = _whole(name, value, 1)
        elif name == "seed":
            seed = _whole(name, value, 0)
        elif name == "thresholds":
            if not isinstance(value, Mapping):
                raise ParameterError(f"montecarlo.thresholds = {value!r} must be a table of outcome = value")
            thresholds.update({k: parse_threshold(k, v, system) for k, v in value.items()})
        elif name in FIELDS and FIELDS[name].dimension is None:
            raise ParameterError(
                f"montecarlo.{name}: {name!r} is not a numeric parameter; only numbers can be sampled"
                + suggest(name)
            )
        elif name not in FIELDS:
            raise ParameterError(f"unknown key montecarlo.{name}" + suggest(name))
        else:
            distributions.append(_distribution(name, value, system))
    return MonteCarloSettings(tuple(distributions), samples, seed, thresholds, wind_levels)
