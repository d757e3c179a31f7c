"""Drag areas: the jumper's (constant or against Mach number) and the open canopies' as they inflate.

Kosaido et al. (2026), Eq. 15: ``(CdA)_total(t) = (CdA)_jumper + sum_i f_i(t - t_ls,i) (CdA)_i``,
with ``f_i`` the inflation law of canopy i (:mod:`skydyn.models.inflation`: the paper's exponential
``1 - exp(-s / tau)`` (Eq. 5), instant, or a logistic sigmoid rescaled to start at 0 at line
stretch) and ``t_ls,i`` its line-stretch time. A jumper whose C_D depends on the Mach number
has it interpolated linearly in a table (:class:`skydyn.models.aerodynamics.MachTable`), times the
reference area.

A staged law (:class:`skydyn.models.filling.StagedInflation`; Knacke, *Parachute Recovery Systems
Design Manual*, 1992, Sec. 5) fills in ``t1 = n D0 / v`` from the speed v at line stretch,
``f = r (s / t1)^j``, holds the reefed fraction r (a slider coming down, a reefing line) and, from
disreef, fills the rest in ``t2 = n2 D0 / v`` from the speed then. The phase loop fixes those
times at each segment's start (:func:`start_stages`) and ends segments at the stages' kinks
(:func:`next_stage_end`), so RK4 keeps its order.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .air import bisect_right, density_at
from .airspeed import speed_through_air
from .hooks import python_fraction
from .jit import jit

#: The exponent beyond which an inflation law's exponential is below half an ulp of 1 (e^-40 =
#: 4e-18 < 2^-54): the law's fraction there is exactly 1.0 (libm's expm1 returns -1 exactly below
#: -56 ln 2 = -38.8), and returning it spares the call — a canopy flies most of its descent fully
#: inflated.
SATURATED = 40.0


@jit(inline=True)
def inflated_fraction(kind, a, b, start, c, s):
    """Inflated fraction [-] of canopy c at s [s] after line stretch.

    ``a`` is tau [s] (exponential) or the logistic midpoint [s], ``b`` the logistic rate [1/s],
    ``start`` the logistic sigmoid at line stretch.
    """
    if kind == L.INFLATION_EXPONENTIAL:
        if s <= 0.0:
            return 0.0
        x = s / a
        if x >= SATURATED:
            return 1.0
        return -math.expm1(-x)
    if kind == L.INFLATION_INSTANT:
        return 1.0 if s >= 0.0 else 0.0
    if kind == L.PYTHON_MODEL:
        return python_fraction(c, s)
    if s <= 0.0:
        return 0.0
    x = b * (s - a)
    if x >= SATURATED:
        return 1.0  # (1 - start) / (1 - start)
    if x >= 0.0:
        sigmoid = 1.0 / (1.0 + math.exp(-x))
    else:
        e = math.exp(x)
        sigmoid = e / (1.0 + e)
    return (sigmoid - start) / (1.0 - start)


@jit(inline=True)
def staged_fraction(t1, j1, reefed, disreef, t2, j2, s):
    """Inflated fraction [-] of a staged law at s [s] after line stretch.

    ``r (s / t1)^j1`` up to ``t1`` [s], the reefed fraction ``r`` up to ``disreef`` [s], then
    ``r + (1 - r) ((s - disreef) / t2)^j2`` up to full; unreefed (``r = 1``) full after ``t1``.
    """
    if s <= 0.0:
        return 0.0
    if s < t1:
        return reefed * (s / t1) ** j1
    if reefed >= 1.0 or s <= disreef:
        return reefed
    x = (s - disreef) / t2
    if not x < 1.0:
        return 1.0
    return reefed + (1.0 - reefed) * x**j2


@jit(inline=True)
def canopy_fraction(t, canopy_f, canopy_i, c, stretch):
    """Inflated fraction [-] of canopy c at time t [s] by its law."""
    kind = canopy_i[c, L.CI_INFLATION]
    s = t - stretch[c]
    if kind == L.INFLATION_STAGED:
        return staged_fraction(
            canopy_f[c, L.CF_FILL_TIME],
            canopy_f[c, L.CF_FILL_EXPONENT],
            canopy_f[c, L.CF_REEFED_FRACTION],
            canopy_f[c, L.CF_DISREEF_START],
            canopy_f[c, L.CF_DISREEF_TIME],
            canopy_f[c, L.CF_DISREEF_EXPONENT],
            s,
        )
    return inflated_fraction(
        kind,
        canopy_f[c, L.CF_INFLATION_A],
        canopy_f[c, L.CF_INFLATION_B],
        canopy_f[c, L.CF_INFLATION_START],
        c,
        s,
    )


@jit(inline=True)
def canopy_area(t, qi, canopy_f, canopy_i, opened, stretch):
    """Drag area of the open canopies [m^2] at time t [s], summed in the order they opened."""
    total = 0.0
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        total += canopy_f[c, L.CF_DRAG_AREA] * canopy_fraction(t, canopy_f, canopy_i, c, stretch)
    return total


@jit(inline=True)
def stretch_speed(y, m):
    """The speed [m/s] a canopy's filling times are computed from: the speed through the air."""
    return speed_through_air(y, m[0], m[1])


