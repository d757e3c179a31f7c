"""The right-hand side: dy/dt of the named state under gravity and quadratic drag.

Kosaido et al. (2026), Eq. 9, 15 and 16, with the state of :mod:`skydyn.core.layout`::

    dh/dt = -v
    dv/dt = g(h) - rho(h) (CdA)_total(t, M) v |v| / (2 m)

``v |v|`` keeps the drag opposed to the motion should the speed change sign. The
right-hand side mutates nothing but the derivative it is handed: deployments and line
stretches are fixed by the phase loop at events (:mod:`skydyn.core.phases`).

A jump in progress is handed to the core as one tuple ``m`` of arrays::

    m = (q, qi, rows, mach_table, cells, canopy_f, canopy_i, opened, stretch)

``q``/``qi`` its working scalars (``Q_*``/``QI_*``), ``rows`` its atmosphere's table,
``mach_table`` the jumper's C_D against Mach number (no rows: constant), ``cells`` the
interpolated density, ``canopy_f``/``canopy_i`` its canopies (``CF_*``/``CI_*``), ``opened``
the open canopies in the order they opened and ``stretch`` each canopy's line-stretch time.
"""

from __future__ import annotations

from . import layout as L
from .air import density, piece_density, speed_of_sound
from .drag import canopy_area, jumper_drag_area
from .flight import airspeed, flight_derivative_call, flight_relaxation_rate
from .gravity import gravity
from .jit import jit
from .schedule import schedule_factor

RK4_STABILITY_LIMIT = L.RK4_STABILITY_LIMIT


@jit(inline=True)
def vertical_rates(t, h, v, y, area, m):
    """(dh/dt, dv/dt, density, Mach number) of the vertical state at altitude h and downward speed v.

    ``y`` holds the same state (a drag schedule by height or speed reads it); ``area`` is the
    canopies' drag area at t. The density is the segment's smooth piece's (the altitude clamped to
    [lower, top]); the Mach number is computed only for a jumper whose drag depends on it (0
    otherwise). The drag is ``rho (CdA v |v| / 2m)``: everything but the density is multiplied
    first, so the density (the step's longest chain of dependent operations) meets one multiply
    and one subtraction on its way into the derivative.
    """
    q, qi, rows, mach_table, cells = m[0], m[1], m[2], m[3], m[4]
    mach = 0.0
    if qi[L.QI_MACH] != 0:
        mach = abs(v) / speed_of_sound(q, qi, rows, h)
        jumper = jumper_drag_area(q, mach_table, mach)
    else:
        jumper = q[L.Q_JUMPER_DRAG_AREA]
    if qi[L.QI_SCHEDULE] != L.SCHEDULE_NONE:
        jumper *= schedule_factor(t, y, q, qi)
    total = jumper + area if qi[L.QI_OPEN] > 0 else jumper
    g = gravity(q, qi, h)
    clamped = h
    if clamped < q[L.Q_LOWER]:
        clamped = q[L.Q_LOWER]
    elif clamped > q[L.Q_TOP]:
        clamped = q[L.Q_TOP]
    drag = total * q[L.Q_HALF_OVER_MASS] * v * abs(v)
    rho = piece_density(q, qi, rows, cells, clamped)
    return -v, g - rho * drag, rho, mach


@jit(inline=True)
def vertical_derivative(t, y, area, dydt, row, m):
    """Write dy/dt of the vertical state (h, v) at t into ``dydt[row]``; (density, Mach number)."""
    dh, dv, rho, mach = vertical_rates(t, y[L.ALTITUDE], y[L.DOWNWARD_SPEED], y, area, m)
    dydt[row, L.ALTITUDE] = dh
    dydt[row, L.DOWNWARD_SPEED] = dv
    return rho, mach


@jit(inline=True)
def rare_derivative(t, y, area, dydt, row, m):
    """Write dy/dt at (t, y) into ``dydt[row]``, given the canopies' drag area [m^2] at t; (density
    [kg/m^3], Mach number). For the paths taken rarely: the full state's right-hand side is called
    rather than inlined (one compiled copy of it serves them all); the stepping loop inlines its
    own (:func:`skydyn.core.rk4.rk4_stages`)."""
    if m[1][L.QI_STATE] != L.VERTICAL_STATE:
        return flight_derivative_call(t, y, area, dydt, row, m)
    return vertical_derivative(t, y, area, dydt, row, m)


@jit()
def derivative_at(t, y, dydt, row, m):
    """:func:`rare_derivative` with the canopies' drag area evaluated at t."""
    area = canopy_area(t, m[1], m[5], m[6], m[7], m[8])
    return rare_derivative(t, y, area, dydt, row, m)


@jit(inline=True)
def mach_number(y, m):
    """|V| / a(h): the Mach number of state y (|V| the airspeed; |v| without horizontal motion)."""
    if m[1][L.QI_STATE] != L.VERTICAL_STATE:
        return airspeed(y, m[0]) / speed_of_sound(m[0], m[1], m[2], y[L.ALTITUDE])
    return abs(y[L.DOWNWARD_SPEED]) / speed_of_sound(m[0], m[1], m[2], y[L.ALTITUDE])


@jit(inline=True)
def relaxation_rate(t, y, area, mach, rho_now, m):
    """|d(dv/dt)/dv| = CdA rho |v| / m [1/s], the stiffest rate of the system.

    A fixed step ``dt`` is stable for RK4 while ``dt`` times it is at most
    :data:`RK4_STABILITY_LIMIT`. The density is the full model's at h (the piece's unless h is
    past its ends; ``rho_now`` is the piece's, known to the caller).
    """
    q, qi, rows, mach_table = m[0], m[1], m[2], m[3]
    h = y[L.ALTITUDE]
    rho = rho_now if q[L.Q_LOWER] <= h <= q[L.Q_TOP] else density(q, qi, rows, h)
    if qi[L.QI_STATE] != L.VERTICAL_STATE:
        return flight_relaxation_rate(y, area, t, mach, rho, m)
    jumper = jumper_drag_area(q, mach_table, mach) if qi[L.QI_MACH] != 0 else q[L.Q_JUMPER_DRAG_AREA]
    if qi[L.QI_SCHEDULE] != L.SCHEDULE_NONE:
        jumper *= schedule_factor(t, y, q, qi)
    total = jumper + area if qi[L.QI_OPEN] > 0 else jumper
    return total * rho * abs(y[L.DOWNWARD_SPEED]) / q[L.Q_MASS]
