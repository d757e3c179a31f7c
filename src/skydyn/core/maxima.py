"""Maxima between output points: the peak deceleration and the highest Mach number of a segment.

A tracker follows a value over a segment's output points and keeps the points before, at and
after its first maximum (as ``numpy.argmax`` picks it). The maximum is then refined on the RK4
solution between its neighbours (the dense output: one RK4 step from the output point before)
by Brent's bounded minimiser applied to the negated value — scipy's
``_minimize_scalar_bounded`` (Brent 1973, ch. 5) transcribed line by line, to
``xatol = 1e-10 max(1, hi)`` — and the larger of its result and the window's two ends is kept.
"""

from __future__ import annotations

import math

from . import layout as L
from .jit import jit
from .rhs import derivative_at, mach_number
from .rk4 import rk4_step

_SQRT_EPS = math.sqrt(2.2e-16)
_GOLDEN_MEAN = 0.5 * (3.0 - math.sqrt(5.0))

#: A tracker's slots: the best value, whether the point after it is awaited, then four points
#: (time and state): the previous point, and the window's low end, maximum and high end.
T_BEST = 0
T_WAITING = 1
T_PREVIOUS = 2
T_LOW = T_PREVIOUS + 1 + L.N_STATE
T_AT = T_LOW + 1 + L.N_STATE
T_HIGH = T_AT + 1 + L.N_STATE
N_TRACKER = T_HIGH + 1 + L.N_STATE

#: What is refined: the deceleration -dv/dt [m/s^2], or the Mach number.
DECELERATION = 0
MACH = 1


@jit(inline=True)
def _put(tracker, slot, t, y, n):
    tracker[slot] = t
    for i in range(n):
        tracker[slot + 1 + i] = y[i]


@jit(inline=True)
def _copy(tracker, source, target, n):
    for i in range(1 + n):
        tracker[target + i] = tracker[source + i]


@jit(inline=True)
def _track(tracker, first, t, y, value, n):
    if first or value > tracker[T_BEST]:
        if first:
            _put(tracker, T_LOW, t, y, n)
        else:
            _copy(tracker, T_PREVIOUS, T_LOW, n)
        tracker[T_BEST] = value
        tracker[T_WAITING] = 1.0
        _put(tracker, T_AT, t, y, n)
        _put(tracker, T_HIGH, t, y, n)
    elif tracker[T_WAITING] != 0.0:
        tracker[T_WAITING] = 0.0
        _put(tracker, T_HIGH, t, y, n)
    _put(tracker, T_PREVIOUS, t, y, n)


@jit(inline=True)
def track(tracker, first, t, y, value, n):
    """Add the output point (t, y) with ``value`` to the tracker (``first``: the segment's first,
    whose every slot is written whole); ``n`` the state's integrated components (a vertical jump's
    others never change), a literal in each branch so that the copies unroll."""
    if n == L.VERTICAL_STATE and not first:
        _track(tracker, False, t, y, value, L.VERTICAL_STATE)
    else:
        _track(tracker, first, t, y, value, L.N_STATE)


@jit()
def window_value(which, tau, tracker, y, scratch, m):
    """The refined quantity on the RK4 solution at tau within the tracker's window (``y``: scratch)."""
    if tau >= tracker[T_HIGH]:
        slot = T_HIGH
    elif tau >= tracker[T_AT]:
        slot = T_AT
    else:
        slot = T_LOW
    t0 = tracker[slot]
    for i in range(L.N_STATE):
        y[i] = tracker[slot + 1 + i]
    if tau != t0:
        start = scratch[5]
        for i in range(L.N_STATE):
            start[i] = y[i]
        rk4_step(t0, start, tau - t0, y, scratch, m)
    if which == DECELERATION:
        derivative_at(tau, y, scratch, 0, m)
        return -scratch[0, L.DOWNWARD_SPEED]
    return mach_number(y, m)


