"""The horizontal right-hand side: a point mass in wind, with drag and lift, steered by heading.

A local east-north-up frame over a flat Earth (no Coriolis or curvature terms: over a jump's
few kilometres they are below 0.1 % of the drag). With ``V = (u_e - w_e, u_n - w_n, -v)`` the
velocity relative to the air (``w(h)`` the wind, ``v`` the downward speed) and ``q = rho |V|^2/2``
(FLIGHT-REFERENCE.md §1–2; e.g. Etkin, *Dynamics of Atmospheric Flight*, 1972, ch. 4)::

    m dV/dt = m g  -  q (CdA) V/|V|  +  q (C_L S) l

The drag area is the jumper's plus the open canopies'; the jumper's may be smaller against the
horizontal relative wind than the vertical one (``JF_HORIZONTAL_DRAG_RATIO``: a belly flyer
shows its chest to the air below and its head to the air ahead). A gliding canopy's drag area
includes the pilot's and the lines' (its polar's C_D is the system's), so it takes the jumper's
freefall drag and lift out as it inflates.

The lift's direction ``l`` is perpendicular to V and to the wing's span: ``l = s x V / |s x V|``
with ``s`` the span's unit vector (toward the right wing tip), horizontal and perpendicular to
the reference heading ``d``, tilted by the bank angle ``phi`` (right wing down for a right
turn). The reference heading is the direction of the horizontal relative wind plus 1 m/s along
the commanded heading, so that a canopy opening in a vertical relative wind is pulled forward
along its command, and a canopy flying its command has ``d`` exactly along its track. The bank
follows the heading error ``e`` (command less reference): ``phi = phi_max tanh(e / 15°)`` —
smooth, so RK4 keeps its order through turns. A command dead behind (within 1e-6 rad) turns
left: its side would otherwise be the sign of rounding errors. A steady coordinated turn is then flown at
``tan(phi) = omega V / g``, and its descent rate rises as ``1/sqrt(cos phi)``, as a canopy's
does (the dropzone.com Skydiving Handbook, ch. 6).
"""

from __future__ import annotations

import math

from . import layout as L
from .air import piece_density, speed_of_sound
from .airspeed import airspeed, wind_at
from .drag import canopy_fraction, jumper_drag_area
from .gravity import gravity
from .jit import jit
from .schedule import schedule_factor

#: The speed along the commanded heading added to the horizontal relative wind to define the
#: reference heading [m/s]: it only matters while the relative wind is nearly vertical.
REFERENCE_NUDGE = 1.0
#: The heading error at which the bank is tanh(1) = 76 % of its largest [rad] (15°).
BANK_ERROR_SCALE = math.radians(15.0)
#: A command within this angle of dead behind is a reversal, turned to the left [rad]. Exactly
#: behind, the heading error's sign is the sign of a cross product of rounding errors (1e-16): the
#: turn's side, and where it takes the jumper, would change with a rotation of the whole jump.
REVERSAL_TOLERANCE = 1e-6
#: The distance from the target within which a canopy steering to it faces the wind [m].
TARGET_RADIUS = 20.0
#: A gliding canopy's angle of attack on its trim path [rad] (6°, within the 4-10° of parafoils
#: at trim; Lingard, "Ram-air parachute design", AIAA Precision Aerial Delivery Seminar, 1995).
TRIM_ANGLE_OF_ATTACK = math.radians(6.0)


@jit(inline=True)
def attitude_factor(path_angle, drag_area, lift_area):
    """A lifting jumper's C_L over its trim value at ``path_angle`` below the horizon [rad].

    ``cos^2(path - trim path)``, the trim path being atan(C_D / C_L): 1 on it with zero slope
    (the steady glide is the polar's), less off it either way. A stated model: a wingsuit or a
    tracking jumper flies actively, and nothing here is a measured lift curve.
    """
    off = path_angle - math.atan2(drag_area, lift_area)
    c = math.cos(off)
    return c * c


