"""Speed skydiving scores from a track, by FlySight Viewer's rules.

The rules (FlySight Viewer's speed-skydiving mode, its PRs; the constants as in the FAI/ISC
competition rules and SSScoring's ``constants.py``): the performance window runs from the exit
down 2 256 m, or to the breakoff altitude of 1 707 m above the ground if that comes first; the
score is the fastest mean vertical speed over any 3 s in it, the height lost over 3 s divided by
3 s (heights interpolated linearly between fixes); the validation window is the bottom 1 006 m of
the performance window, and the jump is valid when the score error 1.960·√2·vAcc/3 s stays below
3 m/s at every fix in it. An exit above 14 000 ft (4 267.2 m) above the ground is over the
rules' maximum (FAI Competition Rules, Speed Skydiving, 5.3).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .events import JumpEvents
from .flysight import Track

__all__ = [
    "BREAKOFF_HEIGHT",
    "MAX_EXIT_HEIGHT",
    "PERFORMANCE_WINDOW",
    "SCORE_ERROR_LIMIT",
    "SCORING_TIME",
    "VALIDATION_WINDOW",
    "SpeedScore",
    "speed_score",
]

BREAKOFF_HEIGHT = 1707.0
"""Breakoff altitude above the ground [m]."""
PERFORMANCE_WINDOW = 2256.0
"""Height of the performance window below the exit [m]."""
VALIDATION_WINDOW = 1006.0
"""Height of the validation window at the bottom of the performance window [m]."""
SCORING_TIME = 3.0
"""The averaging time of the score [s]."""
SCORE_ERROR_LIMIT = 3.0
"""Largest allowed score error 1.960·√2·vAcc/3 s in the validation window [m/s]."""
MAX_EXIT_HEIGHT = 14000.0 * 0.3048
"""Highest exit above the ground the rules allow [m] (14 000 ft)."""


@dataclass(frozen=True)
class SpeedScore:
    """A speed jump's score.

    Attributes
    ----------
    score : float or None
        The fastest 3-s mean vertical speed in the performance window [m/s]; None without a
        freefall reaching the window.
    score_time : float or None
        Start of the scoring 3 s [s, the track's clock].
    window_top, window_bottom, validation_top : float or None
        Heights above the ground of the performance window's top (the exit) and bottom, and of the
        validation window's top [m].
    max_score_error : float or None
        Largest 1.960·√2·vAcc/3 s in the validation window [m/s].
    valid : bool
        Whether the score stands: a full window, the score error under the limit.
    reasons : tuple of str
        Why it does not, and what the rules would flag without voiding the score (an exit over
        the maximum or too low for a full window: FlySight Viewer scores such jumps).
    """

    score: float | None
    score_time: float | None = None
    window_top: float | None = None
    window_bottom: float | None = None
    validation_top: float | None = None
    max_score_error: float | None = None
    valid: bool = False
    reasons: tuple[str, ...] = field(default_factory=tuple)


def speed_score(track: Track, events: JumpEvents) -> SpeedScore:
    """Score a speed jump (see the module's description for the rules).

    Parameters
    ----------
    track : Track
        The GNSS track.
    events : JumpEvents
        Its events (exit and ground elevation needed).
    """
    if events.exit_time is None or events.exit_altitude is None or events.ground_elevation is None:
        return SpeedScore(score=None, reasons=("no exit or no ground elevation in the log",))
    ground = events.ground_elevation
    top = events.exit_altitude - ground
    bottom = max(top - PERFORMANCE_WINDOW, BREAKOFF_HEIGHT)
    reasons: list[str] = []
    if top > MAX_EXIT_HEIGHT:
        reasons.append(f"exit {top:.0f} m above the ground is over the maximum {MAX_EXIT_HEIGHT:.1f} m")
    if top - PERFORMANCE_WINDOW < BREAKOFF_HEIGHT:
        reasons.append(
            f"exit {top:.0f} m is below {PERFORMANCE_WINDOW + BREAKOFF_HEIGHT:.0f} m: the window is short"
        )
    t, h = track.time, track.hMSL - ground
    end = events.deploy_time if events.deploy_time is not None else t[-1]
    inside = (t >= events.exit_time) & (t <= end) & (h >= bottom)
    if np.count_nonzero(inside) < 2:
        return SpeedScore(
            score=None, window_top=top, window_bottom=bottom, reasons=(*reasons, "no fixes in the window")
        )
    last = float(t[inside][-1])
    if t[inside][-1] < t[-1]:  # the window ends where the height crosses its bottom
        k = int(np.nonzero(inside)[0][-1])
        last = float(t[k] + (h[k] - bottom) * (t[k + 1] - t[k]) / (h[k] - h[k + 1]))
    fixes = t[inside]
    starts = np.unique(np.concatenate((fixes, fixes - SCORING_TIME, [events.exit_time, last - SCORING_TIME])))
    starts = starts[(starts >= events.exit_time) & (starts + SCORING_TIME <= last + 1e-9)]
    if len(starts) == 0:
        return SpeedScore(
            score=None, window_top=top, window_bottom=bottom, reasons=(*reasons, "window under 3 s")
        )
    speeds = (np.interp(starts, t, h) - np.interp(starts + SCORING_TIME, t, h)) / SCORING_TIME
    best = int(np.argmax(speeds))
    validation_top = bottom + VALIDATION_WINDOW
    in_validation = inside & (h <= validation_top)
    error = 1.960 * np.sqrt(2.0) * track.vAcc[in_validation] / SCORING_TIME
    max_error = float(error.max()) if len(error) else float("nan")
    gaps = np.diff(fixes).max(initial=0.0)
    valid = bool(len(error) and max_error < SCORE_ERROR_LIMIT and gaps < 1.0)
    if len(error) and max_error >= SCORE_ERROR_LIMIT:
        reasons.append(
            f"score error {max_error:.2f} m/s in the validation window is over {SCORE_ERROR_LIMIT:g} m/s"
        )
    if gaps >= 1.0:
        reasons.append(f"a {gaps:.1f} s gap in the performance window")
    return SpeedScore(
        score=float(speeds[best]),
        score_time=float(starts[best]),
        window_top=top,
        window_bottom=bottom,
        validation_top=validation_top,
        max_score_error=max_error,
        valid=valid,
        reasons=tuple(reasons),
    )
