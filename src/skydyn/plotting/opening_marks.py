"""Each opening's load on a jump's acceleration panel: the load factor and every canopy's peak."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..constants import POUND_FORCE

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..results import JumpResult

__all__ = ["mark_openings"]


def mark_openings(ax: Axes, result: JumpResult, units: str = "si") -> None:
    """Draw the load factor (aerodynamic force over weight, up positive) once a canopy is out, and
    mark each opening's peak load with its canopy and peak force (N, or lbf in imperial)."""
    openings = result.openings()
    if not openings:
        return
    out = result.time >= openings[0].line_stretch_time
    ax.plot(
        result.time[out],
        result.load_factor[out],
        color="C3",
        linewidth=0.9,
        linestyle="--",
        label="load factor (force / weight)",
    )
    for index, opening in enumerate(openings):
        force = (
            f"{opening.peak_force / POUND_FORCE:.0f} lbf" if units != "si" else f"{opening.peak_force:.0f} N"
        )
        ax.plot(
            [opening.peak_load_factor_time],
            [opening.peak_load_factor],
            marker="o",
            linestyle="none",
            color=f"C{4 + index}",
            label=f"{opening.canopy} peak {opening.peak_load_factor:.2f} g, {force}",
        )
