"""One segment of a jump: RK4 steps from its start to its end time or its first terminal event.

Every step's events are checked at its end; the crossings are located by root-finding on the
step length (:mod:`skydyn.core.events`) and taken in time order up to the first terminal one.
Crossings at the same instant as a terminal event are one event, and start the next segment
on their levels. At the segment's end its maxima are refined (:mod:`skydyn.core.maxima`).
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .bookkeeping import fail, note_speed, record_point
from .drag import canopy_area, canopy_area_at
from .events import crossed, event_value, locate
from .jit import jit
from .layout import Y_HIT, Y_K, Y_NEW, Y_NOW, Y_SCRATCH, Y_STAGE, Y_WINDOW
from .maxima import DECELERATION, MACH, refine, track
from .phases import record_hit
from .rhs import RK4_STABILITY_LIMIT, derivative_at, mach_number, relaxation_rate
from .rk4 import rk4_stages, rk4_step
from .triggers import trigger_value


@jit()
def segment_phase(t, m):
    """The phase a segment starting at t is in: freefall, line stretch (deployed, no canopy drag
    yet) or canopy (some open canopy's lines have stretched)."""
    qi, opened, stretch = m[1], m[7], m[8]
    if qi[L.QI_OPEN] == 0:
        return L.PHASE_FREEFALL
    for k in range(qi[L.QI_OPEN]):
        if stretch[opened[k]] <= t:
            return L.PHASE_CANOPY
    return L.PHASE_LINE_STRETCH


@jit()
def start_segment(t, y, ys, ev, before, acc, book, trackers, series, phase, m):
    """The segment's first output point: k1, the events' values, the trackers.

    Returns (canopy area, density, Mach number) at the start; a NaN ends the jump.
    """
    qi = m[1]
    k = ys[Y_K : Y_K + 5]
    area = canopy_area_at(t, qi, m[5], m[6], m[7], m[8])
    rho, mach_rhs = derivative_at(t, y, k, 0, m)
    a = k[0, L.DOWNWARD_SPEED]
    mach = mach_rhs if qi[L.QI_MACH] != 0 else mach_number(y, m)
    finite = math.isfinite(a) and math.isfinite(mach)
    ev_kind, ev_canopy, ev_level = ev[0], ev[1], ev[4]
    for e in range(book[L.B_EVENTS]):
        if e < 3 and book[L.B_ON_LEVEL + e] != 0:
            # Taken at the instant the last segment ended: on its level, so it cannot fire again
            # from the boundary (a Mach-1 crossing on a Mach-table node is one crossing).
            book[L.B_ON_LEVEL + e] = 0
            before[e] = 0.0
            continue
        kind = ev_kind[e]
        if kind == L.EV_MAX_SPEED:
            before[e] = a
        elif kind == L.EV_MACH1:
            before[e] = mach - 1.0
        elif kind == L.EV_MACH_NODE:
            before[e] = mach - ev_level[e]
        else:
            before[e] = event_value(kind, ev_canopy[e], ev_level[e], t, y, ys[Y_SCRATCH:], m)
        finite = finite and not math.isnan(before[e])
    if not finite:
        fail(acc, book, L.STATUS_NON_FINITE, t, y[L.ALTITUDE], y[L.DOWNWARD_SPEED])
        return area, rho, mach
    note_speed(t, y, acc)
    track(trackers[MACH], True, t, y, mach, L.N_STATE)
    track(trackers[DECELERATION], True, t, y, -a, L.N_STATE)
    if book[L.B_RECORD] != 0 and book[L.B_SEGMENTS] == 0:
        record_point(series, book, t, y, k[0], phase, m)
    return area, rho, mach


@jit(inline=True)
def step_events(t_new, y_new, a_new, mach_new, ev, before, after, book, m):
    """The events' values at a step's end (``after``); (any crossed, all finite)."""
    ev_kind, ev_canopy, ev_direction, ev_level = ev[0], ev[1], ev[2], ev[4]
    after[0] = y_new[L.ALTITUDE] - m[0][L.Q_GROUND]
    after[1] = a_new
    after[2] = mach_new - 1.0
    finite = math.isfinite(a_new) and math.isfinite(mach_new)
    crossing = crossed(-1, before[0], after[0]) or crossed(-1, before[1], after[1])
    crossing = crossing or crossed(0, before[2], after[2])
    for e in range(3, book[L.B_EVENTS]):
        kind = ev_kind[e]
        if kind == L.EV_DEPLOY:
            after[e] = trigger_value(m[5], m[6], ev_canopy[e], t_new, y_new)
        elif kind == L.EV_LAYER or kind == L.EV_LEVEL:
            after[e] = y_new[L.ALTITUDE] - ev_level[e]
        elif kind == L.EV_SPEED:
            after[e] = y_new[L.DOWNWARD_SPEED] - ev_level[e]
        else:
            after[e] = mach_new - ev_level[e]
        finite = finite and not math.isnan(after[e])
        crossing = crossing or crossed(ev_direction[e], before[e], after[e])
    return crossing, finite


@jit()
def locate_crossings(t, y, step, t_new, y_new, ev, before, after, order, deltas, acc, book, ys, m):
    """Locate the step's crossings and sort them by time (stable: ties keep the events' order).

    Returns their number; a root that cannot be found ends the jump.
    """
    ev_kind, ev_canopy, ev_direction, ev_level = ev[0], ev[1], ev[2], ev[4]
    scratch = ys[Y_SCRATCH:]
    n_cross = 0
    for e in range(book[L.B_EVENTS]):
        if not crossed(ev_direction[e], before[e], after[e]):
            continue
        if after[e] == 0.0:
            delta = step
        else:
            if t + step == t_new:
                f_step = after[e]
            else:
                f_step = event_value(ev_kind[e], ev_canopy[e], ev_level[e], t + step, y_new, scratch, m)
            delta, outcome = locate(
                ev_kind[e], ev_canopy[e], ev_level[e], t, y, step, before[e], f_step, ys[Y_HIT], scratch, m
            )
            if outcome != L.ROOT_OK:
                fail(acc, book, L.STATUS_ROOT, t, ev_kind[e], outcome)
                return n_cross
        k = n_cross
        while k > 0 and deltas[k - 1] > delta:
            deltas[k] = deltas[k - 1]
            order[k] = order[k - 1]
            k -= 1
        deltas[k] = delta
        order[k] = e
        n_cross += 1
    return n_cross


@jit()
def apply_crossings(t, y, step, y_new, n_cross, order, deltas, ev, acc, book, ys, hits, m):
    """Take the step's crossings in time order up to the first terminal one: speed maxima and
    Mach 1 for the summary, hits for the series. Returns the terminal event's time, or NaN;
    its state is left in ``ys[Y_HIT]``."""
    ev_terminal = ev[3]
    for k in range(n_cross):
        delta = deltas[k]
        e = order[k]
        take_crossing(t, y, step, y_new, delta, e, ev, acc, book, ys, hits, m)
        if ev_terminal[e] != 0:
            book[L.B_ENDED_BY] = e
            # Crossings at the same instant are part of this event; all of them are on their
            # levels when the next segment starts.
            for j in range(n_cross):
                if abs(deltas[j] - delta) <= L.COINCIDENT and order[j] < 3:
                    book[L.B_ON_LEVEL + order[j]] = 1
                    if j > k:
                        take_crossing(t, y, step, y_new, delta, order[j], ev, acc, book, ys, hits, m)
            return t + delta
    return np.nan


@jit()
def take_state(t, y, step, y_new, delta, ys, m):
    """The state at t + delta on the step from (t, y) into ``ys[Y_HIT]``."""
    hit = ys[Y_HIT]
    if delta == step:
        for i in range(m[1][L.QI_STATE]):
            hit[i] = y_new[i]
    else:
        rk4_step(t, y, delta, hit, ys[Y_SCRATCH:], m)


@jit()
def take_crossing(t, y, step, y_new, delta, e, ev, acc, book, ys, hits, m):
    """Account for event e crossed at t + delta: speed maxima and Mach 1 for the summary, a hit for
    the series."""
    ev_kind, ev_canopy = ev[0], ev[1]
    hit = ys[Y_HIT]
    take_state(t, y, step, y_new, delta, ys, m)
    hit_t = t + delta
    kind = ev_kind[e]
    if kind == L.EV_MAX_SPEED:
        note_speed(hit_t, hit, acc)
    elif kind == L.EV_MACH1:
        if math.isnan(acc[L.A_MACH1_T]):
            acc[L.A_MACH1_T] = hit_t
            acc[L.A_MACH1_H] = hit[L.ALTITUDE]
        if book[L.B_SUPERSONIC] != 0:
            acc[L.A_SUPERSONIC_TOTAL] += hit_t - acc[L.A_SUPERSONIC_SINCE]
        else:
            acc[L.A_SUPERSONIC_SINCE] = hit_t
        book[L.B_SUPERSONIC] = 1 - book[L.B_SUPERSONIC]
    if book[L.B_RECORD] != 0 and kind != L.EV_DEPLOY:
        record_hit(hits, book, kind, ev_canopy[e], hit_t, hit)


@jit(inline=True)
def _advance(y, y_new, k, n):
    """The step's end becomes its start: the state and k1 (n a literal: the loop unrolls)."""
    for i in range(n):
        y[i] = y_new[i]
        k[0, i] = k[4, i]


@jit()
def integrate_segment(
    dt, area, rho, mach, ev, before, after, order, deltas, acc, book, ys, trackers, series, hits, phase, m
):
    """RK4 from the segment's start to its end time or its first terminal event.

    ``area``, ``rho`` and ``mach`` are the canopy drag area, density and Mach number at the
    start, and ``ys[Y_K]`` the derivative there. The stability check looks at both ends of
    each step (the drag area can grow within it, as a canopy inflates).
    """
    qi = m[1]
    n_state = qi[L.QI_STATE]
    y, y_new, k = ys[Y_NOW], ys[Y_NEW], ys[Y_K : Y_K + 5]
    has_mach = qi[L.QI_MACH] != 0
    with_canopy = qi[L.QI_OPEN] > 0
    timed_drag = qi[L.QI_SCHEDULE] != L.SCHEDULE_NONE  # the jumper's drag changes along the step
    record = book[L.B_RECORD] != 0
    t = acc[L.A_T]
    t_end = acc[L.A_T_END]
    stage, mach_tracker, decel_tracker = ys[Y_STAGE], trackers[MACH], trackers[DECELERATION]
    n_events = book[L.B_EVENTS]
    # One bound on the steps: the segment's, or what is left of a step budget.
    steps = 0
    limit = L.MAX_STEPS
    budget = m[0][L.Q_STEP_BUDGET]
    if budget > 0.0 and budget - book[L.B_STEPS] < limit:
        limit = max(int(budget) - book[L.B_STEPS], 0)
    while t < t_end:
        if steps >= limit:
            if limit == L.MAX_STEPS:
                fail(acc, book, L.STATUS_STEPS, t, dt, steps)
            else:
                fail(acc, book, L.STATUS_BUDGET, t, budget, np.nan)
            return
        step = dt if t + dt * (1.0 + 1e-9) < t_end else t_end - t
        area_end = canopy_area(t + step, qi, m[5], m[6], m[7], m[8])
        if timed_drag:
            rate_start = relaxation_rate(t, y, area, mach, rho, m)
            rate_end = relaxation_rate(t + step, y, area_end, mach, rho, m)
            rate = rate_end if rate_end > rate_start else rate_start
        else:
            # The rate grows with the drag area and depends on t through nothing else: the larger
            # area's rate is the larger of the two ends' (to the bit: each operation is monotone).
            rate = relaxation_rate(t, y, area_end if area_end > area else area, mach, rho, m)
        if rate * step > RK4_STABILITY_LIMIT:
            fail(acc, book, L.STATUS_UNSTABLE, t, rate, np.nan)
            return
        steps += 1
        book[L.B_STEPS] += 1
        t_new = t + step if step == dt else t_end
        rho_new, mach_rhs, area_new = rk4_stages(t, y, step, k, area_end, t_new, y_new, stage, m)
        if not (math.isfinite(y_new[L.ALTITUDE]) and math.isfinite(y_new[L.DOWNWARD_SPEED])):
            fail(acc, book, L.STATUS_NON_FINITE, t_new, y_new[L.ALTITUDE], y_new[L.DOWNWARD_SPEED])
            return
        a_new = k[4, L.DOWNWARD_SPEED]
        mach_new = mach_rhs if has_mach else mach_number(y_new, m)
        crossing, finite = step_events(t_new, y_new, a_new, mach_new, ev, before, after, book, m)
        if not finite:
            fail(acc, book, L.STATUS_NON_FINITE, t_new, y_new[L.ALTITUDE], y_new[L.DOWNWARD_SPEED])
            return
        if crossing:
            n_cross = locate_crossings(
                t, y, step, t_new, y_new, ev, before, after, order, deltas, acc, book, ys, m
            )
            if book[L.B_CODE] >= 0:
                return
            hit_t = apply_crossings(t, y, step, y_new, n_cross, order, deltas, ev, acc, book, ys, hits, m)
            if not math.isnan(hit_t):
                end_at_event(hit_t, ys, acc, book, trackers, series, phase, m)
                return
        t = t_new
        if n_state == L.VERTICAL_STATE:
            _advance(y, y_new, k, L.VERTICAL_STATE)
        else:
            _advance(y, y_new, k, L.N_STATE)
        area = area_new
        rho = rho_new
        mach = mach_new
        for e in range(n_events):
            before[e] = after[e]
        note_speed(t, y, acc)
        track(mach_tracker, False, t, y, mach, n_state)
        if with_canopy:
            track(decel_tracker, False, t, y, -a_new, n_state)
        if record:
            record_point(series, book, t, y, k[0], phase, m)
    acc[L.A_T] = t


@jit()
def end_at_event(t, ys, acc, book, trackers, series, phase, m):
    """End the segment at a terminal event at t, its state in ``ys[Y_HIT]``: the last output point."""
    y = ys[Y_NOW]
    for i in range(m[1][L.QI_STATE]):
        y[i] = ys[Y_HIT, i]
    acc[L.A_T] = t
    derivative_at(t, y, ys, Y_SCRATCH, m)
    a = ys[Y_SCRATCH, L.DOWNWARD_SPEED]
    note_speed(t, y, acc)
    n_state = m[1][L.QI_STATE]
    track(trackers[MACH], False, t, y, mach_number(y, m), n_state)
    track(trackers[DECELERATION], False, t, y, -a, n_state)
    if book[L.B_RECORD] != 0:
        record_point(series, book, t, y, ys[Y_SCRATCH], phase, m)


@jit()
def finish_segment(t_max, ev, acc, book, ys, trackers, m):
    """Refine the segment's maxima and decide what comes next: landing, the time limit, a
    deployment at the next segment's start, or another segment."""
    scratch = ys[Y_SCRATCH:]
    if m[1][L.QI_OPEN] > 0:
        peak_t, peak = refine(DECELERATION, trackers[DECELERATION], ys[Y_WINDOW], scratch, m)
        if book[L.B_PEAK_FOUND] == 0 or peak > acc[L.A_PEAK]:
            book[L.B_PEAK_FOUND] = 1
            acc[L.A_PEAK_T] = peak_t
            acc[L.A_PEAK] = peak
    mach_t, mach = refine(MACH, trackers[MACH], ys[Y_WINDOW], scratch, m)
    if mach > acc[L.A_MAX_MACH]:
        acc[L.A_MAX_MACH_T] = mach_t
        acc[L.A_MAX_MACH] = mach
    ended_by = book[L.B_ENDED_BY]
    if ended_by >= 0 and ev[0][ended_by] == L.EV_GROUND:
        book[L.B_CODE] = L.STATUS_LANDED
        return
    if ended_by >= 0 and ev[0][ended_by] == L.EV_DEPLOY:
        # Deployed at the head of the next pass, before any trigger is looked at again.
        book[L.B_DEPLOY_NEXT] = ev[1][ended_by]
    elif ended_by < 0 and acc[L.A_T] >= t_max:
        book[L.B_CODE] = L.STATUS_TIME_LIMIT
        return
    book[L.B_SEGMENTS] += 1
    if book[L.B_SEGMENTS] >= L.MAX_SEGMENTS:
        fail(acc, book, L.STATUS_SEGMENTS, acc[L.A_T], np.nan, np.nan)
