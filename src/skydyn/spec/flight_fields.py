"""The horizontal fields of a jump: the wind, the aircraft, a ram-air canopy's flight and steering.

Defaults keep a jump vertical (calm air, an aircraft at rest, canopies of pure drag): the paper's
model. Headings and directions are degrees true; the pattern's heights are above the ground.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..constants import FOOT
from ..models.flight import STEERING_MODES

__all__ = ["CANOPY_KINDS", "FlightFields", "spec_metadata"]

#: How a main canopy is modelled: pure drag (the paper's; a round canopy), or a gliding ram-air wing.
CANOPY_KINDS = ("drag", "ram-air")


def spec_metadata(section: str, key: str, dimension: str | None, help: str, **extra: Any) -> dict[str, Any]:
    """A field's place in a scenario file, its dimension for unit parsing and its help."""
    return {"section": section, "key": key, "dimension": dimension, "help": help, **extra}


_m = spec_metadata


@dataclass(frozen=True)
class FlightFields:
    """The horizontal fields, in SI units (angles in degrees), with their defaults."""

    # The wind
    wind_speed: float | None = field(
        default=None, metadata=_m("wind", "speed", "speed", "a constant wind's speed [m/s] (--wind 15kt@270)")
    )
    wind_direction: float | None = field(
        default=None,
        metadata=_m("wind", "direction", "angle", "the direction the constant wind blows from [deg true]"),
    )
    wind_table: str | None = field(
        default=None,
        metadata=_m(
            "wind",
            "table",
            None,
            "CSV of winds by altitude: altitude (or height above ground), speed, direction, units in "
            "the header",
        ),
    )
    winds_aloft: str | None = field(
        default=None,
        metadata=_m("wind", "forecast", None, "an NWS winds and temperatures aloft bulletin (FB/FD text)"),
    )
    wind_station: str | None = field(
        default=None, metadata=_m("wind", "station", None, "the bulletin's station, e.g. ABQ")
    )
    forecast_temperatures: bool = field(
        default=True,
        metadata=_m(
            "wind",
            "temperatures",
            None,
            "use the bulletin's temperatures as the atmosphere's temperature offset",
        ),
    )
    wind_scale: float = field(
        default=1.0,
        metadata=_m("wind", "scale", "dimensionless", "factor on the wind's speed at every level"),
    )
    wind_veer: float = field(
        default=0.0,
        metadata=_m("wind", "veer", "angle", "turn of the wind's direction at every level [deg, clockwise]"),
    )
    # The aircraft
    aircraft_speed: float = field(
        default=0.0,
        metadata=_m(
            "aircraft",
            "airspeed",
            "speed",
            "the aircraft's true airspeed at exit [m/s] (Twin Otter about 80 kt); the jumper leaves "
            "with its velocity over the ground",
        ),
    )
    jump_run: float | None = field(
        default=None,
        metadata=_m(
            "aircraft",
            "heading",
            "angle",
            "jump-run heading [deg true]; default into the mean wind between exit and opening",
        ),
    )
    exit_east: float = field(
        default=0.0,
        metadata=_m("aircraft", "exit_east", "length", "the exit point, east of the target [m]"),
    )
    exit_north: float = field(
        default=0.0,
        metadata=_m("aircraft", "exit_north", "length", "the exit point, north of the target [m]"),
    )
    # The jumper's horizontal aerodynamics
    horizontal_drag_ratio: float = field(
        default=1.0,
        metadata=_m(
            "jumper",
            "horizontal_drag_ratio",
            "dimensionless",
            "drag area to a horizontal relative wind over the vertical one's",
        ),
    )
    jumper_lift_coefficient: float = field(
        default=0.0,
        metadata=_m(
            "jumper",
            "lift_coefficient",
            "dimensionless",
            "freefall trim lift coefficient on the area (wingsuit)",
        ),
    )
    drag_schedule: str | None = field(
        default=None,
        metadata=_m(
            "jumper",
            "drag_schedule",
            None,
            "the freefall drag area as the body changes position: 'time: 0 0.5, 8 0.14, 40 0.14, "
            "45 0.5' (seconds after exit, m^2), 'height step: 3000ft 0.5, ...' or 'speed: 40 0.5, "
            "50 0.15' (downward speed); linear between rows unless 'step'",
        ),
    )
    freefall_heading: float | None = field(
        default=None,
        metadata=_m(
            "flight",
            "freefall_heading",
            "angle",
            "a jumper with lift (wingsuit, tracking): the heading flown from exit [deg true]; "
            "default the jump run's",
        ),
    )
    freefall_plan: str | None = field(
        default=None,
        metadata=_m(
            "flight",
            "freefall_plan",
            None,
            "a jumper with lift: up to two turns in freefall, each a height above ground and the "
            "heading flown below it: '9000ft 90, 6000ft 0' (m and deg true unless given units)",
        ),
    )
    # A ram-air main
    canopy_kind: str = field(
        default="drag",
        metadata=_m(
            "canopy",
            "kind",
            None,
            "drag (pure drag, the paper's) or ram-air (a gliding wing with a polar)",
            choices=CANOPY_KINDS,
        ),
    )
    canopy_lift_coefficient: float = field(
        default=0.93,
        metadata=_m("canopy", "lift_coefficient", "dimensionless", "ram-air trim lift coefficient"),
    )
    canopy_polar: str | None = field(
        default=None,
        metadata=_m(
            "canopy",
            "polar",
            None,
            "ram-air: CSV of the main's polar, columns cl and cd (C_L rising; C_D interpolated by "
            "monotone cubic, PCHIP); default the sport polar, calibrated to 20 mph forward, 7 down",
        ),
    )
    pilot_drag_area: float = field(
        default=0.4,
        metadata=_m("canopy", "pilot_drag_area", "area", "ram-air: the pilot's drag area under canopy [m^2]"),
    )
    line_drag_area: float = field(
        default=0.5,
        metadata=_m("canopy", "line_drag_area", "area", "ram-air: the lines' drag area [m^2]"),
    )
    # Steering
    steering: str = field(
        default="pattern",
        metadata=_m("flight", "steering", None, "how a ram-air canopy is flown", choices=STEERING_MODES),
    )
    canopy_heading: float = field(
        default=0.0,
        metadata=_m("flight", "heading", "angle", "the canopy's heading for steering = heading [deg true]"),
    )
    bank: float = field(
        default=30.0, metadata=_m("flight", "bank", "angle", "the largest bank angle of turns [deg]")
    )
    turn_rate: float | None = field(
        default=None,
        metadata=_m(
            "flight",
            "turn_rate",
            "angular_rate",
            "the ram-air main's turn rate [deg/s], instead of bank: the bank that turns it at this rate "
            "in its steady turning glide halfway down the landing pattern",
        ),
    )
    pattern_downwind: float = field(
        default=1000.0 * FOOT,
        metadata=_m("flight", "downwind", "length", "height above ground of the downwind leg [m]"),
    )
    pattern_base: float = field(
        default=600.0 * FOOT,
        metadata=_m("flight", "base", "length", "height above ground of the base leg [m]"),
    )
    pattern_final: float = field(
        default=300.0 * FOOT,
        metadata=_m("flight", "final", "length", "height above ground of the final leg [m]"),
    )
    pattern_hand: str = field(
        default="left",
        metadata=_m("flight", "hand", None, "the landing pattern's turns", choices=("left", "right")),
    )
