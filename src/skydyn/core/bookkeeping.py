"""What a jump keeps as it goes: the highest speed, recorded output points, failures, the summary.

The summary's numbers are followed through the run (no time series is needed for them) and
written once at the end by :func:`write_summary`, in the order of ``OUTPUT_FIELDS``.
"""

from __future__ import annotations

import math

import numpy as np

from ..constants import STANDARD_GRAVITY
from . import layout as L
from .air import density_at
from .drag import canopy_area, jumper_drag_area
from .flight import airspeed
from .gravity import gravity
from .jit import jit
from .rhs import mach_number
from .schedule import schedule_factor


@jit(inline=True)
def faster(v, t, h, acc):
    """Whether (v, t, h) beats the highest speed so far, as ``max`` over (speed, time, altitude)."""
    best_v, best_t, best_h = acc[L.A_BEST_V], acc[L.A_BEST_V_T], acc[L.A_BEST_V_H]
    return v > best_v or (v == best_v and (t > best_t or (t == best_t and h > best_h)))


@jit(inline=True)
def note_speed(t, y, acc):
    """Keep (t, y) if its speed is the highest so far."""
    v, h = y[L.DOWNWARD_SPEED], y[L.ALTITUDE]
    if faster(v, t, h, acc):
        acc[L.A_BEST_V] = v
        acc[L.A_BEST_V_T] = t
        acc[L.A_BEST_V_H] = h


@jit()
def record_point(series, book, t, y, dydt, phase, m):
    """Record an output point with its derived quantities (series mode); ``dydt`` its derivative."""
    n = book[L.B_SERIES]
    book[L.B_SERIES] = n + 1
    if n >= series.shape[0]:
        return  # counted: the caller runs the jump again with room for every point
    q, qi, rows, mach_table = m[0], m[1], m[2], m[3]
    h = y[L.ALTITUDE]
    mach = mach_number(y, m)
    area = canopy_area(t, qi, m[5], m[6], m[7], m[8])
    jumper = jumper_drag_area(q, mach_table, mach) * schedule_factor(t, y, q, qi)
    series[n, L.S_TIME] = t
    series[n, L.S_ALTITUDE] = h
    series[n, L.S_SPEED] = y[L.DOWNWARD_SPEED]
    acceleration = dydt[L.DOWNWARD_SPEED]
    series[n, L.S_ACCELERATION] = acceleration
    series[n, L.S_DENSITY] = density_at(q, qi, rows, h)
    series[n, L.S_MACH] = mach
    series[n, L.S_DRAG_AREA] = jumper + area if qi[L.QI_OPEN] > 0 else jumper
    total = q[L.Q_CANOPY_TOTAL]
    series[n, L.S_INFLATION] = area / total if total != 0.0 else 0.0
    series[n, L.S_PHASE] = phase
    series[n, L.S_EAST] = y[L.EAST]
    series[n, L.S_NORTH] = y[L.NORTH]
    series[n, L.S_EAST_SPEED] = y[L.EAST_SPEED]
    series[n, L.S_NORTH_SPEED] = y[L.NORTH_SPEED]
    up = gravity(q, qi, h) - acceleration
    if qi[L.QI_STATE] == L.VERTICAL_STATE:
        series[n, L.S_LOAD_FACTOR] = abs(up) / STANDARD_GRAVITY
    else:
        east, north = dydt[L.EAST_SPEED], dydt[L.NORTH_SPEED]
        series[n, L.S_LOAD_FACTOR] = math.sqrt(east * east + north * north + up * up) / STANDARD_GRAVITY


@jit()
def fail(acc, book, code, t, value, detail):
    """End the jump with a failure code and the numbers that describe it."""
    book[L.B_CODE] = code
    acc[L.A_ERROR_TIME] = t
    acc[L.A_ERROR_VALUE] = value
    acc[L.A_ERROR_DETAIL] = detail


