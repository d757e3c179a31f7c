"""The horizontal side of a :class:`~skydyn.spec.JumpSpec`: its wind, aircraft, steering and ram-air main.

The wind comes from one source: a constant wind (``wind_speed`` and ``wind_direction``), a winds
table (CSV; a sounding's file with wind columns too), or an NWS winds-aloft bulletin and a
station; ``wind_scale`` and ``wind_veer`` then scale and turn it at every level (a Monte Carlo
on a forecast). Winds tables give altitudes above sea level, or heights above the ground.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..checks import ParameterError, check_range
from ..models.bodies import Canopy, Jumper
from ..models.flight import MAX_BANK, MAX_FREEFALL_TURNS, Aircraft, Steering, span_bank
from ..models.polar import SPORT_RAM_AIR, Polar, steady_turn, turn_at_rate
from ..models.schedule import DragSchedule
from ..models.wind import CALM, MAX_WIND_SPEED, WindProfile, into_mean_wind

if TYPE_CHECKING:
    from .jump import JumpSpec

__all__ = [
    "canopy_polar",
    "check_freefall_plan",
    "flying_jumper",
    "forecast_temperature_offset",
    "horizontal",
    "main_canopy",
    "parse_drag_schedule",
    "parse_freefall_plan",
    "turn_bank",
    "wind_profile",
]


def wind_profile(spec: JumpSpec) -> WindProfile:
    """The jump's wind, from its one source, scaled and turned."""
    sources = [
        name
        for name, given in (
            ("wind_speed", spec.wind_speed is not None or spec.wind_direction is not None),
            ("wind_table", spec.wind_table is not None),
            ("winds_aloft", spec.winds_aloft is not None),
        )
        if given
    ]
    if len(sources) > 1:
        raise ParameterError(f"{' and '.join(sources)} both give the wind; give one of them")
    if spec.wind_station is not None and spec.winds_aloft is None:
        raise ParameterError(f"wind_station = {spec.wind_station!r} needs winds_aloft, the bulletin it is in")
    if spec.winds_aloft is not None and spec.wind_station is None:
        raise ParameterError("winds_aloft needs wind_station, the bulletin's station to read (e.g. ABQ)")
    check_range("wind_scale", spec.wind_scale, 0.0, 10.0, "")
    check_range("wind_veer", spec.wind_veer, -360.0, 360.0, "deg")
    wind = _source(spec)
    if wind.is_calm or (spec.wind_scale == 1.0 and spec.wind_veer == 0.0):
        return wind
    turn = math.radians(spec.wind_veer)
    c, s = math.cos(turn), math.sin(turn)
    # Veering the direction it blows from by +a turns the vector it blows along clockwise by a.
    east = [spec.wind_scale * (c * e + s * n) for e, n in zip(wind.east, wind.north, strict=True)]
    north = [spec.wind_scale * (-s * e + c * n) for e, n in zip(wind.east, wind.north, strict=True)]
    for z, e, n in zip(wind.altitudes, east, north, strict=True):
        check_range(f"wind speed at {z:g} m (scaled)", math.hypot(e, n), 0.0, MAX_WIND_SPEED, "m/s")
    return WindProfile(wind.altitudes, tuple(east), tuple(north), wind.source)


def _source(spec: JumpSpec) -> WindProfile:
    if spec.wind_speed is not None or spec.wind_direction is not None:
        if spec.wind_speed is None or spec.wind_direction is None:
            given = "wind_speed" if spec.wind_speed is not None else "wind_direction"
            raise ParameterError(
                f"{given} alone does not give a wind: give wind_speed and wind_direction "
                "(--wind 15kt@270, or [wind] speed and direction)"
            )
        if spec.wind_speed == 0.0:
            return CALM
        return WindProfile.constant(spec.wind_speed, spec.wind_direction)
    if spec.wind_table is not None:
        return _table(*_stamp(spec.wind_table, "wind_table"), spec.ground_altitude)
    if spec.winds_aloft is not None:
        return _bulletin(*_stamp(spec.winds_aloft, "winds_aloft")).station(str(spec.wind_station)).wind()
    return CALM


