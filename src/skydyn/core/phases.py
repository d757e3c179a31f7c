"""The phases of a jump: deployments at their triggers, and the segment each phase is integrated in.

The equations change only at located events, each of which ends a segment: a deployment (the
trigger's zero), a line stretch (a known time), the atmosphere's breakpoints and the Mach
numbers of a Mach-dependent drag table (where the right-hand side is not smooth), and the
ground. A segment starts by deploying what is due (:func:`deploy_due`), then fixes the smooth
piece of the atmosphere it is in and the events it watches (:func:`plan_segment`). Mach 1
crossings and speed maxima are located without ending a segment.
"""

from __future__ import annotations

import numpy as np

from . import layout as L
from .air import fix_fast_range, layer_coordinate, row_interval
from .drag import next_stage_end, start_stages
from .jit import jit
from .triggers import trigger_value


@jit()
def _remove(items, count, value):
    """Remove ``value`` from ``items[:count]`` keeping the order; the new count."""
    for m in range(count):
        if items[m] == value:
            for r in range(m, count - 1):
                items[r] = items[r + 1]
            return count - 1
    return count


@jit()
def deploy(c, t, y, acc, book, pending, m, hits, deploys):
    """Deploy canopy c at (t, y): off the pending list, its released canopy closed, its lines
    stretching after the canopy's delay; recorded for the summary (and the series)."""
    qi, canopy_f, canopy_i, opened, stretch = m[1], m[5], m[6], m[7], m[8]
    book[L.B_PENDING] = _remove(pending, book[L.B_PENDING], c)
    released = canopy_i[c, L.CI_RELEASES]
    if released >= 0:
        qi[L.QI_OPEN] = _remove(opened, qi[L.QI_OPEN], released)
        book[L.B_PENDING] = _remove(pending, book[L.B_PENDING], released)
    stretch[c] = t + canopy_f[c, L.CF_LINE_STRETCH]
    opened[qi[L.QI_OPEN]] = c
    qi[L.QI_OPEN] += 1
    h = y[L.ALTITUDE]
    v = y[L.DOWNWARD_SPEED]
    # The summary reports the main's deployment, or the first one without a main.
    if book[L.B_DEPLOYED] == 0:
        acc[L.A_FIRST_T] = t
        acc[L.A_FIRST_H] = h
        acc[L.A_FIRST_V] = v
        acc[L.A_FIRST_E] = y[L.EAST]
        acc[L.A_FIRST_N] = y[L.NORTH]
        book[L.B_DEPLOYED] = 1
    if c == book[L.B_MAIN]:
        acc[L.A_DEPLOY_T] = t
        acc[L.A_DEPLOY_H] = h
        acc[L.A_DEPLOY_V] = v
        acc[L.A_DEPLOY_E] = y[L.EAST]
        acc[L.A_DEPLOY_N] = y[L.NORTH]
    if book[L.B_RECORD] != 0:
        record_hit(hits, book, L.EV_DEPLOY, c, t, y)
        d = book[L.B_DEPLOYS]
        deploys[d, L.D_CANOPY] = c
        deploys[d, L.D_TIME] = t
        deploys[d, L.D_ALTITUDE] = h
        deploys[d, L.D_SPEED] = v
        deploys[d, L.D_LINE_STRETCH] = stretch[c]
        deploys[d, L.D_EAST] = y[L.EAST]
        deploys[d, L.D_NORTH] = y[L.NORTH]
        book[L.B_DEPLOYS] = d + 1


@jit()
def record_hit(hits, book, kind, c, t, y):
    """Record a located event (series mode)."""
    n = book[L.B_HITS]
    if n < hits.shape[0]:
        hits[n, L.H_KIND] = kind
        hits[n, L.H_CANOPY] = c
        hits[n, L.H_TIME] = t
        for i in range(L.N_STATE):
            hits[n, L.H_STATE + i] = y[i]
    book[L.B_HITS] = n + 1


@jit()
def deploy_due(t, y, acc, book, pending, ready, m, hits, deploys):
    """Deploy, at a segment's start, the canopy whose trigger ended the last segment, then every
    pending canopy whose trigger is at or past zero (a canopy released meanwhile is skipped); fix
    the filling times of the staged canopies that stretch or disreef now."""
    canopy_f, canopy_i = m[5], m[6]
    for phase in range(2):
        n_ready = 0
        if phase == 0:
            if book[L.B_DEPLOY_NEXT] >= 0:
                ready[0] = book[L.B_DEPLOY_NEXT]
                n_ready = 1
                book[L.B_DEPLOY_NEXT] = -1
        else:
            for k in range(book[L.B_PENDING]):
                if trigger_value(canopy_f, canopy_i, pending[k], t, y) >= 0.0:
                    ready[n_ready] = pending[k]
                    n_ready += 1
        for k in range(n_ready):
            c = ready[k]
            still_pending = False
            for r in range(book[L.B_PENDING]):
                if pending[r] == c:
                    still_pending = True
            if still_pending:
                deploy(c, t, y, acc, book, pending, m, hits, deploys)
    start_stages(t, y, m)  # staged canopies whose lines stretch or that disreef now