@jit(inline=True)
def _step(xf, xm, nfc, fulc, fx, ffulc, fnfc, a, b, rat, e, tol1, tol2):
    """(rat, e): the next step of scipy's bounded minimiser, parabolic where it can be, else golden."""
    golden = True
    if abs(e) > tol1:
        golden = False
        r = (xf - nfc) * (fx - ffulc)
        pq = (xf - fulc) * (fx - fnfc)
        p = (xf - fulc) * pq - (xf - nfc) * r
        pq = 2.0 * (pq - r)
        if pq > 0.0:
            p = -p
        pq = abs(pq)
        r = e
        e = rat
        if (abs(p) < abs(0.5 * pq * r)) and (p > pq * (a - xf)) and (p < pq * (b - xf)):
            rat = (p + 0.0) / pq
            x = xf + rat
            if ((x - a) < tol2) or ((b - x) < tol2):
                rat = tol1 * (1.0 if xm - xf >= 0.0 else -1.0)
        else:
            golden = True
    if golden:
        if xf >= xm:  # noqa: SIM108 - scipy's statements, transcribed as they are
            e = a - xf
        else:
            e = b - xf
        rat = _GOLDEN_MEAN * e
    return rat, e


@jit(inline=True)
def _bracket(x, fu, xf, fx, nfc, fnfc, fulc, ffulc, a, b):
    """The minimiser's bracket and its three best points after evaluating fu at x."""
    if fu <= fx:
        if x >= xf:
            a = xf
        else:
            b = xf
        return a, b, nfc, fnfc, xf, fx, x, fu
    if x < xf:
        a = x
    else:
        b = x
    if (fu <= fnfc) or (nfc == xf):
        return a, b, nfc, fnfc, x, fu, xf, fx
    if (fu <= ffulc) or (fulc == xf) or (fulc == nfc):  # noqa: SIM109 - as scipy writes it
        return a, b, x, fu, nfc, fnfc, xf, fx
    return a, b, fulc, ffulc, nfc, fnfc, xf, fx


@jit()
def refine(which, tracker, y, scratch, m):
    """(time, value) of the maximum in the tracker's window (see the module's docstring)."""
    lo = tracker[T_LOW]
    hi = tracker[T_HIGH]
    if hi <= lo:
        return lo, window_value(which, lo, tracker, y, scratch, m)
    xatol = 1e-10 * max(1.0, hi)
    a = lo
    b = hi
    fulc = a + _GOLDEN_MEAN * (b - a)
    nfc = fulc
    xf = fulc
    rat = 0.0
    e = 0.0
    x = xf
    fx = -window_value(which, x, tracker, y, scratch, m)
    num = 1
    ffulc = fx
    fnfc = fx
    xm = 0.5 * (a + b)
    tol1 = _SQRT_EPS * abs(xf) + xatol / 3.0
    tol2 = 2.0 * tol1
    while abs(xf - xm) > (tol2 - 0.5 * (b - a)):
        rat, e = _step(xf, xm, nfc, fulc, fx, ffulc, fnfc, a, b, rat, e, tol1, tol2)
        size = abs(rat)
        if size < tol1:
            size = tol1
        x = xf + (1.0 if rat >= 0.0 else -1.0) * size
        fu = -window_value(which, x, tracker, y, scratch, m)
        num += 1
        a, b, fulc, ffulc, nfc, fnfc, xf, fx = _bracket(x, fu, xf, fx, nfc, fnfc, fulc, ffulc, a, b)
        xm = 0.5 * (a + b)
        tol1 = _SQRT_EPS * abs(xf) + xatol / 3.0
        tol2 = 2.0 * tol1
        if num >= L.MINIMISER_CALLS:
            break
    best_t = xf
    best = -fx
    at_lo = window_value(which, lo, tracker, y, scratch, m)
    at_hi = window_value(which, hi, tracker, y, scratch, m)
    if at_lo > best:
        best_t = lo
        best = at_lo
    if at_hi > best:
        best_t = hi
        best = at_hi
    return best_t, best
