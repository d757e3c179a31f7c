"""A whole jump: the phase loop over segments, RK4 steps with events, and the summary.

:func:`run_jump` simulates one jump from its packed numbers (``docs/engine.md``). Each pass
deploys what is due, plans a segment (:mod:`skydyn.core.phases`), steps it with RK4
(:mod:`skydyn.core.segment`) to its end or its first terminal event, and refines the segment's
maxima (:mod:`skydyn.core.maxima`); :mod:`skydyn.core.bookkeeping` keeps the summary. In series
mode (``book[B_RECORD] = 1``) every output point, located event and deployment is recorded too; in
summary mode nothing grows with the number of steps. Compiled code raises nothing: a jump that
meets a NaN, an unstable step or a runaway count ends with a status code (``STATUS_*``) and the
numbers that describe it, from which the Python side raises its error.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .bookkeeping import fail, write_summary
from .flightplan import fix_flight
from .jit import jit
from .layout import N_Y, Y_NOW
from .maxima import N_TRACKER
from .phases import deploy_due, fix_piece, plan_events, segment_end_time
from .rhs import derivative_at, mach_number
from .schedule import fix_schedule
from .segment import finish_segment, integrate_segment, segment_phase, start_segment


@jit(allocates=True)
def new_workspace(width, n_mach):
    """Scratch arrays for jumps with up to ``width`` canopies and ``n_mach`` Mach-table rows."""
    n_events = 7 + width + n_mach
    return (
        np.zeros(L.N_Q),
        np.zeros(L.N_QI, np.int64),
        np.zeros(width),  # line-stretch times
        np.zeros(width, np.int64),  # pending
        np.zeros(width, np.int64),  # opened
        np.zeros(width, np.int64),  # ready
        (
            np.zeros(n_events, np.int64),  # kind
            np.zeros(n_events, np.int64),  # canopy
            np.zeros(n_events, np.int64),  # direction
            np.zeros(n_events, np.int64),  # terminal
            np.zeros(n_events),  # level
        ),
        np.zeros(n_events),  # before
        np.zeros(n_events),  # after
        np.zeros(n_events, np.int64),  # crossings in time order
        np.zeros(n_events),  # their step fractions
        np.zeros(L.N_A),
        np.zeros(L.N_B, np.int64),
        np.zeros((N_Y, L.N_STATE)),
        np.zeros((2, N_TRACKER)),
    )


@jit()
def start_jump(jf, ji, air_f, air_i, work):
    """Fill the workspace's scalars for a jump (``jf``/``ji``: its rows of the batch arrays)."""
    q, qi, acc, book = work[0], work[1], work[11], work[12]
    q[:] = 0.0
    qi[:] = 0
    acc[:] = np.nan
    book[:] = 0
    q[L.Q_MASS] = jf[L.JF_MASS]
    q[L.Q_HALF_OVER_MASS] = 0.5 / jf[L.JF_MASS]
    q[L.Q_GROUND] = jf[L.JF_GROUND]
    q[L.Q_JUMPER_DRAG_AREA] = jf[L.JF_JUMPER_DRAG_AREA]
    q[L.Q_JUMPER_AREA] = jf[L.JF_JUMPER_AREA]
    q[L.Q_G_A] = jf[L.JF_GRAVITY_A]
    q[L.Q_G_B] = jf[L.JF_GRAVITY_B]
    q[L.Q_G_C] = jf[L.JF_GRAVITY_C]
    q[L.Q_OFFSET] = jf[L.JF_TEMPERATURE_OFFSET]
    q[L.Q_CANOPY_TOTAL] = jf[L.JF_CANOPY_TOTAL]
    q[L.Q_STEP_BUDGET] = jf[L.JF_STEP_BUDGET]
    q[L.Q_HORIZONTAL_RATIO] = jf[L.JF_HORIZONTAL_DRAG_RATIO]
    q[L.Q_JUMPER_LIFT_AREA] = jf[L.JF_JUMPER_LIFT_AREA]
    q[L.Q_TARGET_EAST] = jf[L.JF_TARGET_EAST]
    q[L.Q_TARGET_NORTH] = jf[L.JF_TARGET_NORTH]
    q[L.Q_BANK] = jf[L.JF_BANK]
    q[L.Q_AIR_MIN] = air_f[L.AF_MIN]
    q[L.Q_AIR_MAX] = air_f[L.AF_MAX]
    q[L.Q_GAS] = air_f[L.AF_GAS_CONSTANT]
    q[L.Q_SOUND_FACTOR] = air_f[L.AF_SOUND_FACTOR]
    q[L.Q_DENSITY] = air_f[L.AF_DENSITY]
    q[L.Q_LOWER] = -np.inf
    q[L.Q_TOP] = np.inf
    q[L.Q_ROW_LOW] = np.inf  # no row cached yet: an empty interval
    q[L.Q_ROW_HIGH] = -np.inf
    q[L.Q_FAST_LOW] = np.inf  # and no layer formula to take directly
    q[L.Q_FAST_HIGH] = -np.inf
    qi[L.QI_GRAVITY] = ji[L.JI_GRAVITY]
    qi[L.QI_AIR] = air_i[L.AI_KIND]
    qi[L.QI_MACH] = 1 if ji[L.JI_MACH_COUNT] > 0 else 0
    qi[L.QI_STATE] = L.N_STATE if ji[L.JI_HORIZONTAL] != 0 else L.VERTICAL_STATE
    book[L.B_CODE] = -1
    book[L.B_DEPLOY_NEXT] = -1
    book[L.B_ENDED_BY] = -1
    book[L.B_MAIN] = ji[L.JI_MAIN]
    book[L.B_PENDING] = ji[L.JI_CANOPIES]
    acc[L.A_BEST_V] = -np.inf
    acc[L.A_BEST_V_T] = 0.0
    acc[L.A_BEST_V_H] = 0.0
    acc[L.A_MAX_MACH_T] = 0.0
    acc[L.A_SUPERSONIC_SINCE] = 0.0
    acc[L.A_SUPERSONIC_TOTAL] = 0.0
    acc[L.A_T] = 0.0
    pending, stretch = work[3], work[2]
    for c in range(ji[L.JI_CANOPIES]):
        pending[c] = c
        stretch[c] = 0.0
    ys = work[13]
    ys[:, :] = 0.0
    # Without horizontal motion only the vertical components are integrated: every row of the
    # workspace holds the exit position, which stays the jump's position throughout.
    ys[:, L.EAST] = jf[L.JF_EXIT_EAST]
    ys[:, L.NORTH] = jf[L.JF_EXIT_NORTH]
    ys[Y_NOW, L.ALTITUDE] = jf[L.JF_EXIT_ALTITUDE]
    ys[Y_NOW, L.DOWNWARD_SPEED] = jf[L.JF_EXIT_SPEED]
    ys[Y_NOW, L.EAST_SPEED] = jf[L.JF_EXIT_EAST_SPEED]
    ys[Y_NOW, L.NORTH_SPEED] = jf[L.JF_EXIT_NORTH_SPEED]
    acc[L.A_EXIT_E] = jf[L.JF_EXIT_EAST]
    acc[L.A_EXIT_N] = jf[L.JF_EXIT_NORTH]


