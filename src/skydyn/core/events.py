"""Events: scalar functions of (t, y) whose zeros are located within an RK4 step.

An event is located by root-finding on the step length: the event time is the ``t + delta``
at which one RK4 step of length ``delta`` from the step's start puts the event function at
zero. The located state is a point of the RK4 solution itself (local error O(delta^5)), and a
segment that restarts there loses the method no order. The root finder is scipy's ``brentq``
(R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4; scipy's
``Zeros/brentq.c``), transcribed so that it evaluates in the same order and returns the same
float, to ``xtol = 1e-14`` and ``rtol = 4 eps``.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .jit import jit
from .rhs import derivative_at, mach_number
from .rk4 import rk4_step
from .triggers import trigger_value


@jit()
def event_value(kind, c, level, t, y, scratch, m):
    """The value of an event at (t, y): ``level`` is a layer's altitude or a Mach-table node."""
    if kind == L.EV_GROUND:
        return y[L.ALTITUDE] - m[0][L.Q_GROUND]
    if kind == L.EV_MAX_SPEED:
        derivative_at(t, y, scratch, 0, m)
        return scratch[0, L.DOWNWARD_SPEED]
    if kind == L.EV_DEPLOY:
        return trigger_value(m[5], m[6], c, t, y)
    if kind == L.EV_LAYER or kind == L.EV_LEVEL:
        return y[L.ALTITUDE] - level
    if kind == L.EV_SPEED:
        return y[L.DOWNWARD_SPEED] - level
    mach = mach_number(y, m)
    return mach - 1.0 if kind == L.EV_MACH1 else mach - level


@jit(inline=True)
def crossed(direction, before, after):
    """Whether values at a step's two ends bracket a crossing: -1 downward, +1 upward, 0 either."""
    if direction <= 0 and before > 0.0 >= after:
        return True
    return direction >= 0 and before < 0.0 <= after


@jit(inline=True)
def signbit(x):
    """Whether x is negative (or -0.0)."""
    return math.copysign(1.0, x) < 0.0


@jit()
def locate(kind, c, level, t, y, step, fa, fb, y_hit, scratch, m):
    """(delta, outcome): the step length in [0, step] at which one RK4 step puts the event at zero.

    ``fa`` and ``fb`` are the event at delta = 0 and delta = step; ``y_hit`` receives scratch
    states. ``outcome`` is ``ROOT_OK`` or why no root was found.
    """
    xpre = 0.0
    xcur = step
    fpre = fa
    fcur = fb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    if fpre == 0.0:
        return xpre, L.ROOT_OK
    if fcur == 0.0:
        return xcur, L.ROOT_OK
    if signbit(fpre) == signbit(fcur):
        return np.nan, L.ROOT_SIGN
    for _ in range(L.BRENT_ITERATIONS):
        if fpre != 0.0 and fcur != 0.0 and signbit(fpre) != signbit(fcur):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = (L.BRENT_XTOL + L.BRENT_RTOL * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur, L.ROOT_OK
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            bound = 3.0 * abs(sbis) - delta
            if abs(spre) < bound:
                bound = abs(spre)
            if 2.0 * abs(stry) < bound:
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        rk4_step(t, y, xcur, y_hit, scratch, m)
        fcur = event_value(kind, c, level, t + xcur, y_hit, scratch, m)
        if math.isnan(fcur):
            return np.nan, L.ROOT_NAN
    return xcur, L.ROOT_CONVERGENCE