@jit()
def canopy_lift(t, path_angle, qi, canopy_f, canopy_i, opened, stretch):
    """(lift area C_L S, drag area beyond the trim's [m^2], inflated fraction of the gliding
    canopies [-]) of the open canopies at ``path_angle`` below the horizon [rad].

    A gliding canopy hangs its pilot at a fixed attitude, so it meets the air at its trim angle
    of attack ``alpha_t`` only on its trim path atan(C_D / C_L), and at ``alpha = alpha_t + off``
    when its path is ``off`` steeper. Its coefficients blend, with the weight ``w = cos^2(off)``,
    the polar's trim values (attached flow) and a flat plate's (Hoerner, *Fluid-Dynamic Drag*,
    1965, ch. 3: a normal force ``C_N`` on the plate, ``C_L = C_N sin(alpha) cos(alpha)``,
    ``C_D = C_N sin^2(alpha)``, ``C_N`` the canopy's stalled drag coefficient)::

        C_L = w C_L,t + (1 - w) C_N sin(alpha) cos(alpha)
        C_D = w C_D,t + (1 - w) C_N sin^2(alpha)

    On the trim path the glide is the polar's (and the blend's slope is zero there); a canopy
    opening in a vertical relative wind drags as a stalled plate, and its normal force, tilted
    forward with the nose-down chord, makes it dive out into flight rather than sink stalled; a
    canopy zooming above its path lifts less. A stated model (a smooth stand-in for a measured
    post-stall polar), with the trim angle of attack :data:`TRIM_ANGLE_OF_ATTACK`.
    """
    lift = 0.0
    extra = 0.0
    flying = 0.0
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        if canopy_i[c, L.CI_FLIES] == 0 and canopy_f[c, L.CF_LIFT_AREA] == 0.0:
            continue
        f = canopy_fraction(t, canopy_f, canopy_i, c, stretch)
        trim_lift = canopy_f[c, L.CF_LIFT_AREA]
        if trim_lift != 0.0:
            trim_drag = canopy_f[c, L.CF_DRAG_AREA]
            normal = canopy_f[c, L.CF_STALL_DRAG_AREA]
            off = path_angle - math.atan2(trim_drag, trim_lift)
            w = math.cos(off) ** 2
            alpha = TRIM_ANGLE_OF_ATTACK + off
            sa, ca = math.sin(alpha), math.cos(alpha)
            lift += f * (w * trim_lift + (1.0 - w) * normal * sa * ca)
            extra += f * (1.0 - w) * (normal * sa * sa - trim_drag)
        if canopy_i[c, L.CI_FLIES] != 0 and f > flying:
            flying = f
    return lift, extra, flying


@jit(inline=True)
def command(y, we, wn, q, qi):
    """The commanded heading's unit vector (east, north) for the segment's command."""
    ce, cn = q[L.Q_HEADING_EAST], q[L.Q_HEADING_NORTH]
    kind = qi[L.QI_COMMAND]
    if kind == L.COMMAND_FIXED:
        return ce, cn
    # Facing the wind (the fixed heading where it is calm), turned by the command's angle.
    fe, fn = -we + 0.01 * ce, -wn + 0.01 * cn
    norm = math.sqrt(fe * fe + fn * fn)
    fe, fn = fe / norm, fn / norm
    if kind == L.COMMAND_WIND:
        a = q[L.Q_COMMAND_ANGLE]
        ca, sa = math.cos(a), math.sin(a)
        # A heading angle a clockwise from the into-wind heading.
        return fe * ca + fn * sa, -fe * sa + fn * ca
    de = q[L.Q_TARGET_EAST] - y[L.EAST] + TARGET_RADIUS * fe
    dn = q[L.Q_TARGET_NORTH] - y[L.NORTH] + TARGET_RADIUS * fn
    norm = math.sqrt(de * de + dn * dn)
    if norm == 0.0:
        return fe, fn
    return de / norm, dn / norm


@jit(inline=True)
def reference(re, rn, ce, cn):
    """The reference heading's unit vector: the horizontal relative wind nudged along the command."""
    de = re + REFERENCE_NUDGE * ce
    dn = rn + REFERENCE_NUDGE * cn
    norm = math.sqrt(de * de + dn * dn)
    if norm == 0.0:
        return ce, cn
    return de / norm, dn / norm


@jit(inline=True)
def lift_direction(re, rn, v, de, dn, ce, cn, bank):
    """The lift's unit vector (east, north, up) for relative velocity (re, rn, -v), reference
    heading (de, dn) and command (ce, cn)."""
    error = math.atan2(dn * ce - de * cn, de * ce + dn * cn)  # > 0: the command is to the right
    if error > math.pi - REVERSAL_TOLERANCE:
        error = -error  # a command dead behind turns left, not the way round-off leans
    phi = bank * math.tanh(error / BANK_ERROR_SCALE)
    cp, sp = math.cos(phi), math.sin(phi)
    se, sn, su = cp * dn, -cp * de, -sp  # the span, right wing down by phi
    vu = -v
    le = sn * vu - su * rn
    ln = su * re - se * vu
    lu = se * rn - sn * re
    norm = math.sqrt(le * le + ln * ln + lu * lu)
    if norm == 0.0:
        return 0.0, 0.0, 0.0
    return le / norm, ln / norm, lu / norm


