"""Exit separation: the least time between two groups' exits for a separation at opening.

The separation between exit points is the aircraft's ground speed times the exit interval (R,
Skratch); the interval for a separation D at opening is D over the aircraft's ground speed less the
canopy's along the run (sf-jumprun's ``calculateExitSeparation``, after S. Geens' APF Instructor A
thesis "Exit Separation"; FLIGHT-REFERENCE.md §1). The canopy of the group before is taken flying
along the run, toward the next group's opening point: the critical case; when the later group
opens first, its canopy is taken flying back along the run, toward the earlier group's.
"""

from __future__ import annotations

import math

from ...constants import FOOT
from ...models.wind import WindProfile
from .flights import KindFlight, unit

__all__ = [
    "GROUP_SEPARATION",
    "LOW_RELATIVE_SPEED",
    "MIN_RELATIVE_SPEED",
    "SOLO_SEPARATION",
    "canopy_velocity",
    "exit_interval",
]

#: USPA guidance (via skydiveschool.org; FLIGHT-REFERENCE.md §1): ground separation at opening
#: between solo jumpers, and between small groups [m].
SOLO_SEPARATION = 1000 * FOOT
GROUP_SEPARATION = 1500 * FOOT
#: sf-jumprun's relative speeds [m/s]: below the first, separation times get long; at or below the
#: second, no usable separation exists.
LOW_RELATIVE_SPEED = 15.0
MIN_RELATIVE_SPEED = 5.0


def canopy_velocity(
    flight: KindFlight, wind: WindProfile, track: float, toward: float = 1.0
) -> tuple[float, float]:
    """A group's canopy ground velocity after opening (east, north) [m/s]: flying along the jump run
    (``toward = 1``: toward the opening points of the groups after it) or back along it
    (``toward = -1``: toward those of the groups before it) at its steady forward airspeed, in the
    wind at its opening height."""
    d = unit(track)
    w = wind.at(flight.opening_altitude)
    return toward * flight.canopy_speed * d[0] + w[0], toward * flight.canopy_speed * d[1] + w[1]


def exit_interval(
    earlier: KindFlight,
    later: KindFlight,
    ground_speed: float,
    canopy_velocity: tuple[tuple[float, float], tuple[float, float]],
    track: float,
    separation: float,
) -> float:
    """The least time [s] between two groups' exits for ``separation`` [m] at the later opening.

    ``canopy_velocity`` is (the earlier group's canopy ground velocity flying toward the later
    group's opening point, the later group's flying toward the earlier's) (east, north) [m/s].
    Exiting ``dt`` apart, the later group opens at V d dt + x2 (V the aircraft's ground speed along
    the run's unit vector d, x the opening offsets, T the opening times) while the earlier canopy
    is at x1 + v1 (dt + T2 - T1): the separation is |(V d - v1) dt + x2 - x1 - v1 (T2 - T1)|; when
    the later group opens first, v2 replaces v1 (its canopy has flown T1 - T2 - dt when the earlier
    one opens). The interval is the least ``dt`` >= 0 beyond which
    it stays at least ``separation``; in a uniform wind with the run along it and groups of one
    kind, ``separation / (V - v.d)``. ``inf`` when the two never draw apart.
    """
    d = unit(track)
    boundary = earlier.opening_time - later.opening_time  # dt at which both open at once
    close: list[tuple[float, float]] = []
    lag = later.opening_time - earlier.opening_time
    for v, (low, high) in (
        (canopy_velocity[0], (boundary, math.inf)),
        (canopy_velocity[1], (-math.inf, boundary)),
    ):
        # The canopy open first moves at v while the other falls: the same form either way.
        a = (ground_speed * d[0] - v[0], ground_speed * d[1] - v[1])
        b = (
            later.opening[0] - earlier.opening[0] - v[0] * lag,
            later.opening[1] - earlier.opening[1] - v[1] * lag,
        )
        too_close = _inside(a, b, separation)
        if too_close is not None:
            t0, t1 = max(too_close[0], low), min(too_close[1], high)
            if t0 < t1:
                close.append((t0, t1))
    return max([0.0, *(t1 for _, t1 in close)])


def _inside(a: tuple[float, float], b: tuple[float, float], radius: float) -> tuple[float, float] | None:
    """The times t with |a t + b| < radius: an open interval, or None."""
    aa = a[0] * a[0] + a[1] * a[1]
    ab = a[0] * b[0] + a[1] * b[1]
    bb = b[0] * b[0] + b[1] * b[1] - radius * radius
    if aa == 0.0:
        return (-math.inf, math.inf) if bb < 0.0 else None
    disc = ab * ab - aa * bb
    if disc <= 0.0:
        return None
    root = math.sqrt(disc)
    return (-ab - root) / aa, (-ab + root) / aa
