"""Figures of a logged jump: altitude, vertical and horizontal speed against time; the ground track."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..io.units import convert_si, unit_label
from .jump import save_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..logs.report import LogAnalysis

__all__ = ["figure_log", "save_log_plot"]


def figure_log(analysis: LogAnalysis, units: str = "si") -> Figure:
    """Height above the ground, vertical and horizontal speed against time from the exit, and the
    ground track east and north of the landing point, with the events marked."""
    from matplotlib.figure import Figure

    from ..logs.frames import track_enu

    track, events = analysis.track, analysis.events
    if events.exit_time is not None:  # the jump, not the ride to altitude
        end = events.landing_time if events.landing_time is not None else track.time[-1]
        track = track.select((track.time >= events.exit_time - 30.0) & (track.time <= end + 30.0))
    t0 = events.exit_time if events.exit_time is not None else 0.0
    ground = events.ground_elevation if events.ground_elevation is not None else float(np.min(track.hMSL))
    time = track.time - t0
    figure = Figure(figsize=(11.0, 7.0), layout="constrained")
    axes = figure.subplots(2, 2)
    length, speed = unit_label("length", units), unit_label("speed", units)
    series = (
        (axes[0, 0], convert_si(track.hMSL - ground, "length", units), f"height above ground [{length}]"),
        (axes[0, 1], convert_si(track.velD, "speed", units), f"vertical speed, down [{speed}]"),
        (axes[1, 0], convert_si(track.ground_speed, "speed", units), f"horizontal speed [{speed}]"),
    )
    marks = [
        ("exit", events.exit_time, "tab:green"),
        ("deployment", events.deploy_time, "tab:red"),
        ("canopy open", events.opening_time, "tab:orange"),
        ("landing", events.landing_time, "tab:purple"),
    ]
    for ax, values, label in series:
        ax.plot(time, values, lw=1.0, color="tab:blue")
        for name, at, color in marks:
            if at is not None:
                ax.axvline(at - t0, color=color, lw=0.8, ls="--", label=name)
        ax.set_xlabel("time from exit [s]" if events.exit_time is not None else "time [s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    east, north, _ = track_enu(track, events)
    ax = axes[1, 1]
    ax.plot(convert_si(east, "length", units), convert_si(north, "length", units), lw=1.0)
    for name, at, color in marks[:2]:
        if at is not None:
            i = int(np.argmin(np.abs(track.time - at)))
            ax.plot(
                convert_si(east[i], "length", units),
                convert_si(north[i], "length", units),
                "o",
                color=color,
                label=name,
            )
    ax.plot([0.0], [0.0], "k+", ms=10, label="landing")
    ax.set_xlabel(f"east [{length}]")
    ax.set_ylabel(f"north [{length}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    figure.suptitle(
        f"{track.source}: FlySight {track.version}, {track.rate:.0f} Hz, {track.start_utc:%Y-%m-%d %H:%M} UTC"
    )
    return figure


def save_log_plot(analysis: LogAnalysis, path: str | Path, units: str = "si") -> Path:
    """Save :func:`figure_log` to ``path`` (png, svg or pdf), atomically."""
    return save_figure(figure_log(analysis, units), path)
