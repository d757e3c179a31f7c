"""A readable text summary of a jump: events with time, altitude and speed; maxima; impact."""

from __future__ import annotations

import math
import textwrap
from collections.abc import Sequence
from typing import Any

from .constants import FOOT, POUND_FORCE
from .io.units import format_quantity, unit_label
from .models.triggers import AadTrigger, AltitudeTrigger, SpeedTrigger, TimeTrigger
from .results import JumpResult

__all__ = ["summary_text"]

# Enough digits to recognise what was typed (13500 ft, 86.18 kg, 53.64 m/s).
_ECHO_DIGITS = {"mass": 2, "speed": 2, "area": 3, "temperature_difference": 2}

POUND_PER_SQUARE_FOOT = 4.882427636  # kg/m^2 in 1 lb/ft^2 (0.45359237 / 0.3048^2)


def _joined(parts: Sequence[str], width: int = 80) -> list[str]:
    """``parts`` joined by commas into lines of at most ``width`` columns, broken between parts."""
    lines = [parts[0]]
    for part in parts[1:]:
        if len(lines[-1]) + 2 + len(part) + 1 > width:
            lines[-1] += ","
            lines.append("  " + part)
        else:
            lines[-1] += ", " + part
    return lines


def _when(trigger: Any, ground: float, system: str) -> str:
    """When a canopy deploys, in ``system`` units (an AAD's height above the ground)."""
    if isinstance(trigger, AltitudeTrigger):
        return f"at {format_quantity(trigger.altitude, 'length', system)}"
    if isinstance(trigger, AadTrigger):
        return (
            f"by AAD below {format_quantity(trigger.altitude - ground, 'length', system)} above ground "
            f"while faster than {format_quantity(trigger.speed, 'speed', system)}"
        )
    if isinstance(trigger, SpeedTrigger):
        return f"on reaching {format_quantity(trigger.speed, 'speed', system)}"
    if isinstance(trigger, TimeTrigger):
        return f"{trigger.time:g} s after exit"
    return str(trigger.describe())


def summary_text(
    result: JumpResult,
    system: str = "si",
    inputs: Sequence[tuple[str, float, str]] = (),
    notes: Sequence[str] = (),
) -> str:
    """The summary of ``result`` as an aligned table, in ``system`` units (``"si"`` or ``"imperial"``).

    Altitudes are above sea level; a second column gives the height above
    ground when the ground is not at sea level. ``inputs`` are the values the user typed, as
    (input as typed, SI value, dimension): each is echoed with its unit, so that a number read
    in the wrong unit shows at once. ``notes`` are lines said of the canopies (a main's
    malfunction, :meth:`skydyn.spec.JumpSpec.malfunction_text`). A canopy deployed that releases
    the main (a reserve after a cutaway) is listed with a ``cut away main`` event at its deployment.
    """
    s = result.summary
    scenario = result.scenario
    ground = scenario.ground_altitude
    show_height = ground != 0.0
    length, speed = unit_label("length", system), unit_label("speed", system)

    def q(value: float | None, dimension: str) -> str:
        if value is None:
            return "—"
        digits = 2 if dimension == "speed" else None
        return format_quantity(value, dimension, system, digits).rsplit(" ", 1)[0]

    # Widths that keep a row, its note included, within 80 columns.
    header = f"  {'event':<20}{'time [s]':>9}  {'altitude [' + length + ']':>13}"
    if show_height:
        header += f"  {'height [' + length + ']':>11}"
    header += f"  {'speed [' + speed + ']':>11}"
    rows: list[tuple[float, int, str]] = []

    def row(label: str, time: float | None, altitude: float | None, v: float | None, extra: str = "") -> None:
        line = f"  {label:<20}{q(time, 'time'):>9}  {q(altitude, 'length'):>13}"
        if show_height:
            line += f"  {q(None if altitude is None else altitude - ground, 'length'):>11}"
        # In time order; an event without a time (none here) last, ties in the order given.
        rows.append(
            (math.inf if time is None else time, len(rows), line + f"  {q(v, 'speed'):>11}  {extra}".rstrip())
        )

    def state_at(time: float) -> tuple[float, float]:
        k = int(abs(result.time - time).argmin())
        return float(result.altitude[k]), float(result.speed[k])

    row("exit", 0.0, scenario.exit_altitude, scenario.exit_speed)
    if s.mach1_time is not None:
        row("Mach 1", s.mach1_time, s.mach1_altitude, state_at(s.mach1_time)[1])
    row("max speed", s.max_speed_time, s.max_speed_altitude, s.max_speed)
    deployed = {deployment.canopy.name for deployment in result.deployments}
    for deployment in result.deployments:
        if deployment.canopy.releases == "main" and "main" in deployed:
            row("cut away main", deployment.time, deployment.altitude, deployment.speed)
        row(f"deploy {deployment.canopy.name}", deployment.time, deployment.altitude, deployment.speed)
        if deployment.line_stretch_time <= s.final_time:
            label = (
                "  line stretch"
                if len(result.deployments) == 1
                else f"{deployment.canopy.name} line stretch"[-20:]
            )
            row(label, deployment.line_stretch_time, *state_at(deployment.line_stretch_time))
    if s.peak_deceleration_time is not None and s.peak_deceleration_g is not None:
        row(
            "peak deceleration",
            s.peak_deceleration_time,
            *state_at(s.peak_deceleration_time),
            f"{s.peak_deceleration_g:.2f} g",
        )
    if s.status == "landed":
        row("landing", s.landing_time, s.final_altitude, s.impact_speed)
    else:
        row("time limit", s.final_time, s.final_altitude, s.final_speed, "(not landed)")

    lines = _described(result, system, inputs, notes)
    lines += ["", header, *(text for _, _, text in sorted(rows)), ""]
    if s.max_mach >= 0.3:  # here, not in the table, to keep the table within 80 columns
        mach = f"  max speed Mach {s.max_mach:.2f}"
        if s.mach1_time is not None:
            mach += f", supersonic for {s.supersonic_time:.1f} s"
        lines.append(mach)
    tail = f"  freefall time {s.freefall_time:.2f} s"
    if s.canopy_time is not None:
        tail += f", canopy time {s.canopy_time:.2f} s"
    lines.append(tail + f", status: {s.status}")
    lines += _horizontal_lines(result, system)
    lines += _opening_lines(result, system)
    return "\n".join(lines)