@jit()
def write_summary(acc, book, ys, out, m):
    """Write the summary numbers (``OUTPUT_FIELDS``) of a finished jump into ``out``; its status."""
    code = book[L.B_CODE]
    y = ys[L.Y_NOW]
    t = acc[L.A_T]
    for k in range(L.N_OUT):
        out[k] = np.nan
    out[L.O_STEPS] = book[L.B_STEPS]
    if code == L.STATUS_LANDED or code == L.STATUS_TIME_LIMIT:
        if book[L.B_SUPERSONIC] != 0 and mach_number(y, m) > 1.0:
            acc[L.A_SUPERSONIC_TOTAL] += t - acc[L.A_SUPERSONIC_SINCE]
        peak_bad = book[L.B_PEAK_FOUND] != 0 and not math.isfinite(acc[L.A_PEAK])
        if peak_bad or not math.isfinite(acc[L.A_MAX_MACH]):
            code = L.STATUS_NON_FINITE  # a NaN reached a refinement: never report it as a number
            acc[L.A_ERROR_TIME] = t
    if code != L.STATUS_LANDED and code != L.STATUS_TIME_LIMIT:
        out[L.O_ERROR_TIME] = acc[L.A_ERROR_TIME]
        out[L.O_ERROR_VALUE] = acc[L.A_ERROR_VALUE]
        out[L.O_ERROR_DETAIL] = acc[L.A_ERROR_DETAIL]
        return code
    deployed = book[L.B_DEPLOYED] != 0
    deploy_t, deploy_h, deploy_v = acc[L.A_DEPLOY_T], acc[L.A_DEPLOY_H], acc[L.A_DEPLOY_V]
    if math.isnan(deploy_t):
        deploy_t, deploy_h, deploy_v = acc[L.A_FIRST_T], acc[L.A_FIRST_H], acc[L.A_FIRST_V]
    out[L.O_MAX_SPEED] = acc[L.A_BEST_V]
    out[L.O_MAX_SPEED_TIME] = acc[L.A_BEST_V_T]
    out[L.O_MAX_SPEED_ALTITUDE] = acc[L.A_BEST_V_H]
    out[L.O_DEPLOY_TIME] = deploy_t
    out[L.O_DEPLOY_ALTITUDE] = deploy_h
    out[L.O_DEPLOY_SPEED] = deploy_v
    if book[L.B_PEAK_FOUND] != 0:
        out[L.O_PEAK_G] = acc[L.A_PEAK] / STANDARD_GRAVITY
        out[L.O_PEAK_TIME] = acc[L.A_PEAK_T]
    if code == L.STATUS_LANDED:
        out[L.O_IMPACT_SPEED] = y[L.DOWNWARD_SPEED]
        out[L.O_LANDING_TIME] = t
        if deployed:
            out[L.O_CANOPY_TIME] = t - deploy_t
    out[L.O_FREEFALL_TIME] = deploy_t if deployed else t
    out[L.O_FINAL_TIME] = t
    out[L.O_FINAL_ALTITUDE] = y[L.ALTITUDE]
    out[L.O_FINAL_SPEED] = y[L.DOWNWARD_SPEED]
    out[L.O_MAX_MACH] = acc[L.A_MAX_MACH]
    out[L.O_MAX_MACH_TIME] = acc[L.A_MAX_MACH_T]
    out[L.O_MACH1_TIME] = acc[L.A_MACH1_T]
    out[L.O_MACH1_ALTITUDE] = acc[L.A_MACH1_H]
    out[L.O_SUPERSONIC_TIME] = acc[L.A_SUPERSONIC_TOTAL]
    out[L.O_GROUND_ALTITUDE] = m[0][L.Q_GROUND]
    write_positions(code, deployed, acc, y, out, m)
    return code


@jit()
def write_positions(code, deployed, acc, y, out, m):
    """The summary's horizontal numbers: where the jump opened and ended, its drifts, its landing."""
    east, north = y[L.EAST], y[L.NORTH]
    open_e, open_n = acc[L.A_DEPLOY_E], acc[L.A_DEPLOY_N]
    if math.isnan(open_e):
        open_e, open_n = acc[L.A_FIRST_E], acc[L.A_FIRST_N]
    out[L.O_FINAL_EAST] = east
    out[L.O_FINAL_NORTH] = north
    if deployed:
        out[L.O_OPENING_EAST] = open_e
        out[L.O_OPENING_NORTH] = open_n
        out[L.O_FREEFALL_DRIFT] = math.hypot(open_e - acc[L.A_EXIT_E], open_n - acc[L.A_EXIT_N])
        out[L.O_CANOPY_DRIFT] = math.hypot(east - open_e, north - open_n)
    else:
        out[L.O_FREEFALL_DRIFT] = math.hypot(east - acc[L.A_EXIT_E], north - acc[L.A_EXIT_N])
    if code == L.STATUS_LANDED:
        out[L.O_LANDING_EAST] = east
        out[L.O_LANDING_NORTH] = north
        out[L.O_LANDING_GROUND_SPEED] = math.hypot(y[L.EAST_SPEED], y[L.NORTH_SPEED])
        out[L.O_LANDING_VERTICAL_SPEED] = y[L.DOWNWARD_SPEED]
        if m[1][L.QI_STATE] != L.VERTICAL_STATE:
            out[L.O_LANDING_AIRSPEED] = airspeed(y, m[0])
        else:
            out[L.O_LANDING_AIRSPEED] = abs(y[L.DOWNWARD_SPEED])
