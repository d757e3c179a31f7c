"""The air: density and speed of sound of the packed atmosphere models, at a geometric altitude.

The numbers the atmosphere models pack (:meth:`skydyn.models.atmosphere.Atmosphere.core_model`):
a layer table (NASA Glenn's fits, the U.S. Standard Atmosphere 1976 in its geopotential
coordinate), a constant density, or a measured profile with ln p and T (or ln rho) linear in
altitude. Each formula is the model's own, operation for operation, so the core's numbers are
the model's. Below the model's floor the air is held at the floor: the RK4 stages of the step
that lands can reach a little below a sounding that starts at the ground.
"""

from __future__ import annotations

import math

import numpy as np

from . import layout as L
from .hooks import python_density, python_sound
from .jit import jit

#: Earth's radius of the U.S. Standard Atmosphere 1976's geopotential altitude [m].
US1976_EARTH_RADIUS = 6356766.0
#: Temperature [K] that a constant-density atmosphere reports (U.S. standard sea level).
CONSTANT_AIR_TEMPERATURE = 288.15


@jit(inline=True)
def bisect_right(table, column, x):
    """bisect.bisect_right over ``table[:, column]``."""
    lo = 0
    hi = table.shape[0]
    while lo < hi:
        mid = (lo + hi) // 2
        if x < table[mid, column]:
            hi = mid
        else:
            lo = mid + 1
    return lo


@jit(inline=True)
def is_layered(kind):
    """Whether an air kind is a layer table (geometric or geopotential coordinate)."""
    return kind == L.AIR_LAYERED or kind == L.AIR_GEOPOTENTIAL


@jit(inline=True)
def table_row(kind, rows, x):
    """The row of an atmosphere's table that applies at coordinate x, as bisection finds it."""
    k = bisect_right(rows, 0, x)
    if is_layered(kind):
        return k - 1 if k > 0 else 0
    return min(max(k - 1, 0), rows.shape[0] - 2)


@jit()
def row_interval(kind, rows, x):
    """(row, low, high): the row at coordinate x and the coordinates [low, high) where it applies."""
    r = table_row(kind, rows, x)
    last = rows.shape[0] - 1 if is_layered(kind) else rows.shape[0] - 2
    low = -np.inf if r == 0 else rows[r, 0]
    high = np.inf if r >= last else rows[r + 1, 0]
    return r, low, high


@jit(inline=True)
def layer_coordinate(kind, z):
    """The coordinate a layer table is written in: geometric altitude, or geopotential (1976)."""
    return z if kind == L.AIR_LAYERED else US1976_EARTH_RADIUS * z / (US1976_EARTH_RADIUS + z)


@jit(inline=True)
def cached_row(q, qi, rows, x):
    """The table row at coordinate x: the segment's cached row inside its interval, else bisection."""
    if q[L.Q_ROW_LOW] <= x < q[L.Q_ROW_HIGH]:
        return qi[L.QI_ROW]
    return table_row(qi[L.QI_AIR], rows, x)


@jit(inline=True)
def layer_density(q, rows, r, x):
    """Air density [kg/m^3] by row r of a layer table at its coordinate x: T linear in x, p by the
    row's power law and/or exponential (Q_OFFSET added to T for the density).

    ``rho = p_b / (R (T + offset)) (T / T_b)^n exp(a - b x)``: the quotient is taken beside the
    power, which is the longest chain of a step in the exact density, and ``(T / T_b)^n`` is
    ``exp(n ln(T / T_b))`` — libm's ``exp`` and ``log`` take about 15 % less time in a chain than
    its ``pow`` (26.8 against 31.4 ns, measured), which carries extra precision to stay within
    about half an ulp. Both change the density by a
    few ulps: within 2e-15 relative of the ``pow`` form over the U.S. 1976 and NASA Glenn layers,
    whose ``|n ln(T / T_b)|`` is at most about 3 (measured: 7.8e-16; ``tests/test_atmosphere.py``).
    The layered models' scalar density does the same operations.
    """
    temperature = rows[r, 1] + rows[r, 2] * (x - rows[r, 0])
    rho = rows[r, 3] / (q[L.Q_GAS] * (temperature + q[L.Q_OFFSET]))
    # An exponent 0 is a factor exactly 1 either way, so it is skipped.
    if rows[r, 5] != 0.0:
        rho = rho * math.exp(rows[r, 5] * math.log(temperature / rows[r, 4]))
    if rows[r, 6] != 0.0 or rows[r, 7] != 0.0:
        rho = rho * math.exp(rows[r, 6] - rows[r, 7] * x)
    return rho


@jit(inline=True)
def layer_sound(q, rows, r, x):
    """Speed of sound [m/s] by row r of a layer table at its coordinate x."""
    temperature = rows[r, 1] + rows[r, 2] * (x - rows[r, 0]) + q[L.Q_OFFSET]
    return math.sqrt(q[L.Q_SOUND_FACTOR] * temperature)


