"""The opening-load chart: a canopy's peak load, force and filling time against deployment speed.

Built like :mod:`skydyn.plotting.jump`, with the object-oriented API of matplotlib (imported on
first use): one curve per deployment altitude.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from ..constants import POUND_FORCE
from .jump import _new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..studies.opening_loads import OpeningRow

__all__ = ["figure_openings"]


def figure_openings(rows: Sequence[OpeningRow], title: str | None = None, units: str = "si") -> Figure:
    """Peak load factor [g], peak canopy force (N or lbf) and filling time [s] against the
    deployment speed, one curve per altitude, in ``units`` (si or imperial)."""
    from ..io.units import convert_si, format_quantity, unit_label

    figure, (ax_g, ax_f, ax_t) = _new_figure(3, 2.4)
    force_unit, force_scale = ("lbf", POUND_FORCE) if units != "si" else ("N", 1.0)
    for k, altitude in enumerate(dict.fromkeys(row.altitude for row in rows)):
        cells = [row for row in rows if row.altitude == altitude]
        speed = [float(convert_si(row.deploy_speed, "speed", units)) for row in cells]
        label = f"{format_quantity(altitude, 'length', units)} MSL"
        style: dict[str, Any] = {"color": f"C{k % 10}", "marker": "o", "markersize": 3}
        ax_g.plot(speed, [row.opening.peak_load_factor for row in cells], label=label, **style)
        ax_f.plot(speed, [row.opening.peak_force / force_scale for row in cells], **style)
        ax_f.plot(
            speed,
            [row.opening.snatch_force / force_scale for row in cells],
            linestyle=":",
            color=style["color"],
        )
        ax_t.plot(speed, [row.opening.filling_time for row in cells], **style)
    ax_g.set_ylabel("peak load [g]")
    ax_g.legend(fontsize="small", title="deployment altitude", title_fontsize="small")
    ax_f.set_ylabel(f"canopy force [{force_unit}]")
    ax_f.plot([], [], color="0.3", label="peak inflation force")
    ax_f.plot([], [], color="0.3", linestyle=":", label="snatch")
    ax_f.legend(fontsize="small")
    ax_t.set_ylabel("filling time [s]")
    ax_t.set_xlabel(f"deployment speed [{unit_label('speed', units)}]")
    for ax in (ax_g, ax_f, ax_t):
        ax.grid(True, alpha=0.3)
    if title:
        figure.suptitle(title, fontsize="medium")
    return figure
