"""What a segment with horizontal motion flies in: the wind's table cell and the heading command.

The wind is linear in altitude between a table's levels and constant beyond them, so its
levels are kinks of the right-hand side; a landing pattern's legs change the heading command at
given heights. Both end segments (the ``EV_LEVEL`` event), and each segment evaluates one
smooth formula: its wind cell's line and its leg's command, fixed here at the segment's start.

Steering (``JI_STEERING``), once a canopy with lift is open; in freefall a lifting jumper (a
wingsuit, a tracking suit) flies its flight plan: a heading from exit, and up to two turns onto
new headings at given heights above ground (each height ends a segment, as a pattern's legs do):

- ``STEER_FIXED``: the canopy's heading;
- ``STEER_INTO_WIND``: facing the wind at the canopy's height (the fixed heading in calm air);
- ``STEER_TARGET``: toward the target, facing the wind over it;
- ``STEER_PATTERN``: above the downwind leg's height, toward the point the downwind leg starts
  from (:func:`skydyn.models.flight.pattern_entry`: where the legs flown at the canopy's steady
  glide through the wind end at the target); then the downwind leg (with the wind), base (90°
  from final, on the pattern's hand) and final (to the target, which is into the wind), the legs
  entered at heights above ground (FLIGHT-REFERENCE.md §2: 1 000, 600 and 300 ft).
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .jit import jit


@jit()
def fix_wind(h, winds, q):
    """Fix the segment's wind cell at altitude h [m]; the table's level below it, or -inf.

    A state on a level (within ``ON_BREAKPOINT``) belongs to the cell below, where it is going.
    """
    n = winds.shape[0]
    q[L.Q_WIND_EAST_SLOPE] = 0.0
    q[L.Q_WIND_NORTH_SLOPE] = 0.0
    if n == 0:
        q[L.Q_WIND_ALTITUDE] = 0.0
        q[L.Q_WIND_EAST] = 0.0
        q[L.Q_WIND_NORTH] = 0.0
        return -np.inf
    below = -1
    for k in range(n):
        if winds[k, L.W_ALTITUDE] < h - L.ON_BREAKPOINT:
            below = k
    if below < 0 or below == n - 1:
        row = 0 if below < 0 else n - 1
        q[L.Q_WIND_ALTITUDE] = winds[row, L.W_ALTITUDE]
        q[L.Q_WIND_EAST] = winds[row, L.W_EAST]
        q[L.Q_WIND_NORTH] = winds[row, L.W_NORTH]
        return -np.inf if below < 0 else winds[row, L.W_ALTITUDE]
    z0 = winds[below, L.W_ALTITUDE]
    width = winds[below + 1, L.W_ALTITUDE] - z0
    q[L.Q_WIND_ALTITUDE] = z0
    q[L.Q_WIND_EAST] = winds[below, L.W_EAST]
    q[L.Q_WIND_NORTH] = winds[below, L.W_NORTH]
    q[L.Q_WIND_EAST_SLOPE] = (winds[below + 1, L.W_EAST] - winds[below, L.W_EAST]) / width
    q[L.Q_WIND_NORTH_SLOPE] = (winds[below + 1, L.W_NORTH] - winds[below, L.W_NORTH]) / width
    return z0


@jit(inline=True)
def _heading(q, angle):
    q[L.Q_HEADING_EAST] = math.sin(angle)
    q[L.Q_HEADING_NORTH] = math.cos(angle)


@jit()
def canopy_flying(qi, canopy_f, canopy_i, opened):
    """Whether an open canopy has lift (it is steered)."""
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        if canopy_i[c, L.CI_FLIES] != 0 or canopy_f[c, L.CF_LIFT_AREA] != 0.0:
            return True
    return False


@jit()
def freefall_leg(h, jf, q):
    """Fix a lifting jumper's freefall heading at altitude h, its flight plan's leg there; the next
    turn's altitude below, or -inf. A jumper without lift has no plan (nothing to steer)."""
    ground = jf[L.JF_GROUND]
    height = h - ground - L.ON_BREAKPOINT
    heading = jf[L.JF_FREEFALL_HEADING]
    turn_2, turn_3 = jf[L.JF_FREEFALL_TURN_2], jf[L.JF_FREEFALL_TURN_3]
    below = -np.inf
    if jf[L.JF_JUMPER_LIFT_AREA] != 0.0 and turn_2 > 0.0:
        if height > turn_2:
            below = ground + turn_2
        else:
            heading = jf[L.JF_FREEFALL_HEADING_2]
            if turn_3 > 0.0:
                if height > turn_3:
                    below = ground + turn_3
                else:
                    heading = jf[L.JF_FREEFALL_HEADING_3]
    _heading(q, heading)
    return below


@jit()
def fix_command(h, jf, ji, m):
    """Fix the segment's heading command at altitude h; the next pattern height or freefall turn
    below, or -inf."""
    q, qi = m[0], m[1]
    flying = canopy_flying(qi, m[5], m[6], m[7])
    qi[L.QI_LIFT] = 1 if flying or jf[L.JF_JUMPER_LIFT_AREA] != 0.0 else 0
    if not flying:
        qi[L.QI_COMMAND] = L.COMMAND_FIXED
        return freefall_leg(h, jf, q)
    _heading(q, jf[L.JF_HEADING])
    steering = ji[L.JI_STEERING]
    q[L.Q_COMMAND_ANGLE] = 0.0
    if steering == L.STEER_FIXED:
        qi[L.QI_COMMAND] = L.COMMAND_FIXED
        return -np.inf
    if steering == L.STEER_INTO_WIND:
        qi[L.QI_COMMAND] = L.COMMAND_WIND
        return -np.inf
    q[L.Q_TARGET_EAST] = jf[L.JF_TARGET_EAST]
    q[L.Q_TARGET_NORTH] = jf[L.JF_TARGET_NORTH]
    if steering == L.STEER_TARGET:
        qi[L.QI_COMMAND] = L.COMMAND_TARGET
        return -np.inf
    ground = jf[L.JF_GROUND]
    height = h - ground - L.ON_BREAKPOINT
    qi[L.QI_COMMAND] = L.COMMAND_WIND
    if height > jf[L.JF_DOWNWIND_HEIGHT]:
        # Holding toward the downwind leg's start, from which the legs end at the target.
        qi[L.QI_COMMAND] = L.COMMAND_TARGET
        q[L.Q_TARGET_EAST] = jf[L.JF_ENTRY_EAST]
        q[L.Q_TARGET_NORTH] = jf[L.JF_ENTRY_NORTH]
        return ground + jf[L.JF_DOWNWIND_HEIGHT]
    if height > jf[L.JF_BASE_HEIGHT]:
        q[L.Q_COMMAND_ANGLE] = math.pi
        return ground + jf[L.JF_BASE_HEIGHT]
    if height > jf[L.JF_FINAL_HEIGHT]:
        q[L.Q_COMMAND_ANGLE] = jf[L.JF_HAND] * 0.5 * math.pi
        return ground + jf[L.JF_FINAL_HEIGHT]
    qi[L.QI_COMMAND] = L.COMMAND_TARGET  # final: at the target, facing the wind over it
    return -np.inf


@jit()
def fix_flight(y, jf, ji, winds, m):
    """Fix the segment's wind and heading command; the next level below (an ``EV_LEVEL``), or -inf."""
    if m[1][L.QI_STATE] == L.VERTICAL_STATE:
        return -np.inf
    h = y[L.ALTITUDE]
    level = fix_wind(h, winds, m[0])
    leg = fix_command(h, jf, ji, m)
    return leg if leg > level else level
