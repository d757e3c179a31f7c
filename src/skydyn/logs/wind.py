"""The day's wind from canopy turns, and the canopy's trim flight corrected for it.

A canopy turning at a constant airspeed in a uniform wind traces, in ground velocity, a circle
whose centre is the wind and whose radius is the horizontal airspeed; a least-squares circle fit
of the ground velocity over each full turn gives both (FlySight Viewer Qt PR #30's method; the
algebraic fit of Kåsa, *IEEE Trans. Instrum. Meas.* IM-25, 1976). A turn is a stretch under canopy
in which the ground track's heading turns through 360° within 40 s. Trim flight: stretches of at
least 5 s whose heading changes by under 5°/s; the airspeed is the ground velocity less the wind,
the glide ratio horizontal airspeed over sink rate (medians over all straight fixes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .events import JumpEvents, local_slope
from .flysight import Track

__all__ = ["CanopyPolar", "WindFit", "canopy_polar", "circle_fit", "estimate_wind", "find_turns"]


@dataclass(frozen=True)
class WindFit:
    """Wind and airspeed from one turn (or their mean over turns).

    Attributes
    ----------
    east, north : float
        Wind velocity components (where the air goes) [m/s].
    airspeed : float
        Horizontal airspeed in the turn [m/s].
    rms_residual : float
        Root-mean-square distance of the ground velocities from the circle [m/s].
    start, end : float
        The turn [s, the track's clock]; for a mean, the first start and last end.
    altitude : float
        Mean height of the turn above mean sea level [m].
    turns : int
        Turns fitted.
    """

    east: float
    north: float
    airspeed: float
    rms_residual: float
    start: float
    end: float
    altitude: float
    turns: int = 1

    @property
    def speed(self) -> float:
        """Wind speed [m/s]."""
        return float(np.hypot(self.east, self.north))

    @property
    def direction(self) -> float:
        """Where the wind comes from, clockwise from north [deg], as weather reports give it."""
        return float(np.degrees(np.arctan2(-self.east, -self.north)) % 360.0)


@dataclass(frozen=True)
class CanopyPolar:
    """A canopy's trim flight from straight stretches, wind removed.

    Attributes
    ----------
    airspeed : float
        Horizontal airspeed [m/s] (median).
    sink_rate : float
        Downward speed [m/s] (median).
    glide_ratio : float
        Horizontal airspeed over sink rate.
    fixes : int
        Straight-flight fixes used.
    wind_corrected : bool
        Whether a fitted wind was removed (otherwise ground speeds are used as they are).
    """

    airspeed: float
    sink_rate: float
    glide_ratio: float
    fixes: int
    wind_corrected: bool


def circle_fit(x: NDArray[np.float64], y: NDArray[np.float64]) -> tuple[float, float, float, float]:
    """Least-squares circle through points: (centre x, centre y, radius, rms distance from it).

    Examples
    --------
    >>> a = np.linspace(0, 2 * np.pi, 20)
    >>> [round(v, 6) for v in circle_fit(3 + 10 * np.cos(a), -2 + 10 * np.sin(a))[:3]]
    [3.0, -2.0, 10.0]
    """
    matrix = np.column_stack([2.0 * x, 2.0 * y, np.ones_like(x)])
    (cx, cy, c), *_ = np.linalg.lstsq(matrix, x * x + y * y, rcond=None)
    radius = float(np.sqrt(c + cx * cx + cy * cy))
    rms = float(np.sqrt(np.mean((np.hypot(x - cx, y - cy) - radius) ** 2)))
    return float(cx), float(cy), radius, rms


def _canopy_span(track: Track, events: JumpEvents) -> NDArray[np.bool_]:
    start = events.opening_time if events.opening_time is not None else -np.inf
    end = events.landing_time if events.landing_time is not None else np.inf
    return (track.time > start + 5.0) & (track.time < end - 5.0) & (track.ground_speed > 2.0)


def find_turns(track: Track, events: JumpEvents, max_duration: float = 40.0) -> list[tuple[int, int]]:
    """Index spans [i, j) of full (360°) turns under canopy, each within ``max_duration`` [s]."""
    canopy = _canopy_span(track, events)
    heading = np.unwrap(np.arctan2(track.velE, track.velN))
    turns: list[tuple[int, int]] = []
    i, n = 0, len(track)
    while i < n:
        if not canopy[i]:
            i += 1
            continue
        turned = np.abs(heading[i:] - heading[i])
        done = np.nonzero(turned >= 2.0 * np.pi)[0]
        if len(done) == 0:
            break
        j = i + int(done[0])
        if track.time[j] - track.time[i] <= max_duration and np.all(canopy[i : j + 1]):
            turns.append((i, j + 1))
            i = j + 1
        else:
            i += 1
    return turns


def estimate_wind(track: Track, events: JumpEvents) -> tuple[WindFit | None, list[WindFit]]:
    """The mean wind over all canopy turns (None without turns), and each turn's fit."""
    fits = []
    for i, j in find_turns(track, events):
        cx, cy, radius, rms = circle_fit(track.velE[i:j], track.velN[i:j])
        fits.append(
            WindFit(
                cx,
                cy,
                radius,
                rms,
                float(track.time[i]),
                float(track.time[j - 1]),
                float(np.mean(track.hMSL[i:j])),
            )
        )
    if not fits:
        return None, []
    mean = WindFit(
        east=float(np.mean([f.east for f in fits])),
        north=float(np.mean([f.north for f in fits])),
        airspeed=float(np.mean([f.airspeed for f in fits])),
        rms_residual=float(np.sqrt(np.mean([f.rms_residual**2 for f in fits]))),
        start=fits[0].start,
        end=fits[-1].end,
        altitude=float(np.mean([f.altitude for f in fits])),
        turns=len(fits),
    )
    return mean, fits


def canopy_polar(track: Track, events: JumpEvents, wind: WindFit | None = None) -> CanopyPolar | None:
    """Trim airspeed, sink rate and glide from straight canopy flight (None without any)."""
    canopy = _canopy_span(track, events)
    heading = np.unwrap(np.arctan2(track.velE, track.velN))
    turning = np.abs(np.degrees(local_slope(track.time, heading, 2.5)))
    straight = canopy & (turning < 5.0)
    edges = np.diff(np.concatenate(([0], straight.astype(int), [0])))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    keep = np.zeros(len(track), dtype=bool)
    for a, b in zip(starts, ends, strict=True):
        if track.time[b - 1] - track.time[a] >= 5.0:
            keep[a:b] = True
    if not np.any(keep):
        return None
    east = track.velE[keep] - (wind.east if wind else 0.0)
    north = track.velN[keep] - (wind.north if wind else 0.0)
    airspeed = float(np.median(np.hypot(east, north)))
    sink = float(np.median(track.velD[keep]))
    return CanopyPolar(
        airspeed,
        sink,
        airspeed / sink if sink > 0 else float("nan"),
        int(np.count_nonzero(keep)),
        wind is not None,
    )
