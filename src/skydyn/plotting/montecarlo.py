"""Figures of a Monte Carlo study: a histogram and an empirical CDF of each outcome, and the plan
view of the landing points when the samples move horizontally.

Built like :mod:`skydyn.plotting.jump`, with the object-oriented API of matplotlib
(imported on first use), so nothing touches pyplot's global state.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ..io.units import convert_si, unit_label
from ..studies.montecarlo.outputs import OUTPUTS
from ..studies.montecarlo.report import counted, outcome_label, outcome_unit, outcome_value
from .jump import save_figure

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ..studies.montecarlo.report import MonteCarloResult

__all__ = ["LANDING_FIGURE", "figure_landing", "figure_outcome", "plot_study"]

#: The figures drawn of each outcome.
KINDS = ("histogram", "ecdf")
#: The file of the landing points' plan view.
LANDING_FIGURE = "landing-scatter.png"
#: The most landing points drawn (a random subset of the rest is not needed to see the scatter).
_MOST_POINTS = 5000


def _histogram(ax: Axes, data: NDArray[np.float64]) -> None:
    span = data[-1] - data[0]
    if span <= 1e-9 * max(abs(data[-1]), 1.0):  # one value, to round-off: one bar
        centre = float(data[-1])
        half = 1e-3 * max(abs(centre), 1.0)
        ax.hist(data, bins=1, range=(centre - half, centre + half), color="C0", alpha=0.8)
    else:
        bins = min(100, max(10, int(math.sqrt(len(data)))))
        ax.hist(data, bins=bins, color="C0", alpha=0.8)
    ax.set_ylabel("samples")


def _ecdf(ax: Axes, data: NDArray[np.float64]) -> None:
    ax.plot(data, np.arange(1, len(data) + 1) / len(data), color="C0", drawstyle="steps-post")
    ax.set_ylabel("fraction of samples at or below")
    ax.set_ylim(0.0, 1.0)


def figure_outcome(
    name: str,
    kind: str,
    data: NDArray[np.float64],
    marks: Mapping[float, float],
    threshold: float | None,
    seed: int,
    system: str = "si",
) -> Figure:
    """A histogram or ECDF (``kind``) of outcome ``name``'s sorted finite values ``data``.

    ``marks`` maps percents to percentiles (5, 50 and 95 % are drawn); ``threshold``, if any, is
    drawn too; the title gives the number of samples and the ``seed``. ``data``, ``marks`` and
    ``threshold`` are in the units of ``system`` (see
    :func:`~skydyn.studies.montecarlo.report.outcome_value`), which the axis and legend name.
    """
    from matplotlib.figure import Figure

    unit = outcome_unit(name, system)
    figure = Figure(figsize=(7.0, 4.2), layout="constrained")
    ax = figure.add_subplot()
    if kind == "histogram":
        _histogram(ax, data)
    else:
        _ecdf(ax, data)
    for percent, style in ((5.0, ":"), (50.0, "--"), (95.0, ":")):
        ax.axvline(
            marks[percent],
            color="0.3",
            linestyle=style,
            linewidth=1.0,
            label=f"{percent:g} %: {marks[percent]:.4g} {unit}",
        )
    if threshold is not None:
        ax.axvline(threshold, color="C3", linewidth=1.4, label=f"threshold {threshold:.6g} {unit}")
    ax.set_xlabel(outcome_label(name, system))
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(
        f"{outcome_label(name, system)}: {counted(len(data), 'sample')}, seed {seed}",
        fontsize="medium",
    )
    return figure


def plot_study(result: MonteCarloResult, out_dir: str | Path, system: str = "si") -> list[Path]:
    """Write a histogram and an empirical CDF of each outcome of ``result`` into ``out_dir``.

    ``<outcome>-histogram.png`` and ``<outcome>-ecdf.png``, with the 5, 50 and 95 %
    percentiles and any threshold marked, in ``system``'s units; an outcome no sample has is
    skipped. Returns the files written.
    """
    out = Path(out_dir)
    written = []
    for name in OUTPUTS:
        values = np.asarray(result.samples[name], dtype=float)
        data = np.sort(values[np.isfinite(values)])
        if len(data) == 0:
            continue
        data = np.asarray(outcome_value(data, name, system), dtype=float)
        marks = {p.percent: float(outcome_value(p.value, name, system)) for p in result.percentiles[name]}
        threshold = (
            float(outcome_value(result.exceedance[name].threshold, name, system))
            if name in result.exceedance
            else None
        )
        for kind in KINDS:
            figure = figure_outcome(name, kind, data, marks, threshold, result.seed, system)
            written.append(save_figure(figure, out / f"{name}-{kind}.png"))
    if result.landing is not None:
        written.append(save_figure(figure_landing(result, system), out / LANDING_FIGURE))
    return written


def figure_landing(result: MonteCarloResult, system: str = "si") -> Figure:
    """The landing points on a plan view (north up, equal axes) with the 50 % and 95 % ellipses,
    the circle of :attr:`~skydyn.studies.montecarlo.landing.LandingScatter.within` around the target
    and its probability, in ``system``'s lengths. Needs ``result.landing``."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, Ellipse

    scatter = result.landing
    if scatter is None:
        raise ValueError("the study has no landing scatter: its samples do not move horizontally")
    length = unit_label("length", system)

    def scaled(value: object) -> NDArray[np.float64]:
        return np.asarray(convert_si(np.asarray(value, dtype=float), "length", system), dtype=float)

    east, north = np.asarray(result.samples["landing_east"]), np.asarray(result.samples["landing_north"])
    landed = np.nonzero(np.isfinite(east) & np.isfinite(north))[0][:_MOST_POINTS]
    figure = Figure(figsize=(7.0, 6.5), layout="constrained")
    ax = figure.add_subplot()
    ax.plot(scaled(east[landed]), scaled(north[landed]), ".", ms=2.5, color="C0", alpha=0.5, label="landings")
    centre = tuple(scaled(scatter.mean))
    for e, style in zip(scatter.ellipses, ("-", "--"), strict=False):
        ax.add_patch(
            Ellipse(
                centre,
                2.0 * float(scaled(e.semi_major)),
                2.0 * float(scaled(e.semi_minor)),
                angle=90.0 - e.bearing,  # counter-clockwise from east, the bearing clockwise from north
                fill=False,
                color="C3",
                linestyle=style,
                label=f"{e.probability * 100:g} % ellipse",
            )
        )
    target = tuple(scaled(scatter.target))
    ax.add_patch(
        Circle(
            target,
            float(scaled(scatter.within)),
            fill=False,
            color="k",
            linestyle=":",
            label=f"within {float(scaled(scatter.within)):.0f} {length}: P = {scatter.probability:.3g} "
            f"({scatter.low:.3g} – {scatter.high:.3g})",
        )
    )
    ax.plot(*target, "kx", ms=12, mew=2.0, label="target")
    ax.plot(*centre, "+", color="C3", ms=12, mew=1.5, label="mean")
    ax.set_xlabel(f"east [{length}]")
    ax.set_ylabel(f"north [{length}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    ax.set_title(
        f"landing points: {counted(scatter.count, 'landing')} of {counted(result.size, 'sample')}, "
        f"seed {result.seed}\n(ellipses if the scatter is bivariate normal)",
        fontsize="medium",
    )
    return figure