def flight_plan_legs(
    heading: float, turns: Sequence[tuple[float, float]], system: str, degree: str = " deg"
) -> str:
    """A freefall flight plan in words: ``"090° from exit, 270° below 9000 ft"`` (turn heights
    [m above ground] in ``system``'s unit; headings [deg true] marked by ``degree``)."""
    legs = [f"{heading:03.0f}{degree} from exit"]
    legs += [
        f"{turn:03.0f}{degree} below {format_quantity(height, 'length', system)}" for height, turn in turns
    ]
    return ", ".join(legs)


def _bearing(east: float, north: float) -> str:
    """The bearing [deg true] of a position east and north of the origin."""
    return f"{math.degrees(math.atan2(east, north)) % 360.0:03.0f}°"


def _horizontal_lines(result: JumpResult, system: str) -> list[str]:
    """Where the jump went: the wind and the aircraft, the drifts, the opening and landing points
    (distance and bearing from the target, or from the point below exit), the landing speeds."""
    scenario = result.scenario
    if not scenario.horizontal:
        return []
    s = result.summary

    def length(value: float) -> str:
        return format_quantity(value, "length", system)

    def speed(value: float | None) -> str:
        return "—" if value is None else format_quantity(value, "speed", system, 2)

    ground_wind = scenario.wind.report(scenario.ground_altitude)
    exit_wind = scenario.wind.report(scenario.exit_altitude)
    aircraft = scenario.aircraft
    origin = "the target" if scenario.exit_position != (0.0, 0.0) else "the point below exit"
    lines = [
        f"  wind {speed(exit_wind[0])} from {exit_wind[1]:03.0f}° at exit, {speed(ground_wind[0])} from "
        f"{ground_wind[1]:03.0f}° at the ground ({scenario.wind.source}); aircraft "
        f"{speed(aircraft.airspeed)} on jump run {aircraft.heading:03.0f}°",
        f"  freefall drift {length(s.freefall_drift)}"
        + ("" if s.canopy_drift is None else f", canopy drift {length(s.canopy_drift)}"),
    ]
    steering = scenario.steering
    if scenario.jumper.lift_area > 0.0:  # a lifting jumper's flight plan, as flown
        first = aircraft.heading if steering.freefall_heading is None else steering.freefall_heading
        legs = flight_plan_legs(first, steering.freefall_turns, system, "°")
        lines.insert(1, f"  freefall flight {legs} (above the ground)")
    for label, east, north in (
        ("opening", s.opening_east, s.opening_north),
        ("landing" if s.landing_east is not None else "end", s.final_east, s.final_north),
    ):
        if east is not None and north is not None:
            lines.append(
                f"  {label} point {length(math.hypot(east, north))} from {origin}, bearing "
                f"{_bearing(east, north)} ({length(east)} east, {length(north)} north)"
            )
    if s.landing_ground_speed is not None:
        lines.append(
            f"  landing: ground speed {speed(s.landing_ground_speed)}, vertical "
            f"{speed(s.landing_vertical_speed)}, airspeed {speed(s.landing_airspeed)}"
        )
    return [part for line in lines for part in textwrap.wrap(line, 80, subsequent_indent="    ")]


