"""A logged jump's summary, and the scenario file that reproduces its vertical part.

:func:`analyse_log` reads a log and finds everything the log alone says: events, the speed
score, the drag areas by segment, the wind and the canopy's trim flight. :func:`scenario_toml`
writes a skydyn scenario file (the format of :mod:`skydyn.io.scenario_file`) for the same jump:
the exit and opening heights, the ground, the day's atmosphere, and one jumper drag area chosen
so that skydyn's fall from the exit reaches the logged deployment height in the logged freefall
time (skydyn's jumper has one drag area; the segments' drag areas are written beside it as
comments); the main canopy's area is the one whose pure-drag descent (C_D 1.5) sinks at the
logged canopy sink rate at the canopy's mean height.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..checks import ParameterError, check_range
from ..constants import STANDARD_GRAVITY
from ..models.atmosphere import get_atmosphere
from ..models.bodies import Jumper
from ..models.schedule import DragSchedule
from ..scenario import Scenario
from ..simulation import simulate
from .events import JumpEvents, find_events
from .fits import DragFit, air_density, fit_segments
from .flysight import Track, read_track
from .scoring import SpeedScore, speed_score
from .wind import CanopyPolar, WindFit, canopy_polar, estimate_wind

__all__ = ["LogAnalysis", "analyse_log", "calibrated_drag_area", "scenario_toml"]

CANOPY_CD = 1.5
"""Drag coefficient of the reproduced main canopy (skydyn's default)."""


@dataclass(frozen=True, eq=False)
class LogAnalysis:
    """Everything found in one log (see :func:`analyse_log`)."""

    track: Track
    events: JumpEvents
    score: SpeedScore
    segments: list[DragFit]
    wind: WindFit | None
    polar: CanopyPolar | None
    mass: float
    temperature_offset: float

    @property
    def is_speed_jump(self) -> bool:
        """A freefall with a head-down run: a vertical speed over 80 m/s (about 180 mph)."""
        return bool(self.events.freefall and (self.events.max_vertical_speed or 0.0) > 80.0)


def analyse_log(
    path: str | Path,
    mass: float = 80.0,
    *,
    temperature_offset: float = 0.0,
    ground_elevation: float | None = None,
    max_segments: int = 4,
) -> LogAnalysis:
    """Read a FlySight log and analyse it.

    Parameters
    ----------
    path : str or Path
        A FlySight 1 CSV or FlySight 2 ``TRACK.CSV``.
    mass : float
        Exit weight [kg]; the log gives only C_D A / m.
    temperature_offset : float
        The day's offset from the 1976 standard atmosphere [K].
    ground_elevation : float, optional
        The landing area's elevation [m MSL]; default: from the log's landing.
    max_segments : int
        The most drag segments in the freefall.
    """
    check_range("mass", mass, 0.0, 1000.0, "kg", low_open=True)
    check_range("temperature_offset", temperature_offset, -80.0, 80.0, "K")
    track = read_track(path)
    events = find_events(track, ground_elevation)
    segments = fit_segments(
        track, events, mass, max_segments=max_segments, temperature_offset=temperature_offset
    )
    wind, _ = estimate_wind(track, events)
    polar = canopy_polar(track, events, wind) if events.freefall else None
    return LogAnalysis(
        track, events, speed_score(track, events), segments, wind, polar, mass, temperature_offset
    )


def _fall_scenario(analysis: LogAnalysis, drag_area: float) -> Scenario:
    e = analysis.events
    assert e.exit_altitude is not None and e.ground_elevation is not None
    return Scenario(
        jumper=Jumper.from_drag_area(analysis.mass, drag_area),
        canopies=(),
        exit_altitude=e.exit_altitude,
        ground_altitude=min(e.ground_elevation, (e.deploy_altitude or e.exit_altitude) - 1.0),
        atmosphere=get_atmosphere("us1976", temperature_offset=analysis.temperature_offset),
        gravity=STANDARD_GRAVITY,
    )


def calibrated_drag_area(analysis: LogAnalysis) -> float:
    """The one drag area [m^2] whose skydyn fall from the exit reaches the deployment height in the
    logged freefall time.

    Raises
    ------
    skydyn.checks.ParameterError
        When the log has no complete freefall.
    """
    from scipy.optimize import brentq  # lazily: importing skydyn stays light

    e = analysis.events
    if e.freefall_time is None or e.deploy_altitude is None or e.exit_altitude is None:
        raise ParameterError(
            f"{analysis.track.source}: no complete freefall (exit and deployment) in the log"
        )

    def miss(drag_area: float) -> float:
        result = simulate(_fall_scenario(analysis, drag_area))
        reached = np.interp(-e.deploy_altitude, -result.altitude, result.time)  # type: ignore[operator]
        return float(reached) - float(e.freefall_time)  # type: ignore[arg-type]

    low, high = 0.02, 3.0
    if miss(low) > 0 or miss(high) < 0:
        raise ParameterError(
            f"freefall time = {e.freefall_time:.1f} s cannot be reproduced by one drag area in "
            f"[{low}, {high}] m^2"
        )
    return float(brentq(miss, low, high, xtol=1e-5))


def _canopy_area(analysis: LogAnalysis) -> float | None:
    polar, e = analysis.polar, analysis.events
    if polar is None or e.opening_altitude is None or e.ground_elevation is None or polar.sink_rate <= 0:
        return None
    rho = float(
        air_density(np.array([0.5 * (e.opening_altitude + e.ground_elevation)]), analysis.temperature_offset)[
            0
        ]
    )
    return 2.0 * analysis.mass * STANDARD_GRAVITY / (rho * CANOPY_CD * polar.sink_rate**2)


def drag_schedule(analysis: LogAnalysis) -> str:
    """The fitted segments as a drag schedule's text (:func:`skydyn.spec.flight.parse_drag_schedule`):
    each segment's drag area at its middle, in seconds after exit, all scaled by the one factor that
    makes the schedule's fall reach the deployment height in the logged freefall time (the fit's
    drag areas are per fix, the factor a few per cent)."""
    from scipy.optimize import brentq  # lazily: importing skydyn stays light

    e = analysis.events
    exit_time = e.exit_time or 0.0
    rows = [(max(0.5 * (fit.start + fit.end) - exit_time, 0.0), fit.drag_area) for fit in analysis.segments]
    kept = tuple(row for k, row in enumerate(rows) if k == 0 or row[0] > rows[k - 1][0])

    def miss(factor: float) -> float:
        schedule = DragSchedule("time", tuple((t, area * factor) for t, area in kept))
        scenario = _fall_scenario(analysis, kept[0][1])
        scenario = dataclasses.replace(
            scenario, jumper=dataclasses.replace(scenario.jumper, drag_schedule=schedule)
        )
        result = simulate(scenario)
        reached = np.interp(-e.deploy_altitude, -result.altitude, result.time)  # type: ignore[operator]
        return float(reached) - float(e.freefall_time)  # type: ignore[arg-type]

    factor = 1.0
    if e.freefall_time is not None and e.deploy_altitude is not None and miss(0.5) < 0 < miss(2.0):
        factor = float(brentq(miss, 0.5, 2.0, xtol=1e-6))
    return "time: " + ", ".join(f"{t:.2f} {area * factor:.4f}" for t, area in kept)


def scenario_toml(analysis: LogAnalysis) -> str:
    """A scenario file reproducing the logged jump's vertical part (see the module's description)."""
    e = analysis.events
    drag_area = calibrated_drag_area(analysis)
    assert e.exit_altitude is not None and e.ground_elevation is not None and e.deploy_altitude is not None
    lines = [
        f"# A jump fitted to the log {analysis.track.source} by 'skydyn log fit'.",
        f"# Freefall {e.freefall_time:.1f} s from the exit to the deployment; "
        f"exit weight {analysis.mass:g} kg",
        "# (assumed: the log gives only drag area over mass).",
        "# Drag areas by segment of the freefall, flown as the jumper's drag schedule (linear",
        "# between the segments' middles); drag_area is the one drag area that alone reproduces",
        "# the logged freefall time, the reference a Mach table would be scaled from:",
    ]
    exit_time = e.exit_time or 0.0
    for fit in analysis.segments:
        lines.append(
            f"#   {fit.start - exit_time:5.1f} to {fit.end - exit_time:5.1f} s, "
            f"{fit.top - e.ground_elevation:5.0f} to {fit.bottom - e.ground_elevation:5.0f} m AGL: "
            f"{fit.drag_area:.4f} +- {fit.uncertainty:.4f} m^2"
        )
    lines += [
        "",
        "[jump]",
        f'exit_altitude = "{e.exit_altitude - e.ground_elevation:.1f} m"',
        'altitude_reference = "agl"',
        f'ground_altitude = "{e.ground_elevation:.1f} m"',
        "",
        "[jumper]",
        f'mass = "{analysis.mass:g} kg"',
        f'drag_area = "{drag_area:.4f} m^2"',
        *([f'drag_schedule = "{drag_schedule(analysis)}"'] if analysis.segments else []),
        "",
    ]
    canopy = _canopy_area(analysis)
    deploy_height = max(e.deploy_altitude - e.ground_elevation, 1.0)
    if canopy is not None and analysis.polar is not None:
        lines += [
            "[canopy]",
            f"# pure drag sinking at the logged {analysis.polar.sink_rate:.2f} m/s "
            f"(trim airspeed {analysis.polar.airspeed:.1f} m/s, glide {analysis.polar.glide_ratio:.2f})",
            f'area = "{canopy:.2f} m^2"',
            f"cd = {CANOPY_CD}",
            f'deploy_altitude = "{deploy_height:.1f} m"',
            "",
        ]
    else:
        lines += ["[canopy]", f'deploy_altitude = "{deploy_height:.1f} m"', ""]
    lines += [
        "[atmosphere]",
        'model = "us1976"',
        f'temperature_offset = "{analysis.temperature_offset:g} K"',
        "",
        "[gravity]",
        f'model = "{STANDARD_GRAVITY}"',
        "",
    ]
    return "\n".join(lines)
