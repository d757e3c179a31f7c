"""Winds: the air's horizontal velocity against altitude.

A wind is given as it is reported: a speed and the direction it blows *from*, in degrees true
(clockwise from north). Its components in skydyn's local east-north-up frame are (the
meteorological convention; WMO, *Manual on Codes*, and FLIGHT-REFERENCE.md §1)::

    east  = -speed * sin(direction)
    north = -speed * cos(direction)

so a 270° wind (from the west) blows toward the east. Between reported levels the *components*
are interpolated linearly in altitude (interpolating speed and direction would turn a veer
through the wrong side and shrink nothing); beyond the table they are held constant.

>>> w = WindProfile.constant(10.0, 270.0)
>>> [round(c, 12) + 0.0 for c in w.at(3000.0)]
[10.0, 0.0]
>>> [round(x, 9) for x in w.report(3000.0)]
[10.0, 270.0]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ..checks import ParameterError, check_range

__all__ = ["CALM", "WindProfile", "into_mean_wind", "mean_wind", "wind_components", "wind_report"]

#: The fastest wind accepted [m/s]: above the strongest jet streams recorded (~130 m/s, 250 kt).
MAX_WIND_SPEED = 150.0


def wind_components(speed: float, direction: float) -> tuple[float, float]:
    """(east, north) [m/s] of a wind of ``speed`` [m/s] blowing from ``direction`` [deg true]."""
    theta = math.radians(direction)
    return -speed * math.sin(theta), -speed * math.cos(theta)


def wind_report(east: float, north: float) -> tuple[float, float]:
    """(speed [m/s], direction it blows from [deg true, in [0, 360)]) of a wind's components.

    A calm wind reports direction 0.
    """
    speed = math.hypot(east, north)
    if speed == 0.0:
        return 0.0, 0.0
    direction = math.degrees(math.atan2(-east, -north)) % 360.0
    if direction > 360.0 - 1e-9:  # a north wind whose east component is round-off
        direction = 0.0
    return speed, direction


@dataclass(frozen=True)
class WindProfile:
    """The wind against geometric altitude above mean sea level, as east/north components.

    Parameters
    ----------
    altitudes : sequence of float
        Geometric altitudes MSL of the levels [m], strictly increasing; one level for a wind
        that is the same at every height.
    east, north : sequence of float
        The wind's components at each level [m/s] (toward the east and toward the north).
    source : str
        Where the profile came from, for reports ("constant", a file name, a station).
    """

    altitudes: tuple[float, ...]
    east: tuple[float, ...]
    north: tuple[float, ...]
    source: str = "table"

    def __post_init__(self) -> None:
        for name in ("altitudes", "east", "north"):
            object.__setattr__(self, name, tuple(float(x) for x in getattr(self, name)))
        n = len(self.altitudes)
        if n == 0 or len(self.east) != n or len(self.north) != n:
            raise ParameterError(
                f"wind table: {n} altitudes, {len(self.east)} east and {len(self.north)} north "
                "components; give one of each per level, at least one level"
            )
        for k, z in enumerate(self.altitudes):
            check_range(f"wind altitude[{k}]", z, -1000.0, 100_000.0, "m")
            if k and z <= self.altitudes[k - 1]:
                raise ParameterError(
                    f"wind altitude[{k}] = {z:g} m is not above the level before it "
                    f"({self.altitudes[k - 1]:g} m); give the levels in increasing altitude"
                )
            speed = math.hypot(self.east[k], self.north[k])
            check_range(f"wind speed at {z:g} m", speed, 0.0, MAX_WIND_SPEED, "m/s")

    @classmethod
    def constant(cls, speed: float, direction: float) -> WindProfile:
        """The same wind at every height: ``speed`` [m/s] from ``direction`` [deg true]."""
        check_range("wind speed", speed, 0.0, MAX_WIND_SPEED, "m/s")
        check_range("wind direction", direction, 0.0, 360.0, "deg")
        east, north = wind_components(speed, direction)
        return cls((0.0,), (east,), (north,), source="constant")

    @classmethod
    def from_reports(
        cls,
        altitudes: Sequence[float],
        speeds: Sequence[float],
        directions: Sequence[float],
        source: str = "table",
    ) -> WindProfile:
        """A profile from reported levels: altitudes MSL [m], speeds [m/s], directions from [deg true]."""
        if not (len(altitudes) == len(speeds) == len(directions)):
            raise ParameterError(
                f"wind table: {len(altitudes)} altitudes, {len(speeds)} speeds and "
                f"{len(directions)} directions; give one of each per level"
            )
        east, north = [], []
        for k, (speed, direction) in enumerate(zip(speeds, directions, strict=True)):
            check_range(f"wind speed[{k}]", speed, 0.0, MAX_WIND_SPEED, "m/s")
            check_range(f"wind direction[{k}]", direction, 0.0, 360.0, "deg")
            e, n = wind_components(float(speed), float(direction))
            east.append(e)
            north.append(n)
        return cls(tuple(altitudes), tuple(east), tuple(north), source=source)

    @property
    def is_calm(self) -> bool:
        """True when every level is calm: the jump is then the vertical model exactly."""
        return all(e == 0.0 and n == 0.0 for e, n in zip(self.east, self.north, strict=True))

    def at(self, altitude: float) -> tuple[float, float]:
        """(east, north) [m/s] at ``altitude`` [m MSL]: linear in altitude, constant beyond the table."""
        z = self.altitudes
        if altitude <= z[0]:
            return self.east[0], self.north[0]
        if altitude >= z[-1]:
            return self.east[-1], self.north[-1]
        k = 0
        while z[k + 1] < altitude:
            k += 1
        w = (altitude - z[k]) / (z[k + 1] - z[k])
        return (
            self.east[k] + w * (self.east[k + 1] - self.east[k]),
            self.north[k] + w * (self.north[k + 1] - self.north[k]),
        )

    def report(self, altitude: float) -> tuple[float, float]:
        """(speed [m/s], direction from [deg true]) at ``altitude`` [m MSL]."""
        return wind_report(*self.at(altitude))

    def shifted(self, height: float) -> WindProfile:
        """The same profile with every level raised by ``height`` [m] (heights above ground → MSL)."""
        return WindProfile(tuple(z + height for z in self.altitudes), self.east, self.north, self.source)


def mean_wind(wind: WindProfile, top: float, bottom: float, samples: int = 64) -> tuple[float, float]:
    """The mean wind (east, north) [m/s] between two altitudes [m MSL], averaged over height."""
    if top <= bottom:
        return wind.at(top)
    step = (top - bottom) / samples
    points = [wind.at(bottom + (k + 0.5) * step) for k in range(samples)]
    return sum(e for e, _ in points) / samples, sum(n for _, n in points) / samples


def into_mean_wind(wind: WindProfile, top: float, bottom: float) -> float:
    """The heading into the mean wind between two altitudes [deg true, m MSL]; 0 in calm air.

    The default jump run: an aircraft flying into the upper winds.
    """
    speed, direction = wind_report(*mean_wind(wind, top, bottom))
    return round(direction, 9) % 360.0 if speed > 0.0 else 0.0


#: No wind at all.
CALM = WindProfile((0.0,), (0.0,), (0.0,), source="calm")
