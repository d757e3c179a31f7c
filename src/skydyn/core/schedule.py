"""A jumper whose body position changes: the freefall drag area as a schedule.

A speed skydiver goes head-down, then belly; a jumper tracks, then flattens out. The schedule's
rows are (time after exit [s], height above ground [m] or downward speed [m/s], the drag area
there over the jumper's own [-]); between rows the factor is linear (``SCHEDULE_*_LINEAR``: a
smooth change of position) or held (``SCHEDULE_*_STEP``: a change at the row), and beyond them
constant. Each row ends a segment (a time, an ``EV_LEVEL`` height, or an ``EV_SPEED`` speed
crossed either way), and a segment evaluates its own piece: the right-hand side stays smooth
within it, as RK4's order needs.
"""

from __future__ import annotations

import numpy as np

from . import layout as L
from .jit import jit


@jit(inline=True)
def schedule_factor(t, y, q, qi):
    """The jumper's drag area over its own [-] at (t, y): the segment's piece of the schedule."""
    kind = qi[L.QI_SCHEDULE]
    if kind == L.SCHEDULE_NONE:
        return 1.0
    if kind == L.SCHEDULE_TIME_LINEAR or kind == L.SCHEDULE_TIME_STEP:
        x = t
    elif kind == L.SCHEDULE_HEIGHT_LINEAR or kind == L.SCHEDULE_HEIGHT_STEP:
        x = y[L.ALTITUDE] - q[L.Q_GROUND]
    else:
        x = y[L.DOWNWARD_SPEED]
    return q[L.Q_SCHEDULE_FACTOR] + q[L.Q_SCHEDULE_SLOPE] * (x - q[L.Q_SCHEDULE_AT])


@jit()
def _speed_piece(v, rising, schedule, linear, q):
    """A speed schedule's piece: the rows around speed v [m/s] (on a row, the side it is going)."""
    n = schedule.shape[0]
    row = -1
    for k in range(n):
        x = schedule[k, 0]
        if x < v - L.ON_BREAKPOINT or (abs(x - v) <= L.ON_BREAKPOINT and rising):
            row = k
    q[L.Q_SCHEDULE_BELOW] = schedule[row, 0] if row >= 0 else -np.inf
    q[L.Q_SCHEDULE_ABOVE] = schedule[row + 1, 0] if row + 1 < n else np.inf
    q[L.Q_SCHEDULE_SLOPE] = 0.0
    first = max(row, 0)
    q[L.Q_SCHEDULE_AT], q[L.Q_SCHEDULE_FACTOR] = schedule[first, 0], schedule[first, 1]
    if linear and 0 <= row < n - 1:
        width = schedule[row + 1, 0] - schedule[row, 0]
        q[L.Q_SCHEDULE_SLOPE] = (schedule[row + 1, 1] - schedule[row, 1]) / width


@jit()
def fix_schedule(t, y, rising, ji, schedule, q, qi):
    """Fix the segment's piece of the schedule at (t, y) (``rising``: the speed is increasing);
    (next time row after t [s] or +inf, next height row below as an altitude [m] or -inf). A
    speed schedule's rows around the speed are ``Q_SCHEDULE_BELOW``/``ABOVE`` (``EV_SPEED``)."""
    kind = ji[L.JI_SCHEDULE]
    qi[L.QI_SCHEDULE] = kind
    n = schedule.shape[0]
    if kind == L.SCHEDULE_NONE or n == 0:
        qi[L.QI_SCHEDULE] = L.SCHEDULE_NONE
        return np.inf, -np.inf
    if kind == L.SCHEDULE_SPEED_LINEAR or kind == L.SCHEDULE_SPEED_STEP:
        _speed_piece(y[L.DOWNWARD_SPEED], rising, schedule, kind == L.SCHEDULE_SPEED_LINEAR, q)
        return np.inf, -np.inf
    h = y[L.ALTITUDE]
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
