"""The wind a segment flies in and the speed through the air (FLIGHT-REFERENCE.md §1).

Within a segment the wind is one linear function of altitude (its table cell's, fixed at the
segment's start by :func:`skydyn.core.flightplan.fix_wind`), so the right-hand side is smooth.
"""

from __future__ import annotations

import math

from . import layout as L
from .jit import jit


@jit(inline=True)
def wind_at(h, q):
    """(east, north) [m/s]: the segment's wind at h, linear in altitude from its table cell."""
    dz = h - q[L.Q_WIND_ALTITUDE]
    return q[L.Q_WIND_EAST] + q[L.Q_WIND_EAST_SLOPE] * dz, q[L.Q_WIND_NORTH] + q[L.Q_WIND_NORTH_SLOPE] * dz


@jit(inline=True)
def airspeed(y, q):
    """|V| [m/s]: the speed relative to the air of a state with horizontal motion."""
    we, wn = wind_at(y[L.ALTITUDE], q)
    re = y[L.EAST_SPEED] - we
    rn = y[L.NORTH_SPEED] - wn
    v = y[L.DOWNWARD_SPEED]
    return math.sqrt(re * re + rn * rn + v * v)


@jit(inline=True)
def speed_through_air(y, q, qi):
    """The airspeed of a state [m/s]: |v| without horizontal motion, |V| with it."""
    if qi[L.QI_STATE] == L.VERTICAL_STATE:
        return abs(y[L.DOWNWARD_SPEED])
    return airspeed(y, q)
