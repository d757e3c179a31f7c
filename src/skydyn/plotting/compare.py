"""A simulated jump overlaid on a logged one: height, downward and horizontal speed against time
from the exit, and the ground tracks (see :mod:`skydyn.logs.compare` for the alignment)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..io.units import convert_si, unit_label

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..logs.compare import Comparison
    from ..results import JumpResult

__all__ = ["figure_compare"]

_LOG, _SIMULATED = "tab:gray", "tab:blue"


def figure_compare(
    comparison: Comparison, result: JumpResult, units: str = "si", title: str | None = None
) -> Figure:
    """The log (grey) and the simulation (blue): height above the ground, downward speed and
    horizontal speed against time from the exit, each with the whole jump's residual rms in its
    legend, and the ground tracks on a plan view (north up, equal axes, the exits made one), in
    ``units``."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(12.0, 7.5), layout="constrained")
    axes = figure.subplots(2, 2)
    length, speed = unit_label("length", units), unit_label("speed", units)
    whole = comparison.residuals()
    panels = (
        (axes[0, 0], "height", result.height, "length", f"height above ground [{length}]"),
        (axes[0, 1], "vertical_speed", result.speed, "speed", f"vertical speed, down [{speed}]"),
        (axes[1, 0], "horizontal_speed", result.ground_speed, "speed", f"horizontal speed [{speed}]"),
    )
    for ax, name, simulated, dimension, label in panels:
        logged = comparison.logged_jump[name]
        ax.plot(comparison.log_time, convert_si(logged, dimension, units), color=_LOG, lw=1.0, label="log")
        rms = float(convert_si(whole[name].rms, dimension, units)) if name in whole else float("nan")
        ax.plot(
            result.time,
            convert_si(simulated, dimension, units),
            color=_SIMULATED,
            lw=1.2,
            label=f"simulated (rms difference {rms:.1f} {unit_label(dimension, units)})",
        )
        for p in comparison.phases[:-1]:  # where the log's phases start
            ax.axvline(p.start, color="0.6", lw=0.7, ls=":")
        ax.set_xlabel("time from exit [s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    ax = axes[1, 1]
    ax.plot(
        convert_si(comparison.logged_jump["east"], "length", units),
        convert_si(comparison.logged_jump["north"], "length", units),
        color=_LOG,
        lw=1.0,
        label="log",
    )
    track = (
        f", rms distance {convert_si(whole['track'].rms, 'length', units):.0f} {length}"
        if "track" in whole
        else ""
    )
    ax.plot(
        convert_si(result.east, "length", units),
        convert_si(result.north, "length", units),
        color=_SIMULATED,
        lw=1.2,
        label="simulated" + track,
    )
    ax.plot(
        [float(convert_si(result.east[0], "length", units))],
        [float(convert_si(result.north[0], "length", units))],
        "^",
        color="k",
        label="exit",
    )
    ax.set_xlabel(f"east [{length}]")
    ax.set_ylabel(f"north [{length}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title("ground track (north up)", fontsize="medium")
    figure.suptitle(title or f"simulation beside {comparison.source}", fontsize="medium")
    return figure
