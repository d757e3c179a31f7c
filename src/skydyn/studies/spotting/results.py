"""The spot of a load as results: each group's place, the lights and the warnings (SI units)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ...models.wind import WindProfile
from .flights import KindFlight, unit
from .groups import Group

__all__ = ["GroupSpot", "SpotPlan", "SpotWarning"]


@dataclass(frozen=True)
class SpotWarning:
    """A warning for the jumpmaster: a code, its message, the group (0-based) it is about."""

    code: str
    message: str
    group: int | None = None


@dataclass(frozen=True)
class GroupSpot:
    """One group's place in the plan (positions [m] east and north of the target)."""

    group: Group
    flight: KindFlight
    exit_distance: float
    """The exit point's distance along the jump run from abeam the target [m]."""
    exit_time: float
    """Seconds after the green light [s]."""
    exit_point: tuple[float, float]
    opening_point: tuple[float, float]
    reach_margin: float
    """How far inside its reachable area the target is from this exit [m]; negative: short."""
    reaches: bool
    """Whether the reach margin is at least the plan's margin."""
    window: tuple[float, float] | None
    """The exit distances from which the group reaches the target with the margin [m]; None: none."""
    interval: float | None
    """Seconds after the previous group's exit [s]; None for the first."""
    separation: float | None
    """The separation at opening required from the previous group [m]."""
    relative_speed: float | None
    """The aircraft's ground speed less the previous group's canopy's along the run [m/s]."""


@dataclass(frozen=True)
class SpotPlan:
    """The spot of a load."""

    jump_run: float
    """The jump run's ground track [deg true]."""
    aircraft_heading: float
    """The aircraft's heading on it, crabbed into the wind [deg true]."""
    ground_speed: float
    """The aircraft's ground speed on the run [m/s]."""
    offset: float
    """The jump run's offset to the right of the target [m]."""
    green_light: float | None
    """The first exit distance from which every group reaches the target [m]; None: no such point."""
    red_light: float | None
    """The last such exit distance [m]."""
    groups: tuple[GroupSpot, ...]
    warnings: tuple[SpotWarning, ...]
    wind: WindProfile
    exit_altitude: float
    ground_altitude: float
    margin: float
    arrival_height: float
    flying_side: str = "left"
    """The side of the run the flying groups' patterns lie on."""

    def point(self, distance: float) -> tuple[float, float]:
        """The point ``distance`` [m] along the jump run, east and north of the target [m]."""
        d = unit(self.jump_run)
        return distance * d[0] + self.offset * d[1], distance * d[1] - self.offset * d[0]

    def to_dict(self) -> dict[str, Any]:
        """The plan as JSON data, in SI units (m, s, m/s, deg)."""
        return {
            "jump_run": self.jump_run,
            "aircraft_heading": self.aircraft_heading,
            "ground_speed": self.ground_speed,
            "offset": self.offset,
            "exit_altitude": self.exit_altitude,
            "ground_altitude": self.ground_altitude,
            "green_light": self.green_light,
            "red_light": self.red_light,
            "margin": self.margin,
            "arrival_height": self.arrival_height,
            "flying_side": self.flying_side,
            "groups": [_group_dict(g) for g in self.groups],
            "warnings": [{"code": w.code, "message": w.message, "group": w.group} for w in self.warnings],
        }


def _group_dict(spot: GroupSpot) -> dict[str, Any]:
    flight = spot.flight
    return {
        "kind": spot.group.kind.name,
        "count": spot.group.count,
        "exit_distance": spot.exit_distance,
        "exit_time": spot.exit_time,
        "exit_east": spot.exit_point[0],
        "exit_north": spot.exit_point[1],
        "opening_east": spot.opening_point[0],
        "opening_north": spot.opening_point[1],
        "opening_time": flight.opening_time,
        "opening_altitude": flight.opening_altitude,
        "freefall_drift": math.hypot(*flight.opening),
        "freefall_heading": flight.freefall_heading,
        "freefall_turns": [{"height": h, "heading": heading} for h, heading in flight.freefall_turns],
        "reach_margin": spot.reach_margin,
        "reaches": spot.reaches,
        "window": list(spot.window) if spot.window else None,
        "interval": spot.interval,
        "separation": spot.separation,
        "relative_speed": spot.relative_speed,
    }
