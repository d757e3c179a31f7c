"""Classic fourth-order Runge–Kutta over the named state vector (Kosaido et al. 2026, Eq. 18–30).

Every stage evaluates the right-hand side, and so the density and drag area, at its own time
and state; k4 uses ``y + dt k3`` (the paper's Algorithm 1 freezes the density for the whole step
and uses ``y + k3/2``; see ``docs/paper.md``). The generic stage loop runs over all ``N_STATE``
components, so a new state component needs no change here; a jump without horizontal motion
integrates the vertical two, its stages written out on local variables (:func:`_vertical_stages`).

Two forms: :func:`rk4_stages` for the main stepping loop, which reuses the derivative at the
end of one step as k1 of the next and evaluates the full state's right-hand side in one place so
that numba inlines it once (the vertical state's, small, is inlined per stage and its stages kept
in registers: :func:`_vertical_stages`); and :func:`rk4_step`, a plain step from any point, for
event location and the dense output between output points (one RK4 step from the point before).
Both do the same operations in the same order, so that a step taken either way is the same step.
"""

from __future__ import annotations

from . import layout as L
from .drag import canopy_area, canopy_area_at
from .flight import flight_derivative
from .jit import jit
from .rhs import derivative_at, rare_derivative, vertical_rates


@jit(inline=True)
def _combine(target, y, a, k, row):
    """``target = y + a k[row]`` over the full state (a literal bound: the loop unrolls)."""
    for i in range(L.N_STATE):
        target[i] = y[i] + a * k[row, i]


@jit(inline=True)
def _finish(y_new, stage, y, sixth, k):
    """The RK4 combination of k1-k4 into ``y_new`` (and the last stage's state), over the full state."""
    for i in range(L.N_STATE):
        y_new[i] = y[i] + sixth * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])
        stage[i] = y_new[i]


@jit(inline=True)
def _vertical_stages(t, y, dt, k, area_half, area_end, t_new, area_new, y_new, stage, m):
    """:func:`rk4_stages` for the vertical state: the same operations, on local variables.

    The generic loop passes each stage's state and derivative through the arrays; here they stay
    in registers, which takes the store-to-load round trips off the step's chain of dependent
    operations. Each stage's state is still written to ``stage`` (a drag schedule by height or
    speed reads it there), and the derivative at the end to ``k[4]``; rows 1-3 are not needed
    after the step and are left alone. The right-hand side is small enough to be inlined four times.
    """
    h0, v0 = y[L.ALTITUDE], y[L.DOWNWARD_SPEED]
    dh1, dv1 = k[0, L.ALTITUDE], k[0, L.DOWNWARD_SPEED]
    half = 0.5 * dt
    t_half = t + half
    h, v = h0 + half * dh1, v0 + half * dv1
    stage[L.ALTITUDE], stage[L.DOWNWARD_SPEED] = h, v
    dh2, dv2, _, _ = vertical_rates(t_half, h, v, stage, area_half, m)
    h, v = h0 + half * dh2, v0 + half * dv2
    stage[L.ALTITUDE], stage[L.DOWNWARD_SPEED] = h, v
    dh3, dv3, _, _ = vertical_rates(t_half, h, v, stage, area_half, m)
    h, v = h0 + dt * dh3, v0 + dt * dv3
    stage[L.ALTITUDE], stage[L.DOWNWARD_SPEED] = h, v
    dh4, dv4, _, _ = vertical_rates(t + dt, h, v, stage, area_end, m)
    sixth = dt / 6.0
    h = h0 + sixth * (dh1 + 2.0 * dh2 + 2.0 * dh3 + dh4)
    v = v0 + sixth * (dv1 + 2.0 * dv2 + 2.0 * dv3 + dv4)
    y_new[L.ALTITUDE], y_new[L.DOWNWARD_SPEED] = h, v
    stage[L.ALTITUDE], stage[L.DOWNWARD_SPEED] = h, v
    dh5, dv5, rho, mach = vertical_rates(t_new, h, v, stage, area_new, m)
    k[4, L.ALTITUDE], k[4, L.DOWNWARD_SPEED] = dh5, dv5
    return rho, mach


@jit(inline=True)
def rk4_stages(t, y, dt, k, area_end, t_new, y_new, stage, m):
    """One RK4 step of length dt from (t, y) into ``y_new``, and the right-hand side at its end.

    ``k`` has five rows: ``k[0]`` holds k1 (the derivative at (t, y), known to the caller),
    rows 1–3 are the full state's k2–k4 and row 4 receives the derivative at (``t_new``,
    ``y_new``), k1 of the next step. ``area_end`` is the canopies' drag area at t + dt; ``stage``
    is scratch for the stage states. Returns the density, Mach number and canopy drag area at the step's end.
    """
    qi, canopy_f, canopy_i, opened, stretch = m[1], m[5], m[6], m[7], m[8]
    half = 0.5 * dt
    t_half = t + half
    area_half = canopy_area(t_half, qi, canopy_f, canopy_i, opened, stretch)
    area_new = area_end
    if t_new != t + dt:
        area_new = canopy_area(t_new, qi, canopy_f, canopy_i, opened, stretch)
    if qi[L.QI_STATE] == L.VERTICAL_STATE:
        rho, mach = _vertical_stages(t, y, dt, k, area_half, area_end, t_new, area_new, y_new, stage, m)
        return rho, mach, area_new
    rho_new = mach_new = 0.0
    for s in range(1, 5):
        if s <= 2:
            ts, area = t_half, area_half
            _combine(stage, y, half, k, s - 1)
        elif s == 3:
            ts, area = t + dt, area_end
            _combine(stage, y, dt, k, 2)
        else:
            _finish(y_new, stage, y, dt / 6.0, k)
            ts, area = t_new, area_new
        rho, mach = flight_derivative(ts, stage, area, k, s, m)
        if s == 4:
            rho_new, mach_new = rho, mach
    return rho_new, mach_new, area_new


@jit()
def rk4_step(t, y, dt, y_new, scratch, m):
    """One classic RK4 step of length dt from (t, y) into ``y_new``.

    The same operations as :func:`rk4_stages`; ``scratch`` has five rows (k1–k4, a stage state).
    """
    qi, canopy_f, canopy_i, opened, stretch = m[1], m[5], m[6], m[7], m[8]
    n = qi[L.QI_STATE]
    derivative_at(t, y, scratch, 0, m)
    half = 0.5 * dt
    t_half = t + half
    area_half = canopy_area_at(t_half, qi, canopy_f, canopy_i, opened, stretch)
    stage = scratch[4]
    for i in range(n):
        stage[i] = y[i] + half * scratch[0, i]
    rare_derivative(t_half, stage, area_half, scratch, 1, m)
    for i in range(n):
        stage[i] = y[i] + half * scratch[1, i]
    rare_derivative(t_half, stage, area_half, scratch, 2, m)
    for i in range(n):
        stage[i] = y[i] + dt * scratch[2, i]
    area_end = canopy_area_at(t + dt, qi, canopy_f, canopy_i, opened, stretch)
    rare_derivative(t + dt, stage, area_end, scratch, 3, m)
    sixth = dt / 6.0
    for i in range(n):
        y_new[i] = y[i] + sixth * (scratch[0, i] + 2.0 * scratch[1, i] + 2.0 * scratch[2, i] + scratch[3, i])