@jit()
def fix_piece(h, ground, breakpoints, density_table, pieces, m):
    """Fix the smooth piece of the atmosphere the segment starts in at altitude h [m].

    The right-hand side evaluates this piece's formula (clamped to it) for the whole segment, so
    it stays smooth as RK4's order requires; the current table row and the piece's interpolated
    density cells are cached. Returns the breakpoint the segment stops at, or -inf.
    """
    q, qi, rows = m[0], m[1], m[2]
    lower = -np.inf
    upper = np.inf
    next_layer = -np.inf
    for k in range(breakpoints.shape[0]):
        b = breakpoints[k]
        if b < h - L.ON_BREAKPOINT:
            if b > lower:
                lower = b
        elif b < upper:
            upper = b
        if ground < b < h - L.ON_BREAKPOINT and b > next_layer:
            next_layer = b
    q[L.Q_LOWER] = lower
    q[L.Q_TOP] = np.nextafter(upper, -np.inf)
    kind = qi[L.QI_AIR]
    if kind != L.AIR_CONSTANT and kind != L.PYTHON_MODEL and rows.shape[0] > 1:
        clamped = min(max(h, q[L.Q_LOWER]), q[L.Q_TOP])
        x = clamped if kind != L.AIR_GEOPOTENTIAL else layer_coordinate(kind, clamped)
        row, q[L.Q_ROW_LOW], q[L.Q_ROW_HIGH] = row_interval(kind, rows, x)
        qi[L.QI_ROW] = row
        fix_fast_range(q, qi)
    qi[L.QI_FIRST_CELL] = -1
    if density_table >= 0:
        # The piece's index is the number of breakpoints below it, as for ``lower``.
        piece = density_table
        for k in range(breakpoints.shape[0]):
            if breakpoints[k] < h - L.ON_BREAKPOINT:
                piece += 1
        if pieces[piece, L.P_FIRST_CELL] >= 0.0:
            q[L.Q_CELLS_START] = pieces[piece, L.P_START]
            q[L.Q_CELLS_END] = pieces[piece, L.P_END]
            q[L.Q_CELLS_INVERSE_WIDTH] = pieces[piece, L.P_INVERSE_WIDTH]
            qi[L.QI_FIRST_CELL] = int(pieces[piece, L.P_FIRST_CELL])
            qi[L.QI_CELLS] = int(pieces[piece, L.P_CELLS])
    return next_layer


@jit(inline=True)
def _add_event(ev, n, kind, c, level, direction, terminal):
    ev_kind, ev_canopy, ev_direction, ev_terminal, ev_level = ev[0], ev[1], ev[2], ev[3], ev[4]
    ev_kind[n] = kind
    ev_canopy[n] = c
    ev_level[n] = level
    ev_direction[n] = direction
    ev_terminal[n] = terminal
    return n + 1


@jit()
def plan_events(next_layer, next_level, mach_now, book, pending, ev, m):
    """List the segment's events: ground, speed maximum, Mach 1, each pending trigger, the next
    breakpoint below, the next wind level or pattern leg below, and the Mach-table nodes the
    jumper is not on (``mach_now``: its Mach)."""
    mach_table = m[3]
    n = _add_event(ev, 0, L.EV_GROUND, 0, 0.0, -1, 1)
    n = _add_event(ev, n, L.EV_MAX_SPEED, 0, 0.0, -1, 0)
    n = _add_event(ev, n, L.EV_MACH1, 0, 0.0, 0, 0)
    for k in range(book[L.B_PENDING]):
        n = _add_event(ev, n, L.EV_DEPLOY, pending[k], 0.0, 1, 1)
    if next_layer > -np.inf:
        n = _add_event(ev, n, L.EV_LAYER, 0, next_layer, -1, 1)
    if next_level > -np.inf and next_level > m[0][L.Q_GROUND]:
        n = _add_event(ev, n, L.EV_LEVEL, 0, next_level, -1, 1)
    kind = m[1][L.QI_SCHEDULE]
    if kind == L.SCHEDULE_SPEED_LINEAR or kind == L.SCHEDULE_SPEED_STEP:
        if m[0][L.Q_SCHEDULE_BELOW] > -np.inf:
            n = _add_event(ev, n, L.EV_SPEED, 0, m[0][L.Q_SCHEDULE_BELOW], -1, 1)
        if m[0][L.Q_SCHEDULE_ABOVE] < np.inf:
            n = _add_event(ev, n, L.EV_SPEED, 0, m[0][L.Q_SCHEDULE_ABOVE], 1, 1)
    if m[1][L.QI_MACH] != 0:
        for k in range(1, mach_table.shape[0] - 1):
            node = mach_table[k, 0]
            if abs(mach_now - node) > 1e-12:
                n = _add_event(ev, n, L.EV_MACH_NODE, 0, node, 0, 1)
    book[L.B_EVENTS] = n


@jit()
def segment_end_time(t, t_max, m):
    """The segment's end unless an event comes first: the time limit, the next line stretch or a
    staged canopy's next kink."""
    qi, opened, stretch = m[1], m[7], m[8]
    t_end = t_max
    for k in range(qi[L.QI_OPEN]):
        c = opened[k]
        if stretch[c] > t and stretch[c] < t_end:
            t_end = stretch[c]
    return next_stage_end(t, t_end, m)
