"""The spot's plan view: the target, the jump run with its green and red lights, the wind at a few
heights, each group's exit and opening points and the area its canopy can reach.

Built like :mod:`skydyn.plotting.jump`, with matplotlib's object-oriented API (imported on first use).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..studies.spotting import SpotPlan

__all__ = ["figure_spot"]

#: Heights above ground at which wind arrows are drawn, as fractions of the exit height.
_WIND_FRACTIONS = (0.0, 0.33, 0.66, 1.0)


def figure_spot(plan: SpotPlan, units: str = "si") -> Figure:
    """The plan view of ``plan``, distances in ``units`` (si: m, imperial: ft) from the target."""
    from matplotlib.figure import Figure

    from ..io.units import convert_si, unit_label

    def scale(x: float) -> float:
        return float(convert_si(x, "length", units))

    figure = Figure(figsize=(7.5, 7.0), layout="constrained")
    ax = figure.add_subplot()
    ax.plot([0.0], [0.0], marker="*", markersize=14, color="k", linestyle="none", label="target")
    ends = [s.exit_distance for s in plan.groups] + [
        x for x in (plan.green_light, plan.red_light) if x is not None
    ]
    low, high = min(ends) - 500.0, max(ends) + 500.0
    run = [plan.point(low), plan.point(high)]
    ax.plot(
        [scale(p[0]) for p in run], [scale(p[1]) for p in run], color="0.5", linewidth=1, label="jump run"
    )
    for distance, color, name in (
        (plan.green_light, "tab:green", "green light"),
        (plan.red_light, "tab:red", "red light"),
    ):
        if distance is not None:
            e, n = plan.point(distance)
            ax.plot([scale(e)], [scale(n)], marker="s", color=color, linestyle="none", label=name)
    for k, spot in enumerate(plan.groups):
        color = f"C{k % 10}"
        (ee, en), (oe, on) = spot.exit_point, spot.opening_point
        path = spot.flight.freefall_path or ((0.0, 0.0), spot.flight.opening)  # a flying group's pattern
        ax.plot(
            [scale(ee + p[0]) for p in path],
            [scale(en + p[1]) for p in path],
            color=color,
            linestyle=":",
            linewidth=1,
        )
        ax.plot([scale(ee)], [scale(en)], marker="^", color=color, linestyle="none")
        ax.plot(
            [scale(oe)],
            [scale(on)],
            marker="o",
            color=color,
            linestyle="none",
            label=f"{k + 1} {spot.group.label}",
        )
        ring = [*spot.flight.footprint, spot.flight.footprint[0]]
        ax.plot(
            [scale(oe + p[0]) for p in ring],
            [scale(on + p[1]) for p in ring],
            color=color,
            linewidth=0.8,
            alpha=0.6,
        )
    _wind_arrows(ax, plan, units)
    label = unit_label("length", units)
    ax.set_xlabel(f"east of the target [{label}]")
    ax.set_ylabel(f"north of the target [{label}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize=7, loc="best")
    ax.set_title(
        f"spot: jump run {plan.jump_run:.0f} deg; ^ exit, o opening, rings: canopy reach "
        f"({convert_si(plan.arrival_height, 'length', units):.0f} {label} over the target)",
        fontsize=9,
    )
    return figure


def _wind_arrows(ax: Axes, plan: SpotPlan, units: str) -> None:
    """Wind arrows at a few heights, in the upper-left corner, drawn in the axes' fraction."""
    from ..io.units import format_quantity

    top = plan.exit_altitude - plan.ground_altitude
    speeds = [plan.wind.at(plan.ground_altitude + f * top) for f in _WIND_FRACTIONS]
    largest = max(max((e * e + n * n) ** 0.5 for e, n in speeds), 1e-9)
    for k, (fraction, (e, n)) in enumerate(zip(_WIND_FRACTIONS, speeds, strict=True)):
        x, y = 0.06, 0.95 - 0.07 * k
        ax.annotate(
            "",
            xy=(x + 0.05 * e / largest, y + 0.05 * n / largest),
            xytext=(x, y),
            xycoords="axes fraction",
            arrowprops={"arrowstyle": "->", "color": "tab:blue"},
        )
        speed = (e * e + n * n) ** 0.5
        height = format_quantity(fraction * top, "length", units)
        ax.text(
            x + 0.07,
            y,
            f"{height}: {format_quantity(speed, 'speed', units)}",
            transform=ax.transAxes,
            fontsize=7,
            va="center",
        )