def _stamp(path: str, field: str) -> tuple[str, int, int]:
    """(resolved path, modification time, size): a file read once per version."""
    resolved = Path(path)
    try:
        stat = resolved.stat()
    except OSError as error:
        raise ParameterError(f"{field} = {path!r} cannot be read: {error.strerror or error}") from None
    return str(resolved.resolve()), stat.st_mtime_ns, stat.st_size


@functools.lru_cache(maxsize=16)
def _table(path: str, modified: int, size: int, ground: float) -> WindProfile:
    from ..io.soundings import read_sounding_wind
    from ..io.wind_table import read_wind_table

    try:
        return read_wind_table(path, ground_altitude=ground)
    except ParameterError as error:
        try:  # a sounding's file, with its wind columns
            wind = read_sounding_wind(path)
        except ParameterError:
            raise error from None
        if wind is None:
            raise error from None
        return wind


@functools.lru_cache(maxsize=16)
def _bulletin(path: str, modified: int, size: int) -> Any:
    from ..io.winds_aloft import read_winds_aloft

    return read_winds_aloft(path)


def forecast_temperature_offset(spec: JumpSpec) -> float | None:
    """The bulletin's mean temperature offset from the standard atmosphere [K] up to the exit, when
    the jump's temperatures come from its winds-aloft bulletin; None otherwise."""
    if spec.winds_aloft is None or not spec.forecast_temperatures or spec.wind_station is None:
        return None
    if spec.atmosphere not in ("us1976", "nasa-glenn"):
        return None
    if spec.temperature_offset != 0.0:
        raise ParameterError(
            f"temperature_offset = {spec.temperature_offset:g} K and the winds-aloft bulletin's "
            "temperatures both give the day's temperature; give one (forecast_temperatures = false "
            "to use temperature_offset)"
        )
    forecast = _bulletin(*_stamp(spec.winds_aloft, "winds_aloft")).station(spec.wind_station)
    try:
        offset = forecast.temperature_offset(top=spec._msl(spec.exit_altitude))
    except ParameterError:  # no temperature forecast at or below the exit: the lowest ones
        offset = forecast.temperature_offset()
    return float(offset[0])


def jump_run_heading(spec: JumpSpec, wind: WindProfile) -> float:
    """The jump run: as given, else into the mean wind between exit and the main's opening [deg]."""
    if spec.jump_run is not None:
        return check_range("jump_run", spec.jump_run, 0.0, 360.0, "deg")
    opening = spec._msl(spec.deploy_altitude) if spec.canopy else spec.ground_altitude
    return into_mean_wind(wind, spec._msl(spec.exit_altitude), opening)


def horizontal(spec: JumpSpec) -> dict[str, Any]:
    """The Scenario's horizontal arguments: wind, aircraft, steering, exit position and target."""
    wind = wind_profile(spec)
    steering = Steering(
        mode=spec.steering,
        heading=spec.canopy_heading,
        bank=spec.bank if spec.turn_rate is None else turn_bank(spec, spec.turn_rate),
        downwind_height=spec.pattern_downwind,
        base_height=spec.pattern_base,
        final_height=spec.pattern_final,
        hand=spec.pattern_hand,
        freefall_heading=spec.freefall_heading,
        freefall_turns=() if spec.freefall_plan is None else parse_freefall_plan(spec.freefall_plan),
    )
    return {
        "wind": wind,
        "aircraft": Aircraft(spec.aircraft_speed, jump_run_heading(spec, wind)),
        "steering": steering,
        "exit_position": (spec.exit_east, spec.exit_north),
        "target": (0.0, 0.0),
    }


