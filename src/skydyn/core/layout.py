"""The numbers the core reads and writes: named state components and the flat array layout.

A batch of jumps is handed to the core as a handful of numpy arrays; the
constants here name their columns. They are plain integers so that numba
freezes them into the compiled code, and this module imports nothing heavier
than the standard library, so packing models never pulls numba in.

The state vector
    ``y[ALTITUDE]`` geometric altitude [m, up], ``y[DOWNWARD_SPEED]`` [m/s], then the
    horizontal position ``y[EAST]``, ``y[NORTH]`` [m] and ground velocity ``y[EAST_SPEED]``,
    ``y[NORTH_SPEED]`` [m/s] in a local east-north-up frame over a flat Earth. A jump with no
    horizontal motion (no wind, no aircraft speed, no lift) integrates only the first
    ``VERTICAL_STATE`` components, with the vertical right-hand side: the paper's model, exactly.
    A new component is a new name here and a line in the right-hand side.

Per jump (row ``j``)
    ``jump_f[j, JF_*]`` floats, ``jump_i[j, JI_*]`` integers.
Per canopy (``c`` in scenario order)
    ``canopy_f[j, c, CF_*]`` floats, ``canopy_i[j, c, CI_*]`` integers.
Per atmosphere of the batch's pool (row ``a``)
    ``air_f[a, AF_*]`` floats, ``air_i[a, AI_*]`` integers; its rows are
    ``rows[AI_ROW_START : AI_ROW_START + AI_ROW_COUNT]`` (eight columns for a
    layer, three for a tabulated profile) and its breakpoints
    ``breakpoints[AI_BP_START : AI_BP_START + AI_BP_COUNT]``.
Mach tables
    ``mach[JI_MACH_START : JI_MACH_START + JI_MACH_COUNT]``, columns Mach
    number and drag coefficient.
Interpolated density (``density="interpolated"``)
    ``pieces[JI_DENSITY_TABLE + k, P_*]`` for the atmosphere's k-th smooth
    piece, and the cubic coefficients of its cells in ``cells``.
"""

from __future__ import annotations

# --- the state vector (:mod:`.state`) -------------------------------------------------------------
from .state import *  # noqa: F403

# --- per jump, floats -----------------------------------------------------------------------------
JF_MASS = 0
JF_EXIT_ALTITUDE = 1
JF_EXIT_SPEED = 2
JF_GROUND = 3
JF_JUMPER_DRAG_AREA = 4  # subsonic Cd*A [m^2]
JF_JUMPER_AREA = 5  # reference area [m^2] that multiplies a Mach table's C_D
JF_GRAVITY_A = 6  # g, g0 or WGS-84 surface gravity [m/s^2]
JF_GRAVITY_B = 7  # Earth radius [m] or the WGS-84 linear coefficient [1/m]
JF_GRAVITY_C = 8  # WGS-84 quadratic coefficient [1/m^2]
JF_TEMPERATURE_OFFSET = 9  # [K]
JF_DT = 10  # RK4 step [s]
JF_T_MAX = 11  # time limit [s]
JF_CANOPY_TOTAL = 12  # the canopies' summed full drag area [m^2] (the series' inflated fraction)
JF_STEP_BUDGET = 13  # stop with STATUS_BUDGET after this many RK4 steps in all (0: no budget)
JF_EXIT_EAST = 14  # exit position [m] (from the target, or the point below exit)
JF_EXIT_NORTH = 15
JF_EXIT_EAST_SPEED = 16  # ground velocity at exit [m/s]: the aircraft's airspeed plus the wind
JF_EXIT_NORTH_SPEED = 17
JF_HORIZONTAL_DRAG_RATIO = 18  # the jumper's drag area to horizontal relative wind over vertical's
JF_JUMPER_LIFT_AREA = 19  # the jumper's C_L S in freefall [m^2] (a wingsuit, a tracking suit)
JF_FREEFALL_HEADING = 20  # [rad true] the heading a lifting jumper flies in freefall
JF_HEADING = 21  # [rad true] the canopy's heading (fixed; the fallback of the other steerings)
JF_TARGET_EAST = 22  # the landing target [m]
JF_TARGET_NORTH = 23
JF_DOWNWIND_HEIGHT = 24  # the landing pattern's legs start at these heights above ground [m]
JF_BASE_HEIGHT = 25
JF_FINAL_HEIGHT = 26
JF_BANK = 27  # the largest bank angle a turn is flown at [rad]
JF_HAND = 28  # +1: a left-hand pattern (left turns), -1: right-hand
JF_ENTRY_EAST = 29  # where the pattern's downwind leg starts [m] (skydyn.models.flight.pattern_entry)
JF_ENTRY_NORTH = 30
#: A lifting jumper's freefall flight plan: after the first leg (``JF_FREEFALL_HEADING``), turns at
#: these heights above ground [m] onto these headings [rad true]; a height of 0: no such turn.
JF_FREEFALL_TURN_2 = 31
JF_FREEFALL_HEADING_2 = 32
JF_FREEFALL_TURN_3 = 33
JF_FREEFALL_HEADING_3 = 34
N_JF = 35

