"""A jump's events from its GNSS track: exit, deployment, canopy open, landing, the ground.

- **Exit** (FlySight Viewer, PR #105): the first time the downward speed crosses 9.8 m/s with
  ``vAcc`` < 10 m, in a fall that goes on to at least :data:`FREEFALL_SPEED`, extrapolated back
  along the acceleration at the crossing to zero downward speed.
- **Deployment**: the start of the sustained deceleration that ends the freefall: from the first
  fix after the freefall's peak slower than :data:`CANOPY_SPEED`, back while the downward
  speed's slope (a 1-s local fit) stays below −2 m/s^2.
- **Canopy open**: the first time after the peak deceleration of the opening that the
  deceleration falls below 0.5 g.
- **Landing**: the first time after the opening from which the height stays within 3 m and the
  downward speed within 1 m/s for 10 s; the **ground elevation** is the median height there.

A log without a freefall (no fall to :data:`FREEFALL_SPEED`) gives events with
``freefall = False`` and no exit, deployment or opening, not an exception.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .flysight import Track

__all__ = ["CANOPY_SPEED", "EXIT_SPEED", "FREEFALL_SPEED", "JumpEvents", "find_events", "local_slope"]

EXIT_SPEED = 9.8
"""Downward speed whose crossing marks the exit before extrapolation [m/s] (FlySight Viewer)."""
FREEFALL_SPEED = 25.0
"""A fall must reach this downward speed to count as a freefall [m/s]."""
CANOPY_SPEED = 20.0
"""Downward speed under which the jumper is under canopy after a freefall [m/s]."""


@dataclass(frozen=True)
class JumpEvents:
    """Times [s, the track's clock] and heights above mean sea level [m] of a jump's events.

    Fields are ``None`` where the log does not show the event (no freefall, a gap, the log
    ending before the landing). ``notes`` says why, one line each.
    """

    freefall: bool
    exit_time: float | None = None
    exit_altitude: float | None = None
    max_vertical_speed: float | None = None
    max_vertical_speed_time: float | None = None
    max_vertical_speed_altitude: float | None = None
    deploy_time: float | None = None
    deploy_altitude: float | None = None
    deploy_speed: float | None = None
    opening_time: float | None = None
    opening_altitude: float | None = None
    landing_time: float | None = None
    ground_elevation: float | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def freefall_time(self) -> float | None:
        """Exit to deployment [s]."""
        if self.exit_time is None or self.deploy_time is None:
            return None
        return self.deploy_time - self.exit_time

    @property
    def canopy_time(self) -> float | None:
        """Canopy open to landing [s]."""
        if self.opening_time is None or self.landing_time is None:
            return None
        return self.landing_time - self.opening_time


def local_slope(
    time: NDArray[np.float64], values: NDArray[np.float64], half_width: float
) -> NDArray[np.float64]:
    """Slope of a least-squares line through the samples within ``half_width`` of each time.

    Parameters
    ----------
    time : ndarray, shape (n,)
        Increasing sample times [s].
    values : ndarray, shape (n,)
        The samples.
    half_width : float
        Half the window [s]; windows stop at the data's ends (and span gaps as they are).

    Returns
    -------
    ndarray, shape (n,)
        The slope [unit of values per s]; NaN where a window holds fewer than 3 samples.
    """
    t = time - time[0]
    lo = np.searchsorted(t, t - half_width, side="left")
    hi = np.searchsorted(t, t + half_width, side="right")
    sums = [np.concatenate(([0.0], np.cumsum(q))) for q in (np.ones_like(t), t, values, t * t, t * values)]
    n, st, sv, stt, stv = (s[hi] - s[lo] for s in sums)
    denominator = n * stt - st * st
    with np.errstate(invalid="ignore", divide="ignore"):
        slope = (n * stv - st * sv) / denominator
    return np.where((n >= 3) & (denominator > 0), slope, np.nan)


def find_events(track: Track, ground_elevation: float | None = None) -> JumpEvents:
    """Find a jump's events in a track (see the module's description for the rules).

    Parameters
    ----------
    track : Track
        The GNSS track.
    ground_elevation : float, optional
        The landing area's elevation [m MSL], when known; default: measured at the landing.
    """
    t, v = track.time, track.velD
    notes: list[str] = []
    exit_index = _exit_crossing(track)
    if exit_index is None:
        gap = _gap_note(track)
        _, ground = _landing(track, 0, notes, ground_elevation)  # the first still stretch
        fastest = int(np.argmax(v)) if len(v) else 0
        return JumpEvents(
            freefall=False,
            max_vertical_speed=float(v[fastest]),
            max_vertical_speed_time=float(t[fastest]),
            max_vertical_speed_altitude=float(track.hMSL[fastest]),
            ground_elevation=ground,
            notes=(
                gap
                or f"no freefall: no exit (a fall from {EXIT_SPEED:g} to {FREEFALL_SPEED:g} "
                "m/s within 5 s) in the log",
                *notes,
            ),
        )
    slope = local_slope(t, v, 0.5)
    exit_time = _extrapolated_exit(t, v, slope, exit_index)
    exit_altitude = float(np.interp(exit_time, t, track.hMSL))
    end = _freefall_end(t, v, exit_index)
    if end is None:
        notes.append("the log ends in freefall")
        end = len(t) - 1
    peak = exit_index + int(np.argmax(v[exit_index : end + 1]))
    near = np.nonzero((t >= max(t[end] - 8.0, t[peak])) & (t <= t[end]))[0]
    deploy = int(near[np.nanargmin(slope[near])]) if np.any(np.isfinite(slope[near])) else end
    while deploy > peak and slope[deploy - 1] < -2.0:
        deploy -= 1
    if t[end] - t[deploy] > 15.0 or np.any(np.diff(t[deploy : end + 1]) > 2.0):
        notes.append("a gap or a slow deceleration at the opening: deployment uncertain")
    opening = _opening(t, slope, deploy, len(t))
    landing, ground = _landing(track, opening if opening is not None else end, notes, ground_elevation)
    return JumpEvents(
        freefall=True,
        exit_time=exit_time,
        exit_altitude=exit_altitude,
        max_vertical_speed=float(v[peak]),
        max_vertical_speed_time=float(t[peak]),
        max_vertical_speed_altitude=float(track.hMSL[peak]),
        deploy_time=float(t[deploy]),
        deploy_altitude=float(track.hMSL[deploy]),
        deploy_speed=float(v[deploy]),
        opening_time=None if opening is None else float(t[opening]),
        opening_altitude=None if opening is None else float(track.hMSL[opening]),
        landing_time=landing,
        ground_elevation=ground,
        notes=tuple(notes),
    )


def _exit_crossing(track: Track) -> int | None:
    """Index of the first fix at or above :data:`EXIT_SPEED` that starts a freefall, or None."""
    v = track.velD
    above = v >= EXIT_SPEED
    starts = np.nonzero(above & ~np.concatenate(([True], above[:-1])) & (track.vAcc < 10.0))[0]
    t = track.time
    for start in starts:
        soon = (t >= t[start]) & (t <= t[start] + 5.0)
        if (
            start > 0
            and t[start] - t[start - 1] < 1.0
            and np.all(v[soon] >= EXIT_SPEED)
            and v[soon].max() >= FREEFALL_SPEED
        ):
            return int(start)
    return None


def _gap_note(track: Track) -> str | None:
    """A note on a gap across which the height drops by more than 1 000 m (a freefall not logged)."""
    dt, dh = np.diff(track.time), -np.diff(track.hMSL)
    gaps = np.nonzero((dt > 5.0) & (dh > 1000.0))[0]
    if len(gaps) == 0:
        return None
    i = int(gaps[0])
    return (
        f"no freefall in the log: a {dt[i]:.0f} s gap from {track.hMSL[i]:.0f} m to "
        f"{track.hMSL[i + 1]:.0f} m MSL (t = {track.time[i]:.1f} s) spans it"
    )


def _extrapolated_exit(
    t: NDArray[np.float64], v: NDArray[np.float64], slope: NDArray[np.float64], i: int
) -> float:
    """Time of zero downward speed, back along the acceleration at the 9.8 m/s crossing [s]."""
    crossing = t[i - 1] + (EXIT_SPEED - v[i - 1]) * (t[i] - t[i - 1]) / (v[i] - v[i - 1])
    acceleration = slope[i] if np.isfinite(slope[i]) and 1.0 < slope[i] < 15.0 else 9.80665
    return float(crossing - EXIT_SPEED / acceleration)


def _freefall_end(t: NDArray[np.float64], v: NDArray[np.float64], start: int) -> int | None:
    """First fix after the fall has reached :data:`FREEFALL_SPEED` slower than :data:`CANOPY_SPEED`."""
    fast = np.nonzero(v[start:] >= FREEFALL_SPEED)[0]
    if len(fast) == 0:
        return None
    after = start + int(fast[0])
    slow = np.nonzero(v[after:] < CANOPY_SPEED)[0]
    return None if len(slow) == 0 else after + int(slow[0])


def _opening(t: NDArray[np.float64], slope: NDArray[np.float64], deploy: int, n: int) -> int | None:
    """First fix after the opening's peak deceleration with a deceleration under 0.5 g."""
    window = np.nonzero((t > t[deploy]) & (t < t[deploy] + 15.0))[0]
    if len(window) < 3:
        return None
    peak = window[np.nanargmin(slope[window])]
    later = np.nonzero((slope[peak:n] > -0.5 * 9.80665) & np.isfinite(slope[peak:n]))[0]
    return None if len(later) == 0 else int(peak + later[0])


def _landing(
    track: Track, start: int, notes: list[str], ground_elevation: float | None
) -> tuple[float | None, float | None]:
    """(landing time [s], ground elevation [m]): the first 10 s still span from ``start`` on."""
    t, h, v = track.time, track.hMSL, track.velD
    stop = np.searchsorted(t, t + 10.0)
    for i in range(start, len(t)):
        if stop[i] >= len(t) or t[stop[i] - 1] - t[i] < 9.0:
            break
        span = slice(i, stop[i])
        if np.ptp(h[span]) < 3.0 and np.max(np.abs(v[span])) < 1.0:
            ground = float(np.median(h[span])) if ground_elevation is None else ground_elevation
            return float(t[i]), ground
    notes.append("no landing found: the log ends before the jumper stands still")
    if ground_elevation is not None:
        return None, ground_elevation
    return None, None