@jit()
def run_jump(
    jf,
    ji,
    canopy_f,
    canopy_i,
    air_f,
    air_i,
    rows,
    breakpoints,
    mach_table,
    pieces,
    cells,
    winds,
    schedule,
    work,
    out,
    series,
    hits,
    deploys,
):
    """Simulate one jump and write its summary into ``out`` (``OUTPUT_FIELDS``); its status.

    ``winds`` is the jump's wind table (``W_*`` columns, lowest level first; no rows: calm), and
    ``schedule`` its jumper's drag schedule (:mod:`skydyn.core.schedule`; no rows: none).

    ``series``, ``hits`` and ``deploys`` receive the output points, events and deployments when
    ``ji[JI_RECORD]`` is set (rows beyond their size are counted, not written).
    """
    q, qi, stretch, pending, opened, ready = work[0], work[1], work[2], work[3], work[4], work[5]
    ev, before, after, order, deltas = work[6], work[7], work[8], work[9], work[10]
    acc, book, ys, trackers = work[11], work[12], work[13], work[14]
    start_jump(jf, ji, air_f, air_i, work)
    book[L.B_RECORD] = ji[L.JI_RECORD]
    m = (q, qi, rows, mach_table, cells, canopy_f, canopy_i, opened, stretch)
    y = ys[Y_NOW]
    fix_flight(y, jf, ji, winds, m)  # the wind at exit, for its Mach number
    mach_start = mach_number(y, m)
    acc[L.A_MAX_MACH] = mach_start
    book[L.B_SUPERSONIC] = 1 if mach_start > 1.0 else 0
    if math.isnan(mach_start):
        fail(acc, book, L.STATUS_NON_FINITE, 0.0, y[L.ALTITUDE], y[L.DOWNWARD_SPEED])
    t_max = jf[L.JF_T_MAX]
    while book[L.B_CODE] < 0:
        t = acc[L.A_T]
        deploy_due(t, y, acc, book, pending, ready, m, hits, deploys)
        next_layer = fix_piece(y[L.ALTITUDE], q[L.Q_GROUND], breakpoints, ji[L.JI_DENSITY_TABLE], pieces, m)
        acc[L.A_T_END] = segment_end_time(t, t_max, m)
        next_level = fix_flight(y, jf, ji, winds, m)
        rising = True
        if ji[L.JI_SCHEDULE] >= L.SCHEDULE_SPEED_LINEAR:  # which way the speed goes, at a row
            derivative_at(t, y, ys, L.Y_SCRATCH, m)
            rising = ys[L.Y_SCRATCH, L.DOWNWARD_SPEED] > 0.0
        next_row, row_level = fix_schedule(t, y, rising, ji, schedule, q, qi)
        acc[L.A_T_END] = min(acc[L.A_T_END], max(next_row, t))
        next_level = max(next_level, row_level)
        mach_now = mach_number(y, m) if qi[L.QI_MACH] != 0 else 0.0
        plan_events(next_layer, next_level, mach_now, book, pending, ev, m)
        book[L.B_ENDED_BY] = -1
        phase = segment_phase(t, m)
        area, rho, mach = start_segment(t, y, ys, ev, before, acc, book, trackers, series, phase, m)
        if book[L.B_CODE] >= 0:
            break
        integrate_segment(
            jf[L.JF_DT],
            area,
            rho,
            mach,
            ev,
            before,
            after,
            order,
            deltas,
            acc,
            book,
            ys,
            trackers,
            series,
            hits,
            phase,
            m,
        )
        if book[L.B_CODE] >= 0:
            break
        finish_segment(t_max, ev, acc, book, ys, trackers, m)
    return write_summary(acc, book, ys, out, m)
