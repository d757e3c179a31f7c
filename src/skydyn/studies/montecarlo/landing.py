"""Where the samples of a windy jump land: the scatter's ellipses and the chance of landing near
the target.

**Ellipses.** From the sample mean m and covariance S of the landing points (east, north), the
ellipse (x − m)ᵀ S⁻¹ (x − m) = k² with k² the p-quantile of the chi-square distribution with 2
degrees of freedom, k² = −2 ln(1 − p), holds a fraction p of the landings *if they scatter as a
bivariate normal* (the squared Mahalanobis distance of a bivariate normal point is χ²₂; e.g.
Johnson & Wichern, *Applied Multivariate Statistical Analysis*, 6th ed., 2007, Result 4.7). A
landing scatter is often skewed (a wind's speed spread stretches it downwind, a canopy's steering
folds it), so the ellipses describe its spread, not its shape; the probability below needs no
such assumption. Semi-axes are k √λ for the eigenvalues λ of S, the area π k² √det S.

**Within a distance.** The fraction of landed samples within a distance of the target, with the
Clopper–Pearson ("exact") 95 % interval (C. J. Clopper and E. S. Pearson, *Biometrika* 26,
404–413, 1934), which covers the true probability at least 95 % of the time whatever it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...checks import check_range
from ...io.units import convert_si, unit_label
from .statistics import CONFIDENCE

__all__ = [
    "DEFAULT_WITHIN",
    "ELLIPSE_PROBABILITIES",
    "MAX_WITHIN",
    "Ellipse",
    "LandingScatter",
    "clopper_pearson",
    "landing_lines",
    "landing_scatter",
]

#: The fractions of landings the reported ellipses hold (if the scatter is bivariate normal).
ELLIPSE_PROBABILITIES = (0.5, 0.95)
#: The default distance from the target whose probability is reported [m].
DEFAULT_WITHIN = 50.0
#: The largest such distance [m].
MAX_WITHIN = 1e6


@dataclass(frozen=True)
class Ellipse:
    """An ellipse of the landing scatter (see the module's description)."""

    probability: float
    """The fraction of landings it holds for a bivariate normal scatter."""
    semi_major: float
    """[m]"""
    semi_minor: float
    """[m]"""
    bearing: float
    """Direction of the major axis [deg true, 0 to 180]."""
    area: float
    """[m^2]"""


@dataclass(frozen=True)
class LandingScatter:
    """The landing points of a study's samples (those that landed), summarised.

    Positions are in the scenario's frame [m east, m north] (from the target for a
    :class:`~skydyn.spec.JumpSpec`).
    """

    count: int
    """Samples that landed."""
    mean: tuple[float, float]
    """Mean landing point (east, north) [m]."""
    covariance: tuple[tuple[float, float], tuple[float, float]]
    """Sample covariance of (east, north) [m^2] (NaN with fewer than 2 landings)."""
    ellipses: tuple[Ellipse, ...]
    """One per :data:`ELLIPSE_PROBABILITIES` (none with fewer than 3 landings)."""
    target: tuple[float, float]
    """(east, north) [m]."""
    within: float
    """The distance from the target [m]."""
    inside: int
    """Landings within ``within`` of the target."""
    probability: float
    """inside / count (NaN without landings)."""
    low: float
    """Clopper–Pearson interval at :data:`~.statistics.CONFIDENCE`."""
    high: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data (SI)."""
        return {
            "landed": self.count,
            "mean_east": self.mean[0],
            "mean_north": self.mean[1],
            "covariance": [list(row) for row in self.covariance],
            "ellipses": [
                {
                    "probability": e.probability,
                    "semi_major": e.semi_major,
                    "semi_minor": e.semi_minor,
                    "bearing": e.bearing,
                    "area": e.area,
                }
                for e in self.ellipses
            ],
            "target_east": self.target[0],
            "target_north": self.target[1],
            "within": self.within,
            "inside": self.inside,
            "probability": self.probability,
            "low": self.low,
            "high": self.high,
            "interval": "Clopper-Pearson",
            "ellipses_assume": "a bivariate normal scatter (chi-square quantiles, 2 degrees of freedom)",
        }


def _ellipse(covariance: NDArray[np.float64], probability: float) -> Ellipse:
    k2 = -2.0 * math.log1p(-probability)  # the chi-square quantile with 2 dof
    values, vectors = np.linalg.eigh(covariance)
    values = np.clip(values, 0.0, None)  # round-off below zero for a degenerate scatter
    major = vectors[:, 1]
    bearing = math.degrees(math.atan2(float(major[0]), float(major[1]))) % 180.0
    return Ellipse(
        probability,
        math.sqrt(k2 * values[1]),
        math.sqrt(k2 * values[0]),
        bearing,
        math.pi * k2 * math.sqrt(float(values[0] * values[1])),
    )


def clopper_pearson(inside: int, count: int) -> tuple[float, float]:
    """The Clopper–Pearson interval of a binomial proportion ``inside / count`` (scipy.stats)."""
    from scipy.stats import binomtest

    interval = binomtest(inside, count).proportion_ci(confidence_level=CONFIDENCE, method="exact")
    return float(interval.low), float(interval.high)


def landing_scatter(
    east: NDArray[np.float64],
    north: NDArray[np.float64],
    target: tuple[float, float] = (0.0, 0.0),
    within: float = DEFAULT_WITHIN,
) -> LandingScatter:
    """The scatter of landing points ``east``, ``north`` [m] (NaN: not landed) around ``target``.

    Parameters
    ----------
    east, north : ndarray, shape (n,)
        Landing points [m]; samples with either NaN did not land and are left out.
    target : (float, float)
        The target (east, north) [m].
    within : float
        The distance from the target whose probability is reported [m], > 0.
    """
    check_range("within", within, 0.0, MAX_WITHIN, "m", low_open=True)
    east, north = np.asarray(east, float), np.asarray(north, float)
    landed = np.isfinite(east) & np.isfinite(north)
    points = np.stack([east[landed], north[landed]])
    n = points.shape[1]
    nan = math.nan
    covariance = np.cov(points) if n >= 2 else np.full((2, 2), nan)
    ellipses = tuple(_ellipse(covariance, p) for p in ELLIPSE_PROBABILITIES) if n >= 3 else ()
    inside = int(np.count_nonzero(np.hypot(points[0] - target[0], points[1] - target[1]) <= within))
    low, high = clopper_pearson(inside, n) if n else (nan, nan)
    return LandingScatter(
        n,
        (float(np.mean(points[0])), float(np.mean(points[1]))) if n else (nan, nan),
        (
            (float(covariance[0, 0]), float(covariance[0, 1])),
            (float(covariance[1, 0]), float(covariance[1, 1])),
        ),
        ellipses,
        (float(target[0]), float(target[1])),
        float(within),
        inside,
        inside / n if n else nan,
        low,
        high,
    )


def landing_lines(scatter: LandingScatter, system: str = "si") -> list[str]:
    """The scatter as lines of the study's text table, lengths in ``system``'s units."""
    length, area = unit_label("length", system), unit_label("area", system)

    def metres(value: float) -> str:
        return f"{float(convert_si(value, 'length', system)):.0f} {length}"

    lines = [f"  landing points ({scatter.count} landed), from the target:"]
    if scatter.count == 0:
        return [*lines, "    no sample landed"]
    east, north = scatter.mean[0] - scatter.target[0], scatter.mean[1] - scatter.target[1]
    lines.append(f"    mean             {metres(east)} east, {metres(north)} north")
    for e in scatter.ellipses:
        head = f"{e.probability * 100:g} % ellipse"
        lines.append(
            f"    {head:<17}semi-axes {metres(e.semi_major)} x {metres(e.semi_minor)}, major axis "
            f"{e.bearing:03.0f}° true, area {float(convert_si(e.area, 'area', system)):.4g} {area}"
        )
    if scatter.ellipses:
        lines.append(
            "    (from the sample covariance, if the scatter is bivariate normal: chi-square, 2 dof)"
        )
    lines.append(
        f"    P(within {metres(scatter.within)} of the target) = {scatter.probability:.4g}, 95 % interval "
        f"{scatter.low:.4g} – {scatter.high:.4g} ({scatter.inside} of {scatter.count}; Clopper–Pearson)"
    )
    return lines