@jit()
def _filling_time(distance, canopy_f, c, y, m):
    """A stage's filling time [s]: its distance over the speed (at least ``FILL_MIN_SPEED``), times
    (rho_0 / rho)^k."""
    t_fill = distance / max(stretch_speed(y, m), L.FILL_MIN_SPEED)
    k = canopy_f[c, L.CF_DENSITY_EXPONENT]
    if k != 0.0:
        rho = density_at(m[0], m[1], m[2], y[L.ALTITUDE])
        t_fill *= (L.FILL_REFERENCE_DENSITY / rho) ** k
    return t_fill


@jit()
def start_stages(t, y, m):
    """At a segment's start (t [s], state y): fix the filling times of the staged canopies whose
    lines stretch now (the first stage and the disreef) or that disreef now (the second stage)."""
    qi, canopy_f, canopy_i, opened, stretch = m[1], m[5], m[6], m[7], m[8]
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        if canopy_i[c, L.CI_INFLATION] != L.INFLATION_STAGED:
            continue
        if t == stretch[c]:
            t1 = _filling_time(canopy_f[c, L.CF_FILL_DISTANCE], canopy_f, c, y, m)
            hold = _filling_time(canopy_f[c, L.CF_HOLD_DISTANCE], canopy_f, c, y, m)
            canopy_f[c, L.CF_FILL_TIME] = t1
            canopy_f[c, L.CF_DISREEF_START] = max(t1 + hold, canopy_f[c, L.CF_DISREEF_AT])
            canopy_f[c, L.CF_DISREEF_TIME] = np.inf
        elif t == stretch[c] + canopy_f[c, L.CF_DISREEF_START]:
            canopy_f[c, L.CF_DISREEF_TIME] = _filling_time(
                canopy_f[c, L.CF_DISREEF_DISTANCE], canopy_f, c, y, m
            )


@jit()
def next_stage_end(t, t_end, m):
    """The earliest of ``t_end`` and the staged canopies' kinks after t [s]: the end of the first
    stage, the disreef and full inflation (each known once the stage before has started)."""
    qi, canopy_f, canopy_i, opened, stretch = m[1], m[5], m[6], m[7], m[8]
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        if canopy_i[c, L.CI_INFLATION] != L.INFLATION_STAGED or stretch[c] > t:
            continue
        kinks = (
            stretch[c] + canopy_f[c, L.CF_FILL_TIME],
            stretch[c] + canopy_f[c, L.CF_DISREEF_START],
            stretch[c] + canopy_f[c, L.CF_DISREEF_START] + canopy_f[c, L.CF_DISREEF_TIME],
        )
        last = 1 if canopy_f[c, L.CF_REEFED_FRACTION] >= 1.0 else 3
        for i in range(last):
            if t < kinks[i] < t_end:
                t_end = kinks[i]
    return t_end


@jit()
def canopy_area_at(t, qi, canopy_f, canopy_i, opened, stretch):
    """:func:`canopy_area` as a function of its own, for the paths taken once a segment or event."""
    return canopy_area(t, qi, canopy_f, canopy_i, opened, stretch)


@jit(inline=True)
def jumper_drag_area(q, mach_table, mach):
    """The jumper's drag area [m^2] at Mach number ``mach``: the table's C_D times the reference area.

    Without a table (no rows) the constant drag area.
    """
    n = mach_table.shape[0]
    if n == 0:
        return q[L.Q_JUMPER_DRAG_AREA]
    if mach <= mach_table[0, 0]:
        cd = mach_table[0, 1]
    elif mach >= mach_table[n - 1, 0]:
        cd = mach_table[n - 1, 1]
    else:
        k = bisect_right(mach_table, 0, mach) - 1
        w = (mach - mach_table[k, 0]) / (mach_table[k + 1, 0] - mach_table[k, 0])
        cd = mach_table[k, 1] + w * (mach_table[k + 1, 1] - mach_table[k, 1])
    return cd * q[L.Q_JUMPER_AREA]
