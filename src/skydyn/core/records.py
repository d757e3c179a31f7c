"""The core's records: the summary's output columns, status codes, events and the time series.

Part of the core's layout (:mod:`skydyn.core.layout` re-exports every name), kept apart so that
each module stays short. Plain integers, frozen into compiled code by numba.
"""

from __future__ import annotations

from .state import N_STATE

# --- results --------------------------------------------------------------------------------------
#: Float columns of the kernel's output, in the order of :class:`skydyn.results.Summary` (less its
#: ``status``), then the step count and three numbers describing a failure.
OUTPUT_FIELDS = (
    "max_speed",
    "max_speed_time",
    "max_speed_altitude",
    "deploy_time",
    "deploy_altitude",
    "deploy_speed",
    "peak_deceleration_g",
    "peak_deceleration_time",
    "impact_speed",
    "landing_time",
    "freefall_time",
    "canopy_time",
    "final_time",
    "final_altitude",
    "final_speed",
    "max_mach",
    "max_mach_time",
    "mach1_time",
    "mach1_altitude",
    "supersonic_time",
    "ground_altitude",
    "final_east",
    "final_north",
    "opening_east",
    "opening_north",
    "landing_east",
    "landing_north",
    "freefall_drift",
    "canopy_drift",
    "landing_ground_speed",
    "landing_vertical_speed",
    "landing_airspeed",
    "steps",
    "error_time",
    "error_value",
    "error_detail",
)
(
    O_MAX_SPEED,
    O_MAX_SPEED_TIME,
    O_MAX_SPEED_ALTITUDE,
    O_DEPLOY_TIME,
    O_DEPLOY_ALTITUDE,
    O_DEPLOY_SPEED,
    O_PEAK_G,
    O_PEAK_TIME,
    O_IMPACT_SPEED,
    O_LANDING_TIME,
    O_FREEFALL_TIME,
    O_CANOPY_TIME,
    O_FINAL_TIME,
    O_FINAL_ALTITUDE,
    O_FINAL_SPEED,
    O_MAX_MACH,
    O_MAX_MACH_TIME,
    O_MACH1_TIME,
    O_MACH1_ALTITUDE,
    O_SUPERSONIC_TIME,
    O_GROUND_ALTITUDE,
    O_FINAL_EAST,
    O_FINAL_NORTH,
    O_OPENING_EAST,
    O_OPENING_NORTH,
    O_LANDING_EAST,
    O_LANDING_NORTH,
    O_FREEFALL_DRIFT,
    O_CANOPY_DRIFT,
    O_LANDING_GROUND_SPEED,
    O_LANDING_VERTICAL_SPEED,
    O_LANDING_AIRSPEED,
    O_STEPS,
    O_ERROR_TIME,
    O_ERROR_VALUE,
    O_ERROR_DETAIL,
) = range(len(OUTPUT_FIELDS))
N_OUT = len(OUTPUT_FIELDS)

#: Status codes of a jump: how it ended.
STATUS_LANDED = 0
STATUS_TIME_LIMIT = 1
STATUS_UNSTABLE = 2  # error_time: t [s], error_value: the drag's relaxation rate [1/s]
STATUS_NON_FINITE = 3  # a NaN or infinite state or event value (an altitude outside the atmosphere, say)
STATUS_ROOT = 4  # an event could not be located within a step (error_value: the event's kind)
STATUS_SEGMENTS = 5  # more segments than MAX_SEGMENTS (a runaway sequence of events)
STATUS_NOT_RUN = 6  # not simulated (errors = "record" and the interpreted core raised)
STATUS_STEPS = 7  # more than MAX_STEPS steps in one segment (error_value: dt)
STATUS_ROOM = 8  # the time-series buffer is full (series mode only): run again with more rows
STATUS_BUDGET = 9  # the jump's step budget ran out (the interpreted core's quick try)

STATUS_NAMES = {STATUS_LANDED: "landed", STATUS_TIME_LIMIT: "time_limit"}

#: Where the real negative axis leaves classic RK4's stability region: |lambda dt| <= 2.785.
RK4_STABILITY_LIMIT = 2.785

#: Upper bound on the segments of one jump. Every event ends a segment, and a jump has a handful
#: (deployments, line stretches, atmosphere layers, Mach-table nodes); the bound only stops a
#: runaway loop, which a compiled kernel could not otherwise be interrupted from.
MAX_SEGMENTS = 1_000_000
#: Most RK4 steps one segment may take: beyond, the time series alone would need gigabytes, and a
#: step this small gains nothing over RK4's round-off floor.
MAX_STEPS = 2_000_000

# --- events ---------------------------------------------------------------------------------------
#: Event kinds, in the order a segment lists them.
EV_GROUND = 0
EV_MAX_SPEED = 1
EV_MACH1 = 2
EV_DEPLOY = 3
EV_LAYER = 4
EV_MACH_NODE = 5
EV_LEVEL = 6  # a wind table's level or a landing pattern's leg: the right-hand side's kinks
EV_SPEED = 7  # a speed schedule's row, crossed up or down
EVENT_NAMES = ("ground", "max_speed", "mach1", "deploy", "layer", "mach_node", "level", "speed")

# --- time series (series mode) --------------------------------------------------------------------
#: Columns of a recorded output point.
S_TIME = 0
S_ALTITUDE = 1
S_SPEED = 2
S_ACCELERATION = 3  # dv/dt on the segment's right-hand side [m/s^2]
S_DENSITY = 4  # the full model's density [kg/m^3]
S_MACH = 5
S_DRAG_AREA = 6  # total drag area [m^2]
S_INFLATION = 7  # the canopies' drag area over their summed full drag area [-]
S_PHASE = 8  # PHASE_*
S_EAST = 9  # position [m]
S_NORTH = 10
S_EAST_SPEED = 11  # ground velocity [m/s]
S_NORTH_SPEED = 12
S_LOAD_FACTOR = 13  # the aerodynamic force over the weight at g0, |dV/dt - g| / g0 [-]
N_S = 14
PHASE_FREEFALL = 0
PHASE_LINE_STRETCH = 1
PHASE_CANOPY = 2
PHASE_NAMES = ("freefall", "line_stretch", "canopy")

#: Columns of a recorded event hit: kind, canopy (deployments), time, then the state.
H_KIND = 0
H_CANOPY = 1
H_TIME = 2
H_STATE = 3
N_H = H_STATE + N_STATE
#: Columns of a recorded deployment: canopy, time, altitude, speed, line-stretch time, position.
D_CANOPY = 0
D_TIME = 1
D_ALTITUDE = 2
D_SPEED = 3
D_LINE_STRETCH = 4
D_EAST = 5
D_NORTH = 6
N_D = 7
