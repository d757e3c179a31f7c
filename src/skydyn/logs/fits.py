"""The jumper's drag area fitted to a logged freefall, whole or in segments.

The vertical equation of skydyn's jumper, m dv/dt = m g − ½ ρ(h) C_D A v|v| (v downward), read
two ways (FlySight Viewer 2's drag from a track, R, in the vertical case):

- **per fix**: C_D A = 2 m (g − a)/(ρ v²), with a the downward acceleration, the slope of a 1-s
  local line through ``velD``, and ρ skydyn's atmosphere at the fix's height (a standard or
  offset day); steady fall (a = 0) is the special case C_D A / m = 2g/(ρ v²);
- **per segment**: the equation integrated (RK4 on the fixes' times, ρ along the logged
  heights) from a fitted initial speed, and C_D A chosen to fit ``velD`` by weighted least
  squares (weights 1/sAcc²). Its uncertainty is the formal one from the fit's Jacobian, scaled
  by √(max(1, χ²/ν)) for residuals larger than sAcc says and by √τ, τ the residuals' integrated
  autocorrelation time in fixes (GNSS velocities are correlated from fix to fix, so n fixes
  carry about n/τ independent ones).

Segments (a speed skydiver's head-down run, then belly; an exit, a flat spin) are found by
optimal partitioning of log(C_D A) per fix (least squares, dynamic programming; Jackson et al.,
*IEEE Signal Process. Lett.* 12, 2005), the number of segments by the Bayesian information
criterion, each at least ``min_duration`` long.

Drag areas need the exit weight: only C_D A / m is in the log.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError, check_range
from ..constants import STANDARD_GRAVITY
from ..models.atmosphere import Atmosphere, get_atmosphere
from .events import JumpEvents, local_slope
from .flysight import Track

__all__ = ["DragFit", "air_density", "drag_area_per_fix", "fit_drag_area", "fit_segments"]

MIN_FIT_SPEED = 30.0
"""Fixes slower than this are left out of segment finding [m/s] (C_D A ∝ 1/v² is noisy there)."""


@dataclass(frozen=True)
class DragFit:
    """A drag area fitted to a stretch of freefall.

    Attributes
    ----------
    drag_area : float
        C_D A [m^2] for the stated ``mass``.
    uncertainty : float
        Its standard uncertainty [m^2] (see the module's description).
    start, end : float
        The fitted stretch [s, the track's clock].
    top, bottom : float
        Heights above mean sea level at its ends [m].
    rms_residual : float
        Root-mean-square misfit of the vertical speed [m/s].
    fixes : int
        Fixes fitted.
    mass : float
        The exit weight the drag area is for [kg].
    """

    drag_area: float
    uncertainty: float
    start: float
    end: float
    top: float
    bottom: float
    rms_residual: float
    fixes: int
    mass: float

    @property
    def terminal_speed_sea_level(self) -> float:
        """Steady fall speed in the 1976 standard's sea-level air, 1.225 kg/m^3 [m/s]."""
        return float(np.sqrt(2.0 * self.mass * STANDARD_GRAVITY / (1.225 * self.drag_area)))


def air_density(
    height: NDArray[np.float64], temperature_offset: float = 0.0, atmosphere: Atmosphere | None = None
) -> NDArray[np.float64]:
    """Density at heights above sea level [kg/m^3]: skydyn's U.S. 1976 atmosphere, offset by
    ``temperature_offset`` [K], or the given ``atmosphere`` (a sounding, say)."""
    air = (
        atmosphere
        if atmosphere is not None
        else get_atmosphere("us1976", temperature_offset=temperature_offset)
    )
    return np.asarray(air.density(np.clip(height, -500.0, 80000.0)), dtype=float)


def drag_area_per_fix(
    track: Track,
    mass: float,
    *,
    temperature_offset: float = 0.0,
    atmosphere: Atmosphere | None = None,
    gravity: float = STANDARD_GRAVITY,
    steady: bool = False,
) -> NDArray[np.float64]:
    """C_D A = 2 m (g − a)/(ρ v²) at each fix [m^2] (NaN where v < 1 m/s or a is not known).

    Parameters
    ----------
    track : Track
        The GNSS track.
    mass : float
        Exit weight [kg].
    temperature_offset : float
        Hot (+) or cold (−) day offset of the 1976 standard [K].
    atmosphere : Atmosphere, optional
        Another atmosphere instead (a measured profile).
    gravity : float
        Gravitational acceleration [m/s^2].
    steady : bool
        Take the fall as steady (a = 0): C_D A = 2 m g/(ρ v²), the terminal-speed reading.
    """
    check_range("mass", mass, 0.0, 1000.0, "kg", low_open=True)
    a = np.zeros_like(track.velD) if steady else local_slope(track.time, track.velD, 0.5)
    rho = air_density(track.hMSL, temperature_offset, atmosphere)
    v = track.velD
    with np.errstate(invalid="ignore", divide="ignore"):
        area = 2.0 * mass * (gravity - a) / (rho * v * v)
    return np.where(v > 1.0, area, np.nan)


def _integrate(
    time: NDArray[np.float64], rho: NDArray[np.float64], v0: float, k: float, g: float
) -> NDArray[np.float64]:
    """Downward speed from v' = g − k ρ(t) v|v| by RK4 on the given times, ρ linear between them."""
    v = np.empty_like(time)
    v[0] = v0
    for i in range(len(time) - 1):
        dt = time[i + 1] - time[i]
        r0, r1 = rho[i], rho[i + 1]
        rm = 0.5 * (r0 + r1)
        x = v[i]
        k1 = g - k * r0 * x * abs(x)
        y = x + 0.5 * dt * k1
        k2 = g - k * rm * y * abs(y)
        y = x + 0.5 * dt * k2
        k3 = g - k * rm * y * abs(y)
        y = x + dt * k3
        k4 = g - k * r1 * y * abs(y)
        v[i + 1] = x + dt * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0
    return v


def _correlation_time(residual: NDArray[np.float64]) -> float:
    """Integrated autocorrelation time of a residual series, in samples (1 + 2 Σ ρ_k to the first ρ_k ≤ 0)."""
    r = residual - residual.mean()
    denominator = float(np.dot(r, r))
    if denominator == 0.0 or len(r) < 4:
        return 1.0
    tau = 1.0
    for lag in range(1, len(r) // 2):
        rho = float(np.dot(r[:-lag], r[lag:])) / denominator
        if rho <= 0.0:
            break
        tau += 2.0 * rho
    return tau


def fit_drag_area(
    track: Track,
    mass: float,
    start: float,
    end: float,
    *,
    temperature_offset: float = 0.0,
    atmosphere: Atmosphere | None = None,
    gravity: float = STANDARD_GRAVITY,
) -> DragFit:
    """Fit one drag area to the vertical speed between two times (see the module's description).

    Parameters
    ----------
    track : Track
        The GNSS track.
    mass : float
        Exit weight [kg].
    start, end : float
        The stretch of freefall to fit [s, the track's clock], at least 2 s and 8 fixes.
    temperature_offset, atmosphere, gravity
        As in :func:`drag_area_per_fix`.

    Raises
    ------
    skydyn.checks.ParameterError
        For a stretch with too few fixes.
    """
    from scipy.optimize import least_squares  # lazily: importing skydyn stays light

    check_range("mass", mass, 0.0, 1000.0, "kg", low_open=True)
    inside = (track.time >= start) & (track.time <= end)
    if np.count_nonzero(inside) < 8 or end - start < 2.0:
        raise ParameterError(
            f"fit window = {start:.1f} to {end:.1f} s holds {np.count_nonzero(inside)} fixes; "
            "a drag fit needs at least 2 s and 8 fixes"
        )
    t, v = track.time[inside], track.velD[inside]
    sigma = np.maximum(track.sAcc[inside], 0.05)
    rho = air_density(track.hMSL[inside], temperature_offset, atmosphere)
    guess = float(np.nanmedian(np.clip(2.0 * mass * gravity / (rho * np.maximum(v, 5.0) ** 2), 0.01, 20.0)))

    def residual(p: NDArray[np.float64]) -> NDArray[np.float64]:
        return (_integrate(t, rho, p[1], p[0] / (2.0 * mass), gravity) - v) / sigma

    solution = least_squares(
        residual, [guess, v[0]], bounds=([1e-4, -50.0], [50.0, 400.0]), x_scale=[guess, 10.0]
    )
    r = solution.fun
    dof = max(len(r) - 2, 1)
    chi2 = float(np.dot(r, r)) / dof
    try:
        covariance = np.linalg.inv(solution.jac.T @ solution.jac)
        formal = float(np.sqrt(covariance[0, 0]))
    except np.linalg.LinAlgError:
        formal = float("inf")
    uncertainty = formal * np.sqrt(max(chi2, 1.0)) * np.sqrt(_correlation_time(r))
    return DragFit(
        drag_area=float(solution.x[0]),
        uncertainty=float(uncertainty),
        start=float(t[0]),
        end=float(t[-1]),
        top=float(track.hMSL[inside][0]),
        bottom=float(track.hMSL[inside][-1]),
        rms_residual=float(np.sqrt(np.mean((r * sigma) ** 2))),
        fixes=len(t),
        mass=float(mass),
    )


def _partition(y: NDArray[np.float64], count: int, min_length: int) -> list[int]:
    """Boundaries (start indices after the first) of the least-squares best ``count`` segments of y."""
    n = len(y)
    s1 = np.concatenate(([0.0], np.cumsum(y)))
    s2 = np.concatenate(([0.0], np.cumsum(y * y)))

    def cost(i: NDArray[np.int64], j: int) -> NDArray[np.float64]:  # segments y[i:j]
        m = j - i
        return (s2[j] - s2[i]) - (s1[j] - s1[i]) ** 2 / np.maximum(m, 1)

    best = np.full((count + 1, n + 1), np.inf)
    back = np.zeros((count + 1, n + 1), dtype=int)
    best[0, 0] = 0.0
    for k in range(1, count + 1):
        for j in range(k * min_length, n + 1):
            i = np.arange((k - 1) * min_length, j - min_length + 1)
            total = best[k - 1, i] + cost(i, j)
            pick = int(np.argmin(total))
            best[k, j], back[k, j] = total[pick], i[pick]
    cuts, j = [], n
    for k in range(count, 0, -1):
        j = int(back[k, j])
        cuts.append(j)
    return sorted(cuts)[1:]


def fit_segments(
    track: Track,
    events: JumpEvents,
    mass: float,
    *,
    max_segments: int = 4,
    min_duration: float = 4.0,
    temperature_offset: float = 0.0,
    atmosphere: Atmosphere | None = None,
    gravity: float = STANDARD_GRAVITY,
) -> list[DragFit]:
    """The freefall split into segments of constant drag area, each fitted (see the module).

    Parameters
    ----------
    track : Track
        The GNSS track.
    events : JumpEvents
        Its events: the freefall from the first fix at :data:`MIN_FIT_SPEED` after the exit to
        the deployment is split.
    mass : float
        Exit weight [kg].
    max_segments : int
        The most segments to consider, 1 to 8.
    min_duration : float
        The shortest segment [s].
    temperature_offset, atmosphere, gravity
        As in :func:`drag_area_per_fix`.

    Returns
    -------
    list of DragFit
        In time order; empty when the log has no freefall.
    """
    check_range("max_segments", max_segments, 1, 8, "")
    if events.exit_time is None or events.deploy_time is None:
        return []
    area = drag_area_per_fix(
        track, mass, temperature_offset=temperature_offset, atmosphere=atmosphere, gravity=gravity
    )
    use = (
        (track.time > events.exit_time)
        & (track.time < events.deploy_time - 0.5)
        & (track.velD >= MIN_FIT_SPEED)
    )
    use &= np.isfinite(area) & (area > 0)
    index = np.nonzero(use)[0]
    if len(index) < 8:
        return []
    y = np.log(area[index])
    rate = track.rate
    min_length = max(round(min_duration * rate), 4)
    n = len(y)
    scores = []
    for count in range(1, max_segments + 1):
        if count * min_length > n:
            break
        cuts = _partition(y, count, min_length)
        pieces = np.split(y, cuts)
        rss = sum(float(np.sum((p - p.mean()) ** 2)) for p in pieces)
        bic = n * np.log(max(rss, 1e-12) / n) + 2 * count * np.log(n)
        scores.append((bic, cuts))
    cuts = min(scores, key=lambda item: item[0])[1]
    bounds = [0, *cuts, n]
    fits = []
    for a, b in itertools.pairwise(bounds):
        start, end = track.time[index[a]], track.time[index[b - 1]]
        fits.append(
            fit_drag_area(
                track,
                mass,
                start,
                end,
                temperature_offset=temperature_offset,
                atmosphere=atmosphere,
                gravity=gravity,
            )
        )
    return fits
