"""Winds drawn level by level: a forecast's or a winds table's speed and direction, each with an error.

A ``[montecarlo]`` table's ``wind_levels`` varies the jump's wind profile at each of its levels::

    wind_levels = { speed_sd = "5 kt", direction_sd = 20, correlation_length = "3000 ft" }

The model. At level k, with the profile's (forecast) speed s_k and direction theta_k, a sample
flies in the wind of speed s_k + ds_k from theta_k + dtheta_k, where ds_k and dtheta_k are normal
with mean 0 and the standard deviations ``speed_sd`` and ``direction_sd``, drawn for every sample
and level (FLIGHT-REFERENCE.md §1: a forecast gives each level's speed and direction). A drawn
speed below zero is a wind of |s_k + ds_k| from the opposite direction: the vector is
(s_k + ds_k) along theta_k + dtheta_k, so the speed's error stays a normal along the forecast's
direction and the speed itself a folded normal, rather than a mass of calm samples. A calm level
has no direction to err from: its wind blows |ds_k| from a direction drawn uniformly (light and
variable). Between levels the components are interpolated as for any profile
(:class:`skydyn.models.wind.WindProfile`).

The levels' errors are independent by default. With ``correlation_length`` L they are correlated
in height, corr(ds_i, ds_j) = corr(dtheta_i, dtheta_j) = exp(-|z_i - z_j| / L) (a first-order Markov
process in height: a stated model, not one fitted to forecast errors), drawn as standard normals
times the Cholesky factor of that matrix; the speed's and the direction's errors stay independent
of each other. A very long L shifts every level by the same error (as ``wind_scale`` and
``wind_veer`` do, but in knots and degrees).

The forecast is what the jump is planned on: the default jump run, into the mean wind, and a
bulletin's temperatures come from it; the errors are the wind the sample meets.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...checks import ParameterError, check_range, shown_number
from ...models.wind import MAX_WIND_SPEED, WindProfile, wind_report
from .distributions import TAIL_SDS

__all__ = ["WIND_LEVEL_KEYS", "WindLevels", "parse_wind_levels"]

#: The keys of a ``wind_levels`` table.
WIND_LEVEL_KEYS = ("speed_sd", "direction_sd", "correlation_length")


@dataclass(frozen=True)
class WindLevels:
    """Errors on each level of a wind profile (see the module docstring).

    Parameters
    ----------
    speed_sd : float
        Standard deviation of each level's speed error [m/s], in [0, 50].
    direction_sd : float
        Standard deviation of each level's direction error [deg], in [0, 180].
    correlation_length : float, optional
        The height over which the levels' errors decorrelate by 1/e [m], in (0, 1e5]; default
        none: independent levels.
    """

    speed_sd: float = 0.0
    direction_sd: float = 0.0
    correlation_length: float | None = None

    def __post_init__(self) -> None:
        check_range("montecarlo.wind_levels.speed_sd", self.speed_sd, 0.0, 50.0, "m/s")
        check_range("montecarlo.wind_levels.direction_sd", self.direction_sd, 0.0, 180.0, "deg")
        if self.correlation_length is not None:
            check_range(
                "montecarlo.wind_levels.correlation_length",
                self.correlation_length,
                0.0,
                1e5,
                "m",
                low_open=True,
            )

    def check(self, profile: WindProfile, given: bool) -> None:
        """Raise unless ``profile`` has levels to vary (``given``: from a table or a bulletin), and no
        level can be drawn above the fastest wind accepted (:data:`TAIL_SDS` sd out)."""
        if not given:
            raise ParameterError(
                "montecarlo.wind_levels needs a wind profile with levels: a winds table (wind_table, "
                "--wind-table) or a winds-aloft bulletin (winds_aloft and wind_station); vary a "
                "constant wind with wind_speed and wind_direction distributions"
            )
        top = max(math.hypot(e, n) for e, n in zip(profile.east, profile.north, strict=True))
        if top + TAIL_SDS * self.speed_sd > MAX_WIND_SPEED:
            raise ParameterError(
                f"montecarlo.wind_levels.speed_sd = {self.speed_sd:.6g} m/s can draw a wind of "
                f"{top + TAIL_SDS * self.speed_sd:.4g} m/s ({TAIL_SDS:g} sd above the profile's fastest, "
                f"{top:.4g} m/s), outside the valid range [0, {MAX_WIND_SPEED:g}] m/s"
            )

    def draw(
        self, generator: np.random.Generator, size: int, profile: WindProfile
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """``size`` samples of every level's errors: (speed [m/s], direction [deg], calm levels'
        directions [deg, uniform]), each of shape (size, levels), drawn in that order."""
        n = len(profile.altitudes)
        speed = generator.standard_normal((size, n))
        direction = generator.standard_normal((size, n))
        calm = generator.uniform(0.0, 360.0, (size, n))
        if self.correlation_length is not None and n > 1:
            z = np.asarray(profile.altitudes)
            factor = np.linalg.cholesky(np.exp(-np.abs(z[:, None] - z[None, :]) / self.correlation_length))
            speed, direction = speed @ factor.T, direction @ factor.T
        return self.speed_sd * speed, self.direction_sd * direction, calm

    def applied(
        self,
        profile: WindProfile,
        speed_error: NDArray[np.float64],
        direction_error: NDArray[np.float64],
        calm_direction: NDArray[np.float64],
    ) -> WindProfile:
        """``profile`` with one sample's errors (one row of :meth:`draw`'s arrays) at its levels.

        A level whose errors are both zero keeps its wind to the bit.
        """
        east, north = list(profile.east), list(profile.north)
        for k, (e, n) in enumerate(zip(profile.east, profile.north, strict=True)):
            ds, dtheta = float(speed_error[k]), float(direction_error[k])
            if ds == 0.0 and dtheta == 0.0:
                continue
            speed = math.hypot(e, n)
            if speed == 0.0:  # light and variable: |ds| from a direction drawn uniformly
                theta = math.radians(float(calm_direction[k]))
                east[k], north[k] = -abs(ds) * math.sin(theta), -abs(ds) * math.cos(theta)
                continue
            # (s + ds) along the direction turned by dtheta: veering the direction it blows from
            # by +a turns the vector it blows along clockwise by a.
            scale = 1.0 + ds / speed
            c, s = math.cos(math.radians(dtheta)), math.sin(math.radians(dtheta))
            east[k], north[k] = scale * (c * e + s * n), scale * (-s * e + c * n)
        return WindProfile(profile.altitudes, tuple(east), tuple(north), profile.source)


def level_reports(profile: WindProfile) -> tuple[list[float], list[float]]:
    """Each level's (speeds [m/s], directions from [deg true]) of ``profile``."""
    reports = [wind_report(e, n) for e, n in zip(profile.east, profile.north, strict=True)]
    return [r[0] for r in reports], [r[1] for r in reports]


