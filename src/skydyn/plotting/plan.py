"""The plan view of a jump that moves horizontally: its ground track east and north, the exit,
opening and landing points, the target, and the wind at a few heights.

:func:`skydyn.plotting.jump.figure_jump` draws it beside the altitude and speed panels when the
jump moves horizontally (:attr:`skydyn.Scenario.horizontal`); a vertical jump's figure is
unchanged. Positions are in the scenario's frame (metres east and north, see
:class:`skydyn.Scenario`); north is up and the axes have equal scales.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..io.units import convert_si, unit_label

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..results import JumpResult

__all__ = ["WIND_HEIGHTS", "draw_plan", "draw_winds", "plan_figure", "plan_layout"]

#: How many heights, from the ground to the exit, the wind is drawn at.
WIND_HEIGHTS = 5


def plan_figure(result: JumpResult, units: str = "si") -> tuple[Figure, list[Axes]]:
    """A jump's figure with its plan view and winds drawn, and the three time panels (altitude,
    speed, acceleration) left for :func:`~skydyn.plotting.jump.figure_jump`; the speed panel
    already holds the ground speed and the airspeed. Returns (figure, time axes)."""
    figure, times, plan, winds = plan_layout()
    draw_plan(plan, result, units)
    draw_winds(winds, result, units)
    ax_v = times[1]
    ax_v.plot([], [], color="C1", label="down")  # the line figure_jump draws
    for values, style, label in (
        (result.ground_speed, "--", "over the ground"),
        (result.airspeed, ":", "airspeed"),
    ):
        ax_v.plot(result.time, convert_si(values, "speed", units), color="C1", linestyle=style, label=label)
    return figure, times


def plan_layout() -> tuple[Figure, list[Axes], Axes, Axes]:
    """A figure with three time panels (shared time axis) on the left, the plan view beside them
    and a narrow column of wind arrows on the right: (figure, time axes, plan axes, wind axes)."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(14.0, 7.8), layout="constrained")
    grid = figure.add_gridspec(3, 3, width_ratios=[3.0, 3.0, 0.9])
    first = figure.add_subplot(grid[0, 0])
    times = [first] + [figure.add_subplot(grid[row, 0], sharex=first) for row in (1, 2)]
    for ax in times[:2]:
        ax.tick_params(labelbottom=False)
    return figure, times, figure.add_subplot(grid[:, 1]), figure.add_subplot(grid[:, 2])


def _point(
    ax: Axes, east: float, north: float, units: str, style: str, label: str, **options: object
) -> None:
    ax.plot(
        [convert_si(east, "length", units)],
        [convert_si(north, "length", units)],
        style,
        linestyle="none",
        label=label,
        **options,  # type: ignore[arg-type]
    )


def draw_plan(ax: Axes, result: JumpResult, units: str = "si") -> None:
    """The ground track of ``result`` (freefall and canopy in their own colours), its exit, opening
    and landing points (the end of the run if it did not land) and the scenario's target, in the
    lengths of ``units``, with equal axes."""
    east = convert_si(result.east, "length", units)
    north = convert_si(result.north, "length", units)
    free = result.phase == "freefall"
    ax.plot(np.where(free, east, np.nan), np.where(free, north, np.nan), color="C0", label="freefall")
    if not np.all(free):
        start = max(int(np.argmin(free)) - 1, 0)  # joined to the freefall's last point
        ax.plot(east[start:], north[start:], color="C1", label="under canopy")
    s = result.summary
    if result.scenario.target is not None:  # first, so that an exit above it shows
        east_t, north_t = result.scenario.target
        _point(ax, east_t, north_t, units, "x", "target", color="k", ms=14, mew=2.0)
    _point(ax, float(result.east[0]), float(result.north[0]), units, "^", "exit", color="C0", ms=8)
    if s.opening_east is not None and s.opening_north is not None:
        _point(ax, s.opening_east, s.opening_north, units, "o", "opening", color="C1", ms=7)
    if s.landing_east is not None and s.landing_north is not None:
        _point(ax, s.landing_east, s.landing_north, units, "s", "landing", color="C3", ms=7)
    else:
        _point(ax, s.final_east, s.final_north, units, "s", "end of the run", color="0.4", ms=7)
    length = unit_label("length", units)
    ax.set_xlabel(f"east [{length}]")
    ax.set_ylabel(f"north [{length}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.ticklabel_format(useOffset=False)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    ax.set_title("ground track (north up)", fontsize="medium")


def draw_winds(ax: Axes, result: JumpResult, units: str = "si", count: int = WIND_HEIGHTS) -> None:
    """Arrows of the wind (pointing where it blows to, length by speed) at ``count`` heights from
    the ground to the exit, each labelled with its speed and the direction it blows from."""
    scenario = result.scenario
    ground = scenario.ground_altitude
    altitudes = np.linspace(ground, scenario.exit_altitude, count)
    heights = convert_si(altitudes - ground, "length", units)
    components = np.array([scenario.wind.at(float(z)) for z in altitudes])
    reports = [scenario.wind.report(float(z)) for z in altitudes]
    strongest = float(np.max(np.hypot(components[:, 0], components[:, 1])))
    span = float(heights[-1] - heights[0]) or 1.0
    if strongest > 0.0:
        ax.quiver(
            np.zeros(count),
            heights,
            components[:, 0],
            components[:, 1],
            angles="uv",  # a screen direction: east right, north up, as on the plan view
            units="inches",
            scale_units="inches",
            scale=strongest / 0.45,
            pivot="middle",
            color="C2",
            width=0.02,
        )
    speed = unit_label("speed", units)
    for height, (wind_speed, direction) in zip(heights, reports, strict=True):
        text = (
            f"{convert_si(wind_speed, 'speed', units):.1f} {speed}\nfrom {direction:03.0f}°"
            if wind_speed > 0.0
            else "calm"
        )
        ax.text(0.0, height - 0.07 * span, text, ha="center", va="top", fontsize="x-small")
    ax.set_xlim(-1.0, 1.0)
    ax.set_ylim(heights[0] - 0.2 * span, heights[-1] + 0.1 * span)
    ax.set_xticks([])
    ax.set_ylabel(f"height above ground [{unit_label('length', units)}]")
    ax.set_title("wind", fontsize="medium")