# --- per jump, integers ---------------------------------------------------------------------------
JI_AIR = 0  # row of the atmosphere pool
JI_GRAVITY = 1  # GRAVITY_*
JI_MACH_START = 2
JI_MACH_COUNT = 3  # 0: a constant C_D
JI_CANOPIES = 4
JI_MAIN = 5  # index of the canopy named "main" (whose deployment the summary reports), or -1
JI_DENSITY_TABLE = 6  # first row of the jump's interpolated density in ``pieces``, or -1: exact density
JI_RECORD = 7  # 1: record the time series, events and deployments (series mode)
JI_HORIZONTAL = 8  # 1: integrate the horizontal motion (N_STATE components), 0: vertical only
JI_WIND_START = 9  # rows of the wind pool ``winds`` (W_*), lowest first
JI_WIND_COUNT = 10
JI_STEERING = 11  # STEER_*: how a lifting canopy is flown
JI_SCHEDULE = 12  # SCHEDULE_*: the jumper's drag area in time or height (skydyn.core.schedule)
JI_SCHEDULE_START = 13  # its rows in the Mach-table pool: (time [s] or height [m], factor [-])
JI_SCHEDULE_COUNT = 14
N_JI = 15

# --- per canopy -----------------------------------------------------------------------------------
CF_DRAG_AREA = 0  # full Cd*A [m^2]
CF_LINE_STRETCH = 1  # delay from deployment to line stretch [s]
CF_TRIGGER_A = 2  # altitude [m], time [s] or speed [m/s]; the AAD's altitude
CF_TRIGGER_B = 3  # the AAD's speed [m/s]
CF_INFLATION_A = 4  # tau [s], or the logistic midpoint [s]
CF_INFLATION_B = 5  # the logistic rate [1/s]
CF_INFLATION_START = 6  # the logistic sigmoid at line stretch [-]
# A staged filling law (INFLATION_STAGED, skydyn.models.filling): its numbers, then the times the
# phase loop sets at line stretch and at disreef from the speed and density there.
CF_FILL_DISTANCE = 7  # first stage's filling distance n D0 [m]: t1 = n D0 / v at line stretch
CF_FILL_EXPONENT = 8  # first stage's growth exponent j [-]: f = r (s / t1)^j
CF_REEFED_FRACTION = 9  # drag fraction r held after the first stage [-]; 1: unreefed
CF_HOLD_DISTANCE = 10  # reefed stage's length as a distance [m] (slider descent): hold = d / v
CF_DISREEF_AT = 11  # earliest disreef [s after line stretch] (a reefing cutter's delay)
CF_DISREEF_DISTANCE = 12  # second stage's filling distance [m]: t2 = d / v at disreef
CF_DISREEF_EXPONENT = 13  # second stage's growth exponent [-]
CF_DENSITY_EXPONENT = 14  # k: each filling time times (rho_sea_level / rho)^k
CF_FILL_TIME = 15  # t1 [s], set at line stretch
CF_DISREEF_START = 16  # disreef [s after line stretch], set at line stretch
CF_DISREEF_TIME = 17  # t2 [s], set at disreef
CF_LIFT_AREA = 18  # C_L S at trim [m^2]: 0 for a canopy of pure drag
CF_STALL_DRAG_AREA = 19  # a lifting canopy's C_D S when the air meets it square on [m^2]
N_CF = 20