@jit(inline=True)
def flight_derivative(t, y, area, dydt, row, m):
    """Write dy/dt of the full state at (t, y) into ``dydt[row]``; (density, Mach number).

    ``area`` is the open canopies' drag area at t [m^2]; the segment's wind, heading command and
    atmosphere piece are in the workspace (``Q_*``). Inlined in the stepping loop only; the rare
    paths call :func:`flight_derivative_call`.
    """
    q, qi, rows, mach_table, cells = m[0], m[1], m[2], m[3], m[4]
    h = y[L.ALTITUDE]
    v = y[L.DOWNWARD_SPEED]
    we, wn = wind_at(h, q)
    re = y[L.EAST_SPEED] - we
    rn = y[L.NORTH_SPEED] - wn
    speed = math.sqrt(re * re + rn * rn + v * v)
    mach = 0.0
    if qi[L.QI_MACH] != 0:
        mach = speed / speed_of_sound(q, qi, rows, h)
        jumper = jumper_drag_area(q, mach_table, mach)
    else:
        jumper = q[L.Q_JUMPER_DRAG_AREA]
    if qi[L.QI_SCHEDULE] != L.SCHEDULE_NONE:
        jumper *= schedule_factor(t, y, q, qi)
    lift = 0.0
    scale = 1.0
    canopies = area if qi[L.QI_OPEN] > 0 else 0.0
    ce = cn = de = dn = 0.0
    if qi[L.QI_LIFT] != 0:  # lift or a gliding canopy: steered, and off its trim path
        ce, cn = command(y, we, wn, q, qi)
        de, dn = reference(re, rn, ce, cn)
        path = math.atan2(v, re * de + rn * dn)  # below the horizon, in the reference heading's plane
        lift = q[L.Q_JUMPER_LIFT_AREA]
        if lift != 0.0:
            lift *= attitude_factor(path, q[L.Q_JUMPER_DRAG_AREA], lift)
        if qi[L.QI_OPEN] > 0:
            canopy_lift_area, stalled, flying = canopy_lift(t, path, qi, m[5], m[6], m[7], m[8])
            canopies += stalled
            scale = 1.0 - flying
            lift = lift * scale + canopy_lift_area
    vertical = jumper * scale + canopies
    horizontal = jumper * q[L.Q_HORIZONTAL_RATIO] * scale + canopies
    # Drag and lift per unit mass are rho |V| (CdA V + C_L S |V| l) / 2m: everything but the
    # density is multiplied first, and the density, the longest chain of dependent operations, last.
    speed_over_2m = speed * q[L.Q_HALF_OVER_MASS]
    clamped = min(max(h, q[L.Q_LOWER]), q[L.Q_TOP])
    rho = piece_density(q, qi, rows, cells, clamped)
    down = gravity(q, qi, h) - rho * (speed_over_2m * vertical * v)
    east = -rho * (speed_over_2m * horizontal * re)
    north = -rho * (speed_over_2m * horizontal * rn)
    if lift != 0.0:
        le, ln, lu = lift_direction(re, rn, v, de, dn, ce, cn, q[L.Q_BANK])
        force = rho * (speed_over_2m * speed * lift)
        east += force * le
        north += force * ln
        down -= force * lu
    dydt[row, L.ALTITUDE] = -v
    dydt[row, L.DOWNWARD_SPEED] = down
    dydt[row, L.EAST] = y[L.EAST_SPEED]
    dydt[row, L.NORTH] = y[L.NORTH_SPEED]
    dydt[row, L.EAST_SPEED] = east
    dydt[row, L.NORTH_SPEED] = north
    return rho, mach


@jit()
def flight_derivative_call(t, y, area, dydt, row, m):
    """:func:`flight_derivative` as a call of its own, for the paths taken rarely (event location,
    dense output, a segment's start). Inlined in each of them as in the stepping loop, it made
    the core's compilation 3.7 times longer (102 s before horizontal motion existed, 377 s with
    five inlined copies, 215 s with one, on a 2-core machine) and the calm jump's loop slower.
    """
    return flight_derivative(t, y, area, dydt, row, m)


@jit()
def flight_relaxation_rate(y, area, t, mach, rho, m):
    """A bound on the stiffest rate of the full system [1/s]: (CdA + C_L S) rho |V| / m.

    Quadratic drag relaxes the speed along V at rate CdA rho |V| / m (twice the rate across it);
    lift rotates V at a rate of the same form. ``rho`` is the density at h.
    """
    q, qi = m[0], m[1]
    jumper = jumper_drag_area(q, m[3], mach) if qi[L.QI_MACH] != 0 else q[L.Q_JUMPER_DRAG_AREA]
    jumper *= max(1.0, q[L.Q_HORIZONTAL_RATIO]) * schedule_factor(t, y, q, qi)
    lift = q[L.Q_JUMPER_LIFT_AREA]
    if qi[L.QI_OPEN] > 0:
        flying = 0.0
        canopy_lift_area = 0.0
        for k in range(qi[L.QI_OPEN]):
            c = m[7][k]
            # A blend of the trim's and a flat plate's: C_D S <= max(C_D,t S, C_N S), C_L S <=
            # max(C_L,t S, C_N S / 2).
            canopy_lift_area += max(m[5][c, L.CF_LIFT_AREA], 0.5 * m[5][c, L.CF_STALL_DRAG_AREA])
            area += max(m[5][c, L.CF_STALL_DRAG_AREA] - m[5][c, L.CF_DRAG_AREA], 0.0)
            if m[6][c, L.CI_FLIES] != 0:
                flying = 1.0
        jumper = jumper * (1.0 - flying) + area
        lift = lift * (1.0 - flying) + canopy_lift_area
    return (jumper + abs(lift)) * rho * airspeed(y, q) / q[L.Q_MASS]