def _opening_lines(result: JumpResult, system: str) -> list[str]:
    """Each opening's load: line-stretch speed and dynamic pressure, peak force, peak load factor,
    filling time, opening-shock factor, snatch and Knacke/Pflanz's force."""
    imperial = system != "si"
    lines = []
    for opening in result.openings():
        pressure = opening.line_stretch_dynamic_pressure
        force = opening.peak_force
        q = f"{pressure / (POUND_FORCE / FOOT**2):.1f} psf" if imperial else f"{pressure:.0f} Pa"
        pull = f"{force / POUND_FORCE:.0f} lbf" if imperial else f"{force:.0f} N"
        speed = format_quantity(opening.line_stretch_speed, "speed", system)
        lines.append(f"  {opening.canopy} opening: line stretch at {speed} (dynamic pressure {q})")
        lines.append(
            f"    peak force {pull} at {opening.peak_force_time:.2f} s, "
            f"peak load {opening.peak_load_factor:.2f} g (force over weight)"
        )
        snatch, pflanz = opening.snatch_force, opening.pflanz_force
        unit, scale = ("lbf", POUND_FORCE) if imperial else ("N", 1.0)
        lines.append(
            f"    fills in {opening.filling_time:.2f} s, shock factor {opening.opening_shock_factor:.3f}, "
            f"snatch {snatch / scale:.0f} {unit}, Knacke/Pflanz {pflanz / scale:.0f} {unit}"
        )
    return lines


def _described(
    result: JumpResult, system: str, inputs: Sequence[tuple[str, float, str]], notes: Sequence[str]
) -> list[str]:
    """The lines above the table: the jump, each canopy, notes, and the inputs echoed with units."""
    scenario = result.scenario
    ground = scenario.ground_altitude
    jumper = scenario.jumper
    parts = [
        f"skydyn: exit {format_quantity(scenario.exit_altitude, 'length', system)}",
        format_quantity(jumper.mass, "mass", system),
        f"jumper CdA {format_quantity(jumper.drag_area, 'area', system)}",
        f"atmosphere {scenario.air.name}",
        f"{result.method}" + (f" dt {result.dt:g} s" if result.method == "rk4" else ""),
    ]
    lines = _joined(parts)
    for canopy in scenario.canopies:
        loading = jumper.mass / canopy.area / POUND_PER_SQUARE_FOOT
        trigger = canopy.trigger
        when = _when(trigger, ground, system)
        if canopy.releases == "main":
            when += " by hand, cutting the main away"
        wing = f"wing loading {loading:.2f} lb/ft^2, " if canopy.name != "drogue" else ""
        described = (
            f"{canopy.name}: {format_quantity(canopy.area, 'area', system)}, "
            f"Cd {canopy.drag_coefficient:g}, {wing}deploys {when}"
        )
        lines += textwrap.wrap(described, 80, initial_indent="  ", subsequent_indent="    ")
    for note in notes:
        lines += textwrap.wrap(note, 80, initial_indent="  ", subsequent_indent="    ")
    for typed, value, dimension in inputs:
        shown = format_quantity(value, dimension, system, _ECHO_DIGITS.get(dimension))
        if dimension == "wing_loading":  # printed in lb/ft^2 in both systems; SI is kg/m^2
            shown += f" ({value:.2f} kg/m^2)"
        elif dimension == "acceleration":  # printed in g in both systems; read in m/s^2
            shown = f"{value:.4g} m/s^2 ({shown})"
        elif system != "si" and unit_label(dimension, system) != unit_label(dimension, "si"):
            shown += f" ({format_quantity(value, dimension, 'si', _ECHO_DIGITS.get(dimension))})"
        lines.append(f"  input {typed}: {shown}")
    return lines