CI_TRIGGER = 0  # TRIGGER_*
CI_INFLATION = 1  # INFLATION_*
CI_RELEASES = 2  # index of the canopy released at this one's deployment, or -1
CI_FLIES = 3  # 1: a gliding canopy whose drag area includes the pilot's (it replaces the jumper's)
N_CI = 4

# --- per atmosphere -------------------------------------------------------------------------------
AF_MIN = 0
AF_MAX = 1
AF_GAS_CONSTANT = 2  # [J/(kg K)]
AF_SOUND_FACTOR = 3  # gamma * R [J/(kg K)]
AF_DENSITY = 4  # a constant atmosphere's density [kg/m^3]
N_AF = 5

AI_KIND = 0  # AIR_*
AI_ROW_START = 1
AI_ROW_COUNT = 2
AI_BP_START = 3
AI_BP_COUNT = 4
N_AI = 5

#: Interpolated density (``density="interpolated"``): one row of ``pieces`` per smooth piece of
#: the atmosphere (between breakpoints, lowest first), cubic cells in ``cells``.
P_START = 0  # altitude of the first cell's bottom [m]
P_END = 1  # altitude of the last cell's top [m]
P_INVERSE_WIDTH = 2  # 1 / cell height [1/m]
P_FIRST_CELL = 3  # row of ``cells``; -1 where the table does not cover the piece
P_CELLS = 4
N_P = 5

N_ROW = 8  # columns of the row pool: base, T0, lapse, P, Tref, n, a, b (layers); z, ln p, T or ln rho

# --- model kinds ----------------------------------------------------------------------------------
AIR_LAYERED = 0  # layer coordinate = geometric altitude
AIR_GEOPOTENTIAL = 1  # layer coordinate = geopotential altitude (U.S. Standard Atmosphere 1976)
AIR_CONSTANT = 2
AIR_TABLE_TEMPERATURE = 3  # ln p and T linear in altitude
AIR_TABLE_DENSITY = 4  # ln p and ln rho linear in altitude

GRAVITY_CONSTANT = 0
GRAVITY_INVERSE_SQUARE = 1
GRAVITY_WGS84 = 2

TRIGGER_ALTITUDE = 0
TRIGGER_TIME = 1
TRIGGER_SPEED = 2
TRIGGER_AAD = 3

#: A model the core has no formula for (a Python callable trigger, an atmosphere class of one's
#: own): it is evaluated by a Python hook, so the jump runs on the interpreted core.
PYTHON_MODEL = 99

#: Wind pool columns: geometric altitude MSL [m], east and north components [m/s].
W_ALTITUDE = 0
W_EAST = 1
W_NORTH = 2
N_W = 3

#: The jumper's drag schedule (``JI_SCHEDULE``): by time after exit or height above ground, linear
#: between rows or held from each row.
SCHEDULE_NONE = 0
SCHEDULE_TIME_LINEAR = 1
SCHEDULE_TIME_STEP = 2
SCHEDULE_HEIGHT_LINEAR = 3
SCHEDULE_HEIGHT_STEP = 4
SCHEDULE_SPEED_LINEAR = 5  # by downward speed [m/s]: its rows are crossed either way (EV_SPEED)
SCHEDULE_SPEED_STEP = 6

#: How a lifting canopy is steered (``JI_STEERING``).
STEER_FIXED = 0  # a fixed heading
STEER_INTO_WIND = 1  # facing the wind at its height
STEER_TARGET = 2  # toward the target (into the wind over it)
STEER_PATTERN = 3  # toward the target, then downwind, base and final legs by height
STEERING_NAMES = ("heading", "into_wind", "target", "pattern")