@jit()
def fix_fast_range(q, qi):
    """Fix the geometric altitudes where the segment's cached row applies with no check at all.

    Within [Q_FAST_LOW, Q_FAST_HIGH] a layer table's altitude is inside the model's range (no
    clamping, no NaN), inside the segment's piece and inside the cached row's interval, so
    :func:`density` and :func:`speed_of_sound` go straight to the row's formula: the numbers they
    would reach through every check, with a dozen fewer branches a call. A geopotential table's
    interval is mapped back to geometric altitude and narrowed by far more than the mapping's
    rounding (1e-12 relative, 1 nm), so that every altitude inside maps into the row.
    """
    kind = qi[L.QI_AIR]
    low = max(q[L.Q_LOWER], q[L.Q_AIR_MIN])
    high = min(q[L.Q_TOP], q[L.Q_AIR_MAX])
    if not is_layered(kind):
        low, high = np.inf, -np.inf
    elif kind == L.AIR_LAYERED:
        low = max(low, q[L.Q_ROW_LOW])
        high = min(high, np.nextafter(q[L.Q_ROW_HIGH], -np.inf))
    else:
        radius = US1976_EARTH_RADIUS
        row_low, row_high = q[L.Q_ROW_LOW], q[L.Q_ROW_HIGH]
        if row_low > -np.inf:
            z = radius * row_low / (radius - row_low)
            low = max(low, z + abs(z) * 1e-12 + 1e-9)
        if row_high < np.inf:
            z = radius * row_high / (radius - row_high)
            high = min(high, z - abs(z) * 1e-12 - 1e-9)
    q[L.Q_FAST_LOW] = low
    q[L.Q_FAST_HIGH] = high


@jit(inline=True)
def density(q, qi, rows, z):
    """Air density [kg/m^3] at geometric altitude z [m]; NaN above the model's range."""
    if q[L.Q_FAST_LOW] <= z <= q[L.Q_FAST_HIGH]:
        return layer_density(q, rows, qi[L.QI_ROW], layer_coordinate(qi[L.QI_AIR], z))
    if z < q[L.Q_AIR_MIN]:
        z = q[L.Q_AIR_MIN]
    if not (q[L.Q_AIR_MIN] <= z <= q[L.Q_AIR_MAX]):
        return np.nan
    kind = qi[L.QI_AIR]
    if kind == L.AIR_CONSTANT:
        return q[L.Q_DENSITY]
    if kind == L.PYTHON_MODEL:
        return python_density(z)
    if is_layered(kind):
        x = layer_coordinate(kind, z)
        return layer_density(q, rows, cached_row(q, qi, rows, x), x)
    i = cached_row(q, qi, rows, z)
    weight = (z - rows[i, 0]) / (rows[i + 1, 0] - rows[i, 0])
    pressure = math.exp(rows[i, 1] + weight * (rows[i + 1, 1] - rows[i, 1]))
    profile = rows[i, 2] + weight * (rows[i + 1, 2] - rows[i, 2])
    if kind == L.AIR_TABLE_TEMPERATURE:
        return pressure / (q[L.Q_GAS] * profile)
    return math.exp(profile)


@jit(inline=True)
def speed_of_sound(q, qi, rows, z):
    """Speed of sound sqrt(gamma R T) [m/s] at geometric altitude z [m]; NaN above the range."""
    if q[L.Q_FAST_LOW] <= z <= q[L.Q_FAST_HIGH]:
        return layer_sound(q, rows, qi[L.QI_ROW], layer_coordinate(qi[L.QI_AIR], z))
    kind = qi[L.QI_AIR]
    if kind == L.AIR_CONSTANT:
        return math.sqrt(q[L.Q_SOUND_FACTOR] * CONSTANT_AIR_TEMPERATURE)
    if z < q[L.Q_AIR_MIN]:  # held at the floor, as the density
        z = q[L.Q_AIR_MIN]
    if not (q[L.Q_AIR_MIN] <= z <= q[L.Q_AIR_MAX]):
        return np.nan
    if kind == L.PYTHON_MODEL:
        return python_sound(z)
    if is_layered(kind):
        x = layer_coordinate(kind, z)
        return layer_sound(q, rows, cached_row(q, qi, rows, x), x)
    # A tabulated profile's temperature, as the model interpolates it.
    i = cached_row(q, qi, rows, z)
    weight = (z - rows[i, 0]) / (rows[i + 1, 0] - rows[i, 0])
    profile = rows[i, 2] + weight * (rows[i + 1, 2] - rows[i, 2])
    if kind == L.AIR_TABLE_TEMPERATURE:
        return math.sqrt(q[L.Q_SOUND_FACTOR] * profile)
    pressure = math.exp(rows[i, 1] + weight * (rows[i + 1, 1] - rows[i, 1]))
    return math.sqrt(q[L.Q_SOUND_FACTOR] * (pressure / (q[L.Q_GAS] * math.exp(profile))))


@jit()
def speed_of_sound_at(q, qi, rows, z):
    """:func:`speed_of_sound` as a function of its own, for the paths taken once a segment or event."""
    return speed_of_sound(q, qi, rows, z)


@jit()
def density_at(q, qi, rows, z):
    """:func:`density` as a function of its own."""
    return density(q, qi, rows, z)


@jit(inline=True)
def piece_density(q, qi, rows, cells, z):
    """The density of the segment's smooth piece at z [m] (clamped to the piece by the caller).

    Interpolated where the piece's cells cover z: a cell holds the cubic through the exact
    density at u = 0, 1/3, 2/3 and 1 of its height (``density="interpolated"``; see
    :func:`skydyn.core.cells.density_cells` for its error bound); else the exact formula.
    """
    first = qi[L.QI_FIRST_CELL]
    if first >= 0 and q[L.Q_CELLS_START] <= z <= q[L.Q_CELLS_END]:
        s = (z - q[L.Q_CELLS_START]) * q[L.Q_CELLS_INVERSE_WIDTH]
        k = int(s)
        if k >= qi[L.QI_CELLS]:
            k = qi[L.QI_CELLS] - 1
        u = s - k
        c = np.uint64(first + k)  # unsigned: no wraparound of a negative index to compute
        # Estrin's scheme: two multiply-adds side by side, then one (two operations shorter than
        # Horner's chain of three dependent multiply-adds).
        return (cells[c, 0] + u * cells[c, 1]) + (u * u) * (cells[c, 2] + u * cells[c, 3])
    return density(q, qi, rows, z)