def turn_bank(spec: JumpSpec, turn_rate: float) -> float:
    """The largest bank [deg] that turns the ram-air main at ``turn_rate`` [deg/s].

    At the main's steady turning glide (:func:`~skydyn.models.polar.turn_at_rate`: trim C_L, the
    airspeed and path of the turn) in the air halfway down the landing pattern, where turns are
    flown (the glide the pattern's entry is computed at), a quarter turn from the command
    (:meth:`~skydyn.models.flight.Steering.from_turn_rate`).
    """
    if spec.canopy_kind != "ram-air" or not spec.canopy:
        raise ParameterError(
            f"turn_rate = {turn_rate:g} deg/s needs a ram-air main, whose steady glide sets the bank "
            "(--canopy-kind ram-air)"
        )
    main = Canopy.ram_air(
        spec.main_canopy_area(),
        canopy_polar(spec),
        spec.canopy_lift_coefficient,
        pilot_drag_area=spec.pilot_drag_area,
        line_drag_area=spec.line_drag_area,
    )
    gravity = spec.gravity_model()(spec.ground_altitude)
    weight = spec.mass * gravity
    density = float(spec.air().density(spec.ground_altitude + 0.5 * spec.pattern_downwind))

    def bank(velocity_bank: float) -> tuple[float, float]:  # the core's bank and the rate, at a turn
        turn = steady_turn(weight, density, main.lift_area, main.drag_area, velocity_bank, gravity)
        return span_bank(turn.turn_rate, turn.airspeed, turn.glide_angle, gravity), turn.turn_rate

    # The range to 0.1 deg/s, inside the exact one.
    low, high = (_rate_at(bank, 0.0) * 10.0, _rate_at(bank, MAX_BANK) * 10.0)
    low, high = math.ceil(low) / 10.0, math.floor(high) / 10.0
    if not low <= turn_rate <= high:
        raise ParameterError(
            f"turn_rate = {turn_rate:g} deg/s is outside the valid range [{low:g}, {high:g}] deg/s: "
            f"this main turns at {low:g} deg/s unbanked (steered toward its heading) and at {high:g} "
            f"deg/s at the largest bank, {MAX_BANK:g} deg"
        )
    turn = turn_at_rate(weight, density, main.lift_area, main.drag_area, turn_rate, gravity)
    return Steering.from_turn_rate(turn_rate, turn.airspeed, turn.glide_angle, gravity).bank


def _rate_at(bank: Callable[[float], tuple[float, float]], limit: float) -> float:
    """The turn rate [deg/s] at which the core's bank is ``limit`` [deg] (it rises with the turn's)."""
    low, high = 0.0, 89.0
    for _ in range(200):
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        low, high = (middle, high) if bank(middle)[0] < limit else (low, middle)
    return bank(low)[1]


def flying_jumper(spec: JumpSpec, jumper: Jumper) -> Jumper:
    """``jumper`` with the spec's horizontal drag ratio, freefall lift coefficient and drag schedule."""
    schedule = None if spec.drag_schedule is None else parse_drag_schedule(spec.drag_schedule)
    return dataclasses.replace(
        jumper,
        horizontal_drag_ratio=spec.horizontal_drag_ratio,
        lift_coefficient=spec.jumper_lift_coefficient,
        drag_schedule=schedule,
    )


def parse_drag_schedule(text: str) -> DragSchedule:
    """A drag schedule from text: ``"time: 0 0.5, 8 0.14"`` or ``"height step: 3000ft 0.5, 900m 0.14"``.

    Each row is a time [s] or a height above ground [m], then a drag area [m^2], either with a unit.
    """
    from ..io.units import parse_quantity

    head, _, body = str(text).partition(":")
    words = head.split()
    if not body.strip() or not words or words[0] not in ("time", "height", "speed") or len(words) > 2:
        raise ParameterError(
            f"drag_schedule = {text!r} is not a schedule; give 'time: 0 0.5, 8 0.14, ...' or "
            "'height step: 3000ft 0.5, 1500ft 0.14' (rows of a time or height and a drag area)"
        )
    by, transition = words[0], words[1] if len(words) == 2 else "linear"
    rows = []
    for k, entry in enumerate(body.split(",")):
        parts = _pair(entry)
        if len(parts) != 2:
            raise ParameterError(
                f"drag_schedule row {k} = {entry.strip()!r} is not 'TIME_OR_HEIGHT DRAG_AREA'"
            )
        dimension = {"time": "time", "height": "length", "speed": "speed"}[by]
        x = parse_quantity(f"drag_schedule {by}[{k}]", parts[0], dimension)
        area = parse_quantity(f"drag_schedule drag area[{k}]", parts[1], "area")
        rows.append((x, area))
    return DragSchedule(by, tuple(rows), transition)


#: A number, then a unit that may follow it after a space (``9000 ft``, ``9000ft``, ``90``).
_QUANTITY = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?:\s*[^\d\s.+-][^\s]*)?")