#: The heading a segment's lifting body is flown to (``QI_COMMAND``): fixed, at an angle from
#: the direction the wind blows from (``Q_COMMAND_ANGLE``), or toward the target.
COMMAND_FIXED = 0
COMMAND_WIND = 1
COMMAND_TARGET = 2

INFLATION_EXPONENTIAL = 0
INFLATION_INSTANT = 1
INFLATION_LOGISTIC = 2
INFLATION_STAGED = 3  # filling time from the speed at line stretch, reefed stages (CF_FILL_* ...)

#: Sea-level density [kg/m^3] a staged law's filling times are referred to (CF_DENSITY_EXPONENT).
FILL_REFERENCE_DENSITY = 1.225
#: Slowest speed [m/s] a filling time is computed from (a canopy stretched at rest still fills).
FILL_MIN_SPEED = 1.0

# --- results: the summary's columns, status codes, events, the series (:mod:`.records`) ---------
from .records import *  # noqa: E402, F403

# --- a jump's working scalars (the core's workspace) ----------------------------------------------
#: One float array ``q`` and one integer array ``qi`` per jump in progress.
Q_MASS = 0
Q_HALF_OVER_MASS = 1
Q_GROUND = 2
Q_JUMPER_DRAG_AREA = 3
Q_JUMPER_AREA = 4
Q_G_A = 5
Q_G_B = 6
Q_G_C = 7
Q_OFFSET = 8
Q_AIR_MIN = 9
Q_AIR_MAX = 10
Q_GAS = 11
Q_SOUND_FACTOR = 12
Q_DENSITY = 13
Q_LOWER = 14  # the current atmosphere piece is [lower, top]
Q_TOP = 15
Q_CELLS_START = 16  # the current piece's interpolated density: [start, end], 1 / cell height
Q_CELLS_END = 17
Q_CELLS_INVERSE_WIDTH = 18
Q_ROW_LOW = 19  # coordinates [low, high) where the current row of ``rows`` applies
Q_ROW_HIGH = 20
Q_CANOPY_TOTAL = 21
Q_STEP_BUDGET = 22
Q_HORIZONTAL_RATIO = 23
Q_JUMPER_LIFT_AREA = 24
Q_WIND_ALTITUDE = 25  # the segment's wind: its value at Q_WIND_ALTITUDE and slopes [1/s]
Q_WIND_EAST = 26
Q_WIND_NORTH = 27
Q_WIND_EAST_SLOPE = 28
Q_WIND_NORTH_SLOPE = 29
Q_HEADING_EAST = 30  # the fixed heading's unit vector
Q_HEADING_NORTH = 31
Q_COMMAND_ANGLE = 32  # COMMAND_WIND: the heading's angle from the wind's direction [rad]
Q_TARGET_EAST = 33
Q_TARGET_NORTH = 34
Q_BANK = 35
Q_SCHEDULE_AT = 36  # the segment's piece of the drag schedule: its start, factor there, slope
Q_SCHEDULE_FACTOR = 37
Q_SCHEDULE_SLOPE = 38
Q_SCHEDULE_BELOW = 39  # a speed schedule's piece: the rows below and above the speed [m/s]
Q_SCHEDULE_ABOVE = 40
Q_FAST_LOW = 41  # geometric altitudes [low, high] where the cached row's layer formula applies as is
Q_FAST_HIGH = 42
N_Q = 43

QI_GRAVITY = 0
QI_AIR = 1
QI_OPEN = 2  # number of open canopies
QI_MACH = 3  # 1 when the jumper's C_D depends on the Mach number
QI_FIRST_CELL = 4  # the current piece's first row of ``cells``, or -1: exact density
QI_CELLS = 5
QI_ROW = 6  # the row of ``rows`` that applies in [Q_ROW_LOW, Q_ROW_HIGH)
QI_STATE = 7  # the components integrated: VERTICAL_STATE or N_STATE
QI_COMMAND = 8  # COMMAND_*: the segment's heading command
QI_LIFT = 9  # 1 when the segment's body has lift or a gliding canopy is out (it is steered)
QI_SCHEDULE = 10  # SCHEDULE_* of the segment
N_QI = 11