def parse_wind_levels(table: Any, system: str = "si") -> WindLevels:
    """``montecarlo.wind_levels`` from its scenario-file table: ``speed_sd`` a speed (bare in
    ``system``'s units), ``direction_sd`` an angle (bare in degrees), ``correlation_length`` a length."""
    from ...io.scenario_file import in_units
    from ...io.units import parse_quantity

    where = "montecarlo.wind_levels"
    if not isinstance(table, Mapping):
        raise ParameterError(
            f'{where} = {table!r} must be a table, e.g. {{ speed_sd = "5 kt", direction_sd = 20 }}'
        )
    for key in table:
        if key not in WIND_LEVEL_KEYS:
            close = difflib.get_close_matches(key, WIND_LEVEL_KEYS, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else f"; it takes: {', '.join(WIND_LEVEL_KEYS)}"
            raise ParameterError(f"unknown key {where}.{key}{hint}")

    def quantity(key: str, dimension: str) -> float:
        value = table[key]
        if isinstance(value, bool) or not isinstance(value, int | float | str):
            raise ParameterError(
                f"{where}.{key} = {shown_number(value)} must be a number, with or without a unit"
            )
        return parse_quantity(f"{where}.{key}", in_units(value, dimension, system), dimension)

    speed = quantity("speed_sd", "speed") if "speed_sd" in table else 0.0
    direction = quantity("direction_sd", "angle") if "direction_sd" in table else 0.0
    length = quantity("correlation_length", "length") if "correlation_length" in table else None
    levels = WindLevels(speed, direction, length)
    if speed == 0.0 and direction == 0.0:
        raise ParameterError(
            f"{where}: speed_sd and direction_sd are both 0, so the winds would not vary; give a "
            'spread, e.g. { speed_sd = "5 kt", direction_sd = 20 }, or leave wind_levels out'
        )
    return levels