def _pair(entry: str) -> list[str]:
    """A row's quantities as typed: ``"9000 ft 270"`` -> ``["9000 ft", "270"]``."""
    text = entry.strip()
    found = [m.group(0) for m in _QUANTITY.finditer(text)]
    return found if "".join(found).replace(" ", "") == text.replace(" ", "") else text.split()


def parse_freefall_plan(text: str) -> tuple[tuple[float, float], ...]:
    """A freefall flight plan's turns from text: ``"9000ft 90, 6000ft 0"``, each a height above
    ground [m] and the heading flown below it [deg true], either with a unit."""
    from ..io.units import parse_quantity

    turns: list[tuple[float, float]] = []
    for k, entry in enumerate(str(text).split(",")):
        parts = _pair(entry)
        if len(parts) != 2:
            raise ParameterError(
                f"freefall_plan turn {k + 1} = {entry.strip()!r} is not 'HEIGHT HEADING'; give e.g. "
                "'9000ft 90, 6000ft 0' (a height above ground and the heading flown below it)"
            )
        height = parse_quantity(f"freefall_plan height[{k + 1}]", parts[0], "length")
        heading = parse_quantity(f"freefall_plan heading[{k + 1}]", parts[1], "angle")
        check_range(f"freefall_plan heading[{k + 1}]", heading, 0.0, 360.0, "deg")
        if turns and height >= turns[-1][0]:
            raise ParameterError(
                f"freefall_plan height[{k + 1}] = {height:g} m above ground is outside the valid range "
                f"(0, {turns[-1][0]:g}) m above ground: each turn is below the one before"
            )
        turns.append((height, heading))
    if len(turns) > MAX_FREEFALL_TURNS:
        raise ParameterError(
            f"freefall_plan = {text!r} has {len(turns)} turns: outside the valid range [1, "
            f"{MAX_FREEFALL_TURNS}] turns"
        )
    return tuple(turns)


def check_freefall_plan(spec: JumpSpec, exit_msl: float) -> None:
    """Raise if a freefall turn is not between the main's deployment and the exit (heights above
    ground): above the exit it is never flown, and below the deployment it is the canopy's to fly
    (a ram-air main's steering takes over; under a drag canopy the jumper's lift fades out)."""
    if spec.freefall_plan is None:
        return
    top = exit_msl - spec.ground_altitude
    low = spec._msl(spec.deploy_altitude) - spec.ground_altitude if spec.canopy else 0.0
    for k, (height, _) in enumerate(parse_freefall_plan(spec.freefall_plan or "")):
        if not low < height < top:
            raise ParameterError(
                f"freefall_plan height[{k + 1}] = {height:g} m above ground is outside the valid range "
                f"({low:g}, {top:g}) m above ground: a turn is flown between the exit and the main's "
                "deployment"
            )


def canopy_polar(spec: JumpSpec) -> Polar:
    """The ram-air main's polar: the table ``canopy_polar`` names, else the sport polar."""
    if spec.canopy_polar is None:
        return SPORT_RAM_AIR
    return _polar_table(*_stamp(spec.canopy_polar, "canopy_polar"))


@functools.lru_cache(maxsize=16)
def _polar_table(path: str, modified: int, size: int) -> Polar:
    from ..io.polar_table import read_polar_table

    return read_polar_table(path)


def main_canopy(spec: JumpSpec, **options: Any) -> Canopy:
    """The main: of pure drag, or a ram-air wing on its polar (a malfunctioned one drags only)."""
    area = spec.main_canopy_area()
    if spec.canopy_kind == "ram-air" and spec.main_malfunction == "none":
        polar = canopy_polar(spec)
        low, high = polar.lift_range
        trim = spec.canopy_lift_coefficient
        if not low <= trim <= high:
            table = "the sport polar" if spec.canopy_polar is None else f"polar table {spec.canopy_polar!r}"
            raise ParameterError(
                f"canopy_lift_coefficient = {trim:g} is outside the valid range [{low:g}, {high:g}]: "
                f"the trim C_L must lie inside {table}"
            )
        return Canopy.ram_air(
            area,
            polar,
            trim,
            pilot_drag_area=spec.pilot_drag_area,
            line_drag_area=spec.line_drag_area,
            **options,
        )
    return Canopy(area=area, drag_coefficient=spec.main_drag_coefficient(), **options)