#: Outcomes of locating an event.
ROOT_OK = 0
ROOT_SIGN = 1
ROOT_NAN = 2
ROOT_CONVERGENCE = 3

#: Brent's root finder (event location) and bounded minimiser (maxima between output points):
#: the tolerances and iteration limits scipy's brentq and minimize_scalar are given or default to.
BRENT_XTOL = 1e-14
BRENT_RTOL = 4.0 * 2.220446049250313e-16
BRENT_ITERATIONS = 200
MINIMISER_CALLS = 500
#: A state this close to an atmosphere breakpoint [m] is on it (event residuals are ~1e-12 m).
ON_BREAKPOINT = 1e-7

# --- a jump's bookkeeping between segments ---------------------------------------------------------
#: Floats ``acc[A_*]``: the state of the summary, and a failure's numbers.
A_BEST_V = 0  # the highest speed so far, its time and altitude
A_BEST_V_T = 1
A_BEST_V_H = 2
A_PEAK = 3  # the peak deceleration [m/s^2] and its time
A_PEAK_T = 4
A_MAX_MACH = 5
A_MAX_MACH_T = 6
A_SUPERSONIC_SINCE = 7
A_SUPERSONIC_TOTAL = 8
A_MACH1_T = 9
A_MACH1_H = 10
A_FIRST_T = 11  # the first deployment
A_FIRST_H = 12
A_FIRST_V = 13
A_DEPLOY_T = 14  # the main's deployment
A_DEPLOY_H = 15
A_DEPLOY_V = 16
A_ERROR_TIME = 17
A_ERROR_VALUE = 18
A_ERROR_DETAIL = 19
A_T = 20  # the time of the current state
A_T_END = 21  # where the segment ends unless an event ends it first
A_FIRST_E = 22  # the first deployment's position
A_FIRST_N = 23
A_DEPLOY_E = 24  # the main's
A_DEPLOY_N = 25
A_EXIT_E = 26  # the exit's position
A_EXIT_N = 27
N_A = 28

#: Integers ``book[B_*]``.
B_CODE = 0  # -1 while running, then a STATUS_*
B_PEAK_FOUND = 1
B_SUPERSONIC = 2
B_DEPLOYED = 3
B_PENDING = 4  # canopies not yet deployed
B_DEPLOY_NEXT = 5  # the canopy whose trigger ended the last segment, or -1
B_EVENTS = 6  # events of the segment
B_ENDED_BY = 7  # the event that ended the segment, or -1
B_SEGMENTS = 8
B_STEPS = 9
B_SERIES = 10  # recorded output points, event hits and deployments (series mode)
B_HITS = 11
B_DEPLOYS = 12
B_RECORD = 13  # 1 in series mode
B_MAIN = 14  # the canopy named "main", or -1
B_ON_LEVEL = 15  # events 0..2 taken at the instant the last segment ended: B_ON_LEVEL + event
N_B = 18

#: Crossings this close in time [s] to a terminal event happen at its instant: they are one event
#: (Brent locates each to 1e-14 s, so two roots of one instant differ by a few 1e-14 s).
COINCIDENT = 4.0 * 1e-14

# --- a jump's state workspace ---------------------------------------------------------------------
#: Rows of a jump's state workspace ``ys``: the state, the next state, a located event's state,
#: k1–k4 and the end-of-step derivative (``k``), a stage state, and scratch for rare paths.
Y_NOW = 0
Y_NEW = 1
Y_HIT = 2
Y_WINDOW = 3
Y_STAGE = 4
Y_K = 5
Y_SCRATCH = Y_K + 5
N_Y = Y_SCRATCH + 6
