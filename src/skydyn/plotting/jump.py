"""Figures of jumps, sweeps and atmospheres; with :mod:`skydyn.plotting.validation`, the only place
matplotlib is imported (lazily, on first use), so ``import skydyn`` never loads it.

Figures are built with the object-oriented API (``matplotlib.figure.Figure``),
so nothing here touches pyplot's global state or the user's backend.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..io.files import atomic_write
from ..results import STANDARD_GRAVITY

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..results import JumpResult

__all__ = [
    "check_plot_path",
    "figure_acceleration",
    "figure_altitude_speed",
    "figure_jump",
    "figure_speed",
    "jump_title",
    "save_figure",
]

#: How each located event is drawn: label and line style.
_EVENT_STYLE = {
    "deploy": ("deployment", "--"),
    "line_stretch": ("line stretch", ":"),
    "ground": ("landing", "-."),
}


def _new_figure(rows: int = 1, height: float = 3.4) -> tuple[Figure, list[Axes]]:
    from matplotlib.figure import Figure

    figure = Figure(figsize=(8.0, height * rows), layout="constrained")
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def _event_times(result: JumpResult) -> list[tuple[str, float, str]]:
    """(event, time, canopy name or "") of the deployments, line stretches and landing."""
    marks = [("deploy", d.time, d.canopy.name) for d in result.deployments]
    marks += [
        ("line_stretch", d.line_stretch_time, d.canopy.name)
        for d in result.deployments
        if d.line_stretch_time <= result.summary.final_time
    ]
    marks += [("ground", e.time, "") for e in result.events if e.name == "ground"]
    return marks


def jump_title(result: JumpResult, units: str = "si", name: str | None = None) -> str:
    """A plot title that says which jump it is: the file or preset, exit, weight, canopies, air."""
    from ..io.units import format_quantity

    scenario = result.scenario
    canopies = (
        ", ".join(f"{c.name} {format_quantity(c.area, 'area', units, 1)}" for c in scenario.canopies)
        or "no canopy"
    )
    parts = [
        f"exit {format_quantity(scenario.exit_altitude, 'length', units)} MSL",
        format_quantity(scenario.jumper.mass, "mass", units),
        canopies,
        scenario.air.name,
    ]
    return (f"{name}: " if name else "") + ", ".join(parts)


def mark_events(
    ax: Axes, result: JumpResult, color: str = "0.4", label: bool = True, named: bool = False
) -> None:
    """Draw vertical lines at the deployment, line stretch and landing of ``result``.

    With ``named``, each canopy's lines carry its name in the legend ("deploy drogue").
    """
    for name, time, canopy in _event_times(result):
        text, style = _EVENT_STYLE[name]
        if named and canopy:
            text = f"{text} {canopy}"
        ax.axvline(time, color=color, linestyle=style, linewidth=0.9, label=text if label else None)


def _mark_max_speed(ax: Axes, result: JumpResult, color: str | None = None) -> None:
    s = result.summary
    ax.plot(
        [s.max_speed_time],
        [s.max_speed],
        marker="v",
        color=color or "k",
        linestyle="none",
        label=f"max {s.max_speed:.2f} m/s",
    )


def figure_jump(result: JumpResult, title: str | None = None, units: str = "si") -> Figure:
    """Altitude, speed and acceleration [g] against time, events marked, in ``units`` (si or imperial);
    a jump that moves horizontally gets the plan view of :func:`skydyn.plotting.plan.plan_figure`."""
    from ..io.units import convert_si, unit_label
    from .opening_marks import mark_openings
    from .plan import plan_figure

    figure, (ax_h, ax_v, ax_a) = (
        plan_figure(result, units) if result.scenario.horizontal else _new_figure(3, 2.6)
    )
    altitude = convert_si(result.altitude, "length", units)
    speed = convert_si(result.speed, "speed", units)
    ax_h.plot(result.time, altitude, color="C0")
    ground = result.scenario.ground_altitude
    ax_h.axhline(
        float(convert_si(ground, "length", units)),
        color="saddlebrown",
        linewidth=1.2,
        label=f"ground, {convert_si(ground, 'length', units):.0f} {unit_label('length', units)} MSL",
    )
    ax_h.set_ylabel(f"altitude MSL [{unit_label('length', units)}]")
    ax_v.plot(result.time, speed, color="C1")
    s = result.summary
    ax_v.plot(
        [s.max_speed_time],
        [convert_si(s.max_speed, "speed", units)],
        marker="v",
        color="k",
        linestyle="none",
        label=f"max {convert_si(s.max_speed, 'speed', units):.1f} {unit_label('speed', units)}",
    )
    ax_v.set_ylabel(f"speed [{unit_label('speed', units)}]")
    ax_a.plot(result.time, result.acceleration_g, color="C2")
    if s.peak_deceleration_time is not None and s.peak_deceleration_g is not None:
        ax_a.plot(
            [s.peak_deceleration_time],
            [-s.peak_deceleration_g],
            marker="^",
            color="k",
            linestyle="none",
            label=f"peak opening {s.peak_deceleration_g:.2f} g",
        )
    mark_openings(ax_a, result, units)
    if ax_a.get_legend_handles_labels()[1]:
        ax_a.legend(loc="lower left", fontsize="small")
    ax_a.set_ylabel("acceleration [g]\n(+ down)")
    ax_a.set_xlabel("time since exit [s]")
    for index, ax in enumerate((ax_h, ax_v, ax_a)):
        mark_events(ax, result, label=index == 0, named=True)
        ax.grid(alpha=0.3)
    ax_h.legend(loc="upper right", fontsize="small")
    ax_v.legend(loc="upper right", fontsize="small")
    figure.suptitle(title or jump_title(result, units), fontsize="medium")
    return figure


def figure_altitude_speed(results: Sequence[JumpResult], labels: Sequence[str], title: str) -> Figure:
    """Altitude [m] and speed [m/s] against time for one or more jumps, events marked."""
    figure, (ax_h, ax_v) = _new_figure(2)
    for index, (result, label) in enumerate(zip(results, labels, strict=True)):
        color = f"C{index}"
        ax_h.plot(result.time, result.altitude, color=color, label=label)
        ax_v.plot(result.time, result.speed, color=color, label=label)
        _mark_max_speed(ax_v, result, color)
        for ax in (ax_h, ax_v):
            mark_events(ax, result, color=color, label=index == 0 and ax is ax_h)
    ax_h.set_ylabel("altitude [m]")
    ax_v.set_ylabel("speed [m/s]")
    ax_v.set_xlabel("time since exit [s]")
    for ax in (ax_h, ax_v):
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    figure.suptitle(title)
    return figure


def figure_acceleration(
    results: Sequence[JumpResult],
    labels: Sequence[str],
    title: str,
    zooms: Sequence[tuple[float, float]] = (),
) -> Figure:
    """Downward acceleration [m/s^2, and g on the right axis] against time for several jumps.

    Each ``(start, end)`` in ``zooms`` [s] adds a panel below, zoomed on that time window
    (an opening, say).
    """
    import numpy as np
    from matplotlib.figure import Figure

    figure = Figure(figsize=(8.0, 4.5 + (3.0 if zooms else 0.0)), layout="constrained")
    grid = figure.add_gridspec(2 if zooms else 1, max(len(zooms), 1), height_ratios=[3, 2] if zooms else [1])
    main = figure.add_subplot(grid[0, :])
    panels = [(main, None)] + [(figure.add_subplot(grid[1, i]), window) for i, window in enumerate(zooms)]
    for ax, window in panels:
        for index, (result, label) in enumerate(zip(results, labels, strict=True)):
            ax.plot(result.time, result.acceleration, color=f"C{index}", label=label, linewidth=1.0)
            s = result.summary
            if s.peak_deceleration_time is not None and s.peak_deceleration_g is not None:
                ax.plot(
                    [s.peak_deceleration_time],
                    [-s.peak_deceleration_g * STANDARD_GRAVITY],
                    marker="^",
                    color=f"C{index}",
                    linestyle="none",
                )
        ax.axhline(0.0, color="0.5", linewidth=0.6)
        ax.set_xlabel("time since exit [s]")
        ax.set_ylabel("downward acceleration [m/s²]")
        right = ax.secondary_yaxis(
            "right",
            functions=(
                lambda a: np.asanyarray(a) / STANDARD_GRAVITY,
                lambda g: np.asanyarray(g) * STANDARD_GRAVITY,
            ),
        )
        right.set_ylabel("[g]")
        ax.grid(alpha=0.3)
        if window is not None:
            ax.set_xlim(*window)
            ax.set_title(f"opening, {window[0]:g}–{window[1]:g} s", fontsize="small")
    main.legend(loc="lower left", fontsize="small", ncol=2, title="▲ peak opening deceleration")
    figure.suptitle(title)
    return figure


def figure_speed(
    results: Sequence[JumpResult], labels: Sequence[str], title: str, zoom: tuple[float, float] | None = None
) -> Figure:
    """Speed [m/s] against time for several jumps; optionally a second, zoomed panel."""
    figure, axes = _new_figure(2 if zoom else 1, 3.6)
    for ax in axes:
        for index, (result, label) in enumerate(zip(results, labels, strict=True)):
            color = f"C{index}"
            text = label
            if result.summary.impact_speed is not None:
                text = f"{label}: impact {result.summary.impact_speed:.2f} m/s"
            ax.plot(result.time, result.speed, color=color, label=text)
            mark_events(ax, result, color=color, label=False)
        ax.set_ylabel("speed [m/s]")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize="small")
    if zoom:
        axes[1].set_xlim(*zoom)
        axes[1].set_ylim(0.0, 15.0)
        axes[1].set_title("canopy descent (zoom)", fontsize="small")
    axes[-1].set_xlabel("time since exit [s]")
    figure.suptitle(title)
    return figure


def check_plot_path(path: str | Path) -> str:
    """The format of a plot file from its extension; raise ``ValueError`` for an unknown one."""
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in {"png", "svg", "pdf"}:
        raise ValueError(f"plot file = {str(path)!r} has an unknown format; use .png, .svg or .pdf")
    return suffix


def save_figure(figure: Figure, path: str | Path, **options: Any) -> Path:
    """Save ``figure`` to ``path`` atomically; the format follows the extension (png, svg, pdf)."""
    import io

    suffix = check_plot_path(path)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=suffix, dpi=options.pop("dpi", 130), **options)
    return atomic_write(Path(path), buffer.getvalue())


def _constant(values: Sequence[float]) -> bool:
    """Whether ``values`` (two or more) are one value, to round-off."""
    return len(values) > 1 and max(values) - min(values) <= 1e-9 * max(
        abs(max(values)), abs(min(values)), 1e-300
    )


def _plain_y_axis(ax: Axes, values: Sequence[float]) -> None:
    """Tick labels that read as the values: no offset, and a constant drawn mid-axis at +-5 %.

    Left to itself, matplotlib draws values that differ by round-off (53.29646507591 and
    53.29646507592) on an axis of 1e-11 with an offset of 53.296465.
    """
    ax.ticklabel_format(axis="y", useOffset=False)
    if _constant(values):
        centre = sum(values) / len(values)
        half = 0.05 * abs(centre) or 1.0
        ax.set_ylim(centre - half, centre + half)


def figure_sweep(sweep: Any, units: str = "si") -> Figure:
    """Each summary metric against the first varied parameter; one line per value of the others."""
    from matplotlib.figure import Figure

    from ..io.units import convert_si, unit_label
    from ..spec import FIELDS
    from ..studies.sweep import METRICS, case_label

    x_name, others = sweep.parameters[0], sweep.parameters[1:]
    x_dimension = FIELDS[x_name].dimension or "dimensionless"
    figure = Figure(figsize=(10.0, 7.5), layout="constrained")
    axes = figure.subplots(3, 2).ravel()
    groups: dict[tuple[float, ...], list[Any]] = {}
    for case in sweep.cases:
        groups.setdefault(tuple(case.values[o] for o in others), []).append(case)
    for ax, (metric, (dimension, title)) in zip(axes, METRICS.items(), strict=True):
        drawn: list[float] = []
        for index, (key, cases) in enumerate(groups.items()):
            xs = [convert_si(c.values[x_name], x_dimension, units) for c in cases]
            ys = [getattr(c.summary, metric) for c in cases]
            if dimension != "acceleration_g":
                ys = [None if y is None else convert_si(y, dimension, units) for y in ys]
            label = case_label(dict(zip(others, key, strict=True)), units) or None
            ax.plot(
                xs, [float("nan") if y is None else y for y in ys], marker="o", color=f"C{index}", label=label
            )
            drawn += [float(y) for y in ys if y is not None and math.isfinite(y)]
        if _constant(drawn):
            title += " (the same in every case)"
        unit = "g" if dimension == "acceleration_g" else unit_label(dimension, units)
        ax.set_title(title, fontsize="medium")
        ax.set_ylabel(f"[{unit}]")
        x_unit = unit_label(x_dimension, units)
        ax.set_xlabel(f"{x_name} [{x_unit}]" if x_unit else x_name)
        ax.grid(alpha=0.3)
        _plain_y_axis(ax, drawn)
    if others:
        axes[0].legend(fontsize="small")
    figure.suptitle("sweep: summary against " + x_name)
    return figure


def figure_speed_overlay(results: Sequence[JumpResult], labels: Sequence[str], units: str = "si") -> Figure:
    """The speed curves of several jumps overlaid, deployments marked."""
    from ..io.units import convert_si, unit_label

    figure, (ax,) = _new_figure(1, 4.8)
    for index, (result, label) in enumerate(zip(results, labels, strict=True)):
        color = f"C{index % 10}"
        ax.plot(
            result.time, convert_si(result.speed, "speed", units), color=color, label=label, linewidth=1.0
        )
        for deployment in result.deployments:
            ax.axvline(deployment.time, color=color, linestyle="--", linewidth=0.6)
    ax.set_xlabel("time since exit [s]")
    ax.set_ylabel(f"speed [{unit_label('speed', units)}]")
    ax.grid(alpha=0.3)
    if len(results) <= 12:
        ax.legend(fontsize="small")
    figure.suptitle("speed of every case (dashed: deployments)")
    return figure


def figure_atmosphere(models: Sequence[Any], top: float, units: str = "si") -> Figure:
    """Temperature, pressure, density and speed of sound against altitude for one or more models."""
    import numpy as np
    from matplotlib.figure import Figure

    from ..io.units import convert_si, unit_label

    figure = Figure(figsize=(10.0, 6.0), layout="constrained")
    axes = figure.subplots(1, 4, sharey=True)
    quantities = (
        ("temperature", "temperature"),
        ("pressure", "pressure"),
        ("density", "density"),
        ("speed_of_sound", "speed"),
    )
    for index, model in enumerate(models):
        z = np.linspace(max(model.min_altitude, 0.0), min(model.max_altitude, top), 400)
        state = model.state(z)
        height = convert_si(z, "length", units)
        for ax, (name, dimension) in zip(axes, quantities, strict=True):
            ax.plot(
                convert_si(getattr(state, name), dimension, units),
                height,
                color=f"C{index}",
                label=model.name,
            )
    for ax, (name, dimension) in zip(axes, quantities, strict=True):
        ax.set_xlabel(f"{name.replace('_', ' ')} [{unit_label(dimension, units)}]")
        ax.grid(alpha=0.3)
    axes[2].set_xscale("log")
    axes[1].set_xscale("log")
    axes[0].set_ylabel(f"geometric altitude [{unit_label('length', units)}]")
    axes[0].legend(fontsize="small")
    figure.suptitle("atmosphere profiles")
    return figure
