"""What interleaving jumps could gain: a model of the core's RK4 step, written alone, three ways.

The model is the paper's freefall (quadratic drag, NASA Glenn's density from the core's own cubic
cells over 0-6 000 m, ``skydyn.core.cells.density_cells``, as ``density="interpolated"``
evaluates it), 2 000 jumps from random exits (3 000-6 000 m) to
the ground with RK4 at dt 0.05 s, compiled with numba, the best of five repeats:

- arrays: the stage states and derivatives in arrays, as the core keeps the full state's (and
  kept the vertical state's until 2026-12-24);
- registers: the same arithmetic on local variables, as the core's vertical stages are now;
- lanes of 2, 4, 8 and 16 jumps stepped together, each RK4 stage computed for every lane before
  the next stage, so that the processor overlaps the jumps' chains of dependent operations.

One step is a chain (each stage needs the one before), so a single jump is bound by the
latencies along it; lanes turn that into independent work. This is a model of the step, not the
core: no events, trackers, canopies or checks. ``python benchmarks/lanes.py``.
"""

from __future__ import annotations

import time

import numpy as np
from numba import njit

from skydyn import NasaGlenn
from skydyn.core import layout as L
from skydyn.core.cells import density_cells

MASS, DRAG_AREA, G, DT = 80.0, 0.7, 9.81, 0.05
HALF_OVER_MASS = 0.5 / MASS
_PIECES, CELL_TABLE = density_cells(NasaGlenn(), 0.0, 6000.0)
_PIECE = _PIECES[_PIECES[:, L.P_FIRST_CELL] >= 0.0][0]  # 0-6 000 m lie in one smooth piece
START, INVERSE_WIDTH, CELLS = _PIECE[L.P_START], _PIECE[L.P_INVERSE_WIDTH], int(_PIECE[L.P_CELLS])


@njit(inline="always")
def acceleration(cells, h, v):
    s = (h - START) * INVERSE_WIDTH
    k = min(max(int(s), 0), CELLS - 1)
    u = s - k
    rho = (cells[k, 0] + u * cells[k, 1]) + (u * u) * (cells[k, 2] + u * cells[k, 3])
    return G - rho * (DRAG_AREA * HALF_OVER_MASS * v * abs(v))


@njit(nogil=True, error_model="numpy")
def in_arrays(cells, exit_altitude, k, stage):
    y = np.array([exit_altitude, 0.0])
    k[0, 0], k[0, 1] = 0.0, acceleration(cells, y[0], 0.0)
    steps = 0
    while y[0] > 0.0:
        for s in range(1, 5):
            a = 0.5 * DT if s <= 2 else DT
            for i in range(2):
                if s <= 3:
                    stage[i] = y[i] + a * k[s - 1, i]
                else:
                    stage[i] = y[i] + DT / 6.0 * (k[0, i] + 2.0 * k[1, i] + 2.0 * k[2, i] + k[3, i])
            k[s, 0], k[s, 1] = -stage[1], acceleration(cells, stage[0], stage[1])
        for i in range(2):
            y[i] = stage[i]
            k[0, i] = k[4, i]
        steps += 1
    return steps


@njit(nogil=True, error_model="numpy")
def in_registers(cells, exit_altitude):
    h, v, steps = exit_altitude, 0.0, 0
    a1 = acceleration(cells, h, v)
    while h > 0.0:
        v2, h2 = v + 0.5 * DT * a1, h - 0.5 * DT * v
        a2 = acceleration(cells, h2, v2)
        v3, h3 = v + 0.5 * DT * a2, h - 0.5 * DT * v2
        a3 = acceleration(cells, h3, v3)
        v4, h4 = v + DT * a3, h - DT * v3
        a4 = acceleration(cells, h4, v4)
        h += DT / 6.0 * (-v - 2.0 * v2 - 2.0 * v3 - v4)
        v += DT / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
        a1 = acceleration(cells, h, v)
        steps += 1
    return steps


@njit(nogil=True, error_model="numpy")
def in_lanes(cells, exits, lanes):
    y, stage, k = np.empty((lanes, 2)), np.empty((lanes, 2)), np.empty((5, lanes, 2))
    running = np.zeros(lanes, np.bool_)
    taken = steps = 0
    for lane in range(lanes):
        y[lane, 0], y[lane, 1] = exits[taken], 0.0
        k[0, lane, 0], k[0, lane, 1] = 0.0, acceleration(cells, exits[taken], 0.0)
        running[lane] = True
        taken += 1
    left = lanes
    while left > 0:
        for s in range(1, 5):
            a = 0.5 * DT if s <= 2 else DT
            for lane in range(lanes):
                for i in range(2):
                    if s <= 3:
                        stage[lane, i] = y[lane, i] + a * k[s - 1, lane, i]
                    else:
                        total = k[0, lane, i] + 2.0 * k[1, lane, i] + 2.0 * k[2, lane, i] + k[3, lane, i]
                        stage[lane, i] = y[lane, i] + DT / 6.0 * total
                k[s, lane, 0] = -stage[lane, 1]
                k[s, lane, 1] = acceleration(cells, stage[lane, 0], stage[lane, 1])
        for lane in range(lanes):
            if not running[lane]:
                continue
            for i in range(2):
                y[lane, i] = stage[lane, i]
                k[0, lane, i] = k[4, lane, i]
            steps += 1
            if y[lane, 0] <= 0.0:  # landed: take the next jump, or fall idle
                if taken < exits.shape[0]:
                    y[lane, 0], y[lane, 1] = exits[taken], 0.0
                    k[0, lane, 0], k[0, lane, 1] = 0.0, acceleration(cells, exits[taken], 0.0)
                    taken += 1
                else:
                    running[lane] = False
                    left -= 1
    return steps


def rate(function, repeat: int = 5) -> float:
    """RK4 steps a second [M/s], the best of ``repeat`` runs after a warm-up."""
    function()
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        steps = function()
        best = min(best, time.perf_counter() - start)
    return steps / best / 1e6


def main() -> None:
    cells = CELL_TABLE
    exits = np.random.default_rng(1).uniform(3000.0, 6000.0, 2000)
    k, stage = np.empty((5, 2)), np.empty(2)
    one = rate(lambda: sum(in_arrays(cells, h, k, stage) for h in exits))
    print(f"  one jump at a time, stages in arrays     {one:6.1f} M steps/s")
    fast = rate(lambda: sum(in_registers(cells, h) for h in exits))
    print(f"  one jump at a time, stages in registers  {fast:6.1f} M steps/s  {fast / one:.2f}x")
    for lanes in (2, 4, 8, 16):
        got = rate(lambda lanes=lanes: in_lanes(cells, exits, lanes))
        print(f"  {lanes:2d} lanes stepped together               {got:6.1f} M steps/s  {got / one:.2f}x")


if __name__ == "__main__":
    main()
