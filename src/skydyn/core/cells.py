"""The interpolated density (``density="interpolated"``): cubic cells fitted to an atmosphere.

Each smooth piece of the model (between its breakpoints) is cut into equal cells at most
:data:`CELL_HEIGHT` tall, in each of which the density is the cubic through the model's density at
four equally spaced heights; the error is measured in every cell and the cells halved until it is
below :data:`CELL_TOLERANCE` (see :func:`density_cells`). The core evaluates a cell with four
multiplies and three adds (Estrin's scheme) instead of the ``exp`` and ``log`` of a layer's power
law. This module needs numpy only.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import layout as L

__all__ = ["CELL_HEIGHT", "CELL_TOLERANCE", "cached_cells", "density_cells"]

#: Tallest cell of the interpolated density [m], and the relative error it is refined to.
CELL_HEIGHT = 100.0
CELL_TOLERANCE = 1e-10

# A cell's cubic in u in [0, 1] through the values y at u = 0, 1/3, 2/3, 1 has the coefficients
# (of 1, u, u^2, u^3) sum_i y_i _CUBIC[i]: the rows are the Lagrange basis polynomials, exactly.
_NODES = np.array([0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])
_CUBIC = np.array(
    [
        [1.0, -5.5, 9.0, -4.5],
        [0.0, 9.0, -22.5, 13.5],
        [0.0, -4.5, 18.0, -13.5],
        [0.0, 1.0, -4.5, 4.5],
    ]
)
# Where the interpolation error, proportional to u (u - 1/3) (u - 2/3) (u - 1), is largest:
# u = 1/2 -+ sqrt(5)/6; and its local maximum at the midpoint.
_CHECKS = np.array([0.5 - np.sqrt(5.0) / 6.0, 0.5, 0.5 + np.sqrt(5.0) / 6.0])


def density_cells(air: Any, low: float, high: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The interpolated density of ``air`` between ``low`` and ``high`` [m]: (pieces, cells).

    Each smooth piece of the model (between its breakpoints) is cut into equal cells at most
    :data:`CELL_HEIGHT` tall; in each, the density is the cubic through the model's density at
    four equally spaced heights. By Lagrange's remainder the cubic's error is
    ``f4(xi) h^4 u (u - 1/3) (u - 2/3) (u - 1) / 24`` (``f4`` the fourth derivative), largest at
    u = 1/2 -+ sqrt(5)/6; the error there is measured against the model, and a piece's cells are
    halved until it is below :data:`CELL_TOLERANCE` relative in every cell. Air density varies on
    scale heights of 6 km and more, so 100 m cells give errors near 1e-12. Rows of ``pieces``
    follow :mod:`skydyn.engine.layout` (``P_*``); a piece outside [low, high] has no cells, and the
    kernel uses the exact formula there.
    """
    low = max(low, air.min_altitude)
    high = min(high, air.max_altitude)
    edges = [air.min_altitude, *air.breakpoints, air.max_altitude]
    pieces = np.zeros((len(edges) - 1, L.N_P))
    pieces[:, L.P_FIRST_CELL] = -1.0
    cells: list[NDArray[np.float64]] = []
    count = 0
    for k in range(len(edges) - 1):
        start, end = max(edges[k], low), min(edges[k + 1], high)
        if not end > start:
            continue
        n = max(1, math.ceil((end - start) / CELL_HEIGHT))
        # The piece's own formula up to its top, as the kernel's one-sided density clamps to it (a
        # model may jump at a breakpoint, as NASA Glenn's fits do).
        top = np.nextafter(end, -np.inf) if end < air.max_altitude else end
        for _ in range(12):
            width = (end - start) / n
            bottoms = start + width * np.arange(n)
            values = air.density(np.minimum(bottoms[:, None] + width * _NODES, top))
            # Elementwise rather than a matrix product: no BLAS threads left spinning on the cores.
            coefficients = values[:, 0:1] * _CUBIC[0]
            for i in range(1, 4):
                coefficients = coefficients + values[:, i : i + 1] * _CUBIC[i]
            checks = np.minimum(bottoms[:, None] + width * _CHECKS, top)
            # As the core evaluates it (Estrin's scheme).
            fitted = (coefficients[:, :1] + _CHECKS * coefficients[:, 1:2]) + (_CHECKS * _CHECKS) * (
                coefficients[:, 2:3] + _CHECKS * coefficients[:, 3:4]
            )
            error = float(np.max(np.abs(fitted / air.density(checks) - 1.0)))
            if error <= CELL_TOLERANCE:
                break
            n *= 2
        else:  # pragma: no cover - no smooth atmosphere needs 4096 times finer cells
            raise ArithmeticError(f"the density of {air!r} cannot be interpolated to {CELL_TOLERANCE:g}")
        pieces[k] = (start, end, n / (end - start), count, n)
        cells.append(coefficients)
        count += n
    return pieces, np.concatenate(cells) if cells else np.zeros((0, 4))


#: Density cells built before, by atmosphere and temperature offset: a batch of similar jumps, or
#: one jump simulated again, reuses them.
_CELLS: OrderedDict[Any, tuple[NDArray[np.float64], NDArray[np.float64]]] = OrderedDict()
_CELLS_LOCK = threading.Lock()
_CELLS_KEPT = 64


def cached_cells(key: Any, offset: float, air: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The cells of ``air`` (pool entry ``key``, temperature offset ``offset`` [K]) over its whole
    range: a jump's interpolated density then does not depend on the other jumps of its batch (a
    span of the batch's altitudes would move the cells' edges with them)."""
    entry = (key, offset)
    with _CELLS_LOCK:
        found = _CELLS.get(entry)
        if found is not None:
            _CELLS.move_to_end(entry)
            return found[0].copy(), found[1]
    pieces, cells = density_cells(air, air.min_altitude, air.max_altitude)
    with _CELLS_LOCK:
        _CELLS[entry] = (pieces, cells)
        while len(_CELLS) > _CELLS_KEPT:
            _CELLS.popitem(last=False)
    return pieces.copy(), cells
