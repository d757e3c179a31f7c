"""A jumper whose body position changes: the freefall drag area as a schedule in time or height.

A speed skydiver goes head-down, then belly; a jumper tracks, then flattens out. The schedule's
rows are (time after exit [s] or height above ground [m], the drag area there over the jumper's
own [-]); between rows the factor is linear (``SCHEDULE_*_LINEAR``: a smooth change of position)
or held (``SCHEDULE_*_STEP``: a change at the row), and beyond them constant. Each row ends a
segment (a time, or an ``EV_LEVEL`` height), and a segment evaluates its own piece: the
right-hand side stays smooth within it, as RK4's order needs.
"""

from __future__ import annotations

import numpy as np

from . import layout as L
from .jit import jit


@jit(inline=True)
def schedule_factor(t, h, q, qi):
    """The jumper's drag area over its own [-] at (t, h): the segment's piece of the schedule."""
    if qi[L.QI_SCHEDULE] == L.SCHEDULE_NONE:
        return 1.0
    kind = qi[L.QI_SCHEDULE]
    x = t if kind == L.SCHEDULE_TIME_LINEAR or kind == L.SCHEDULE_TIME_STEP else h - q[L.Q_GROUND]
    return q[L.Q_SCHEDULE_FACTOR] + q[L.Q_SCHEDULE_SLOPE] * (x - q[L.Q_SCHEDULE_AT])


@jit()
def fix_schedule(t, h, ji, schedule, q, qi):
    """Fix the segment's piece of the schedule at (t, h); (next time row after t [s] or +inf,
    next height row below h as an altitude [m] or -inf)."""
    kind = ji[L.JI_SCHEDULE]
    qi[L.QI_SCHEDULE] = kind
    n = schedule.shape[0]
    if kind == L.SCHEDULE_NONE or n == 0:
        qi[L.QI_SCHEDULE] = L.SCHEDULE_NONE
        return np.inf, -np.inf
    by_time = kind == L.SCHEDULE_TIME_LINEAR or kind == L.SCHEDULE_TIME_STEP
    linear = kind == L.SCHEDULE_TIME_LINEAR or kind == L.SCHEDULE_HEIGHT_LINEAR
    # Time rows increase with x; height rows are crossed going down, so x is read backwards.
    x = t if by_time else h - q[L.Q_GROUND]
    sign = 1.0 if by_time else -1.0
    row = -1  # the last row at or before x (in the direction of travel)
    for k in range(n):
        if sign * schedule[k, 0] <= sign * x + L.ON_BREAKPOINT:
            row = k
    q[L.Q_SCHEDULE_SLOPE] = 0.0
    if row < 0:
        q[L.Q_SCHEDULE_AT], q[L.Q_SCHEDULE_FACTOR] = schedule[0, 0], schedule[0, 1]
    else:
        q[L.Q_SCHEDULE_AT], q[L.Q_SCHEDULE_FACTOR] = schedule[row, 0], schedule[row, 1]
        if linear and row + 1 < n:
            width = schedule[row + 1, 0] - schedule[row, 0]
            q[L.Q_SCHEDULE_SLOPE] = (schedule[row + 1, 1] - schedule[row, 1]) / width
    following = row + 1
    if following >= n:
        return np.inf, -np.inf
    if by_time:
        return schedule[following, 0], -np.inf
    return np.inf, q[L.Q_GROUND] + schedule[following, 0]
