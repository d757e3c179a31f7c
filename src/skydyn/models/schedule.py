"""A body that changes position: the jumper's freefall drag area as a schedule in time or height.

A speed skydiver exits belly-to-earth, dives head-down and flattens out before deploying; a
record jumper's drag changes through the fall. ``DragSchedule`` gives the drag area at times
after exit or heights above the ground; between its rows the drag area changes linearly (a
smooth change of position) or is held from each row (``transition="step"``), and beyond the
first and last rows it is constant. The compiled core steps to every row
(:mod:`skydyn.core.schedule`).

>>> s = DragSchedule("time", ((0.0, 0.5), (10.0, 0.15)))
>>> s.drag_area(5.0)
0.325
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

from ..checks import ParameterError, check_range

__all__ = ["DragSchedule"]

_ORDER = {"time": "increasing times", "height": "decreasing heights", "speed": "increasing speeds"}


@dataclass(frozen=True)
class DragSchedule:
    """The jumper's drag area [m^2] against time after exit [s] or height above ground [m].

    Parameters
    ----------
    by : {"time", "height", "speed"}
        What the rows are given in: seconds after exit (increasing), metres above the ground
        (decreasing: the order the fall meets them), or the downward speed [m/s] (increasing; a
        position taken at a speed, met either way as the jumper speeds up or slows down).
    rows : sequence of (float, float)
        (time [s], height [m] or speed [m/s], drag area C_D A [m^2]), at least one row.
    transition : {"linear", "step"}
        Linear between rows, or each row's drag area held until the next. Default linear.
    """

    by: str
    rows: tuple[tuple[float, float], ...]
    transition: str = "linear"

    def __post_init__(self) -> None:
        if self.by not in ("time", "height", "speed"):
            raise ParameterError(f"drag schedule by = {self.by!r} is not 'time', 'height' or 'speed'")
        if self.transition not in ("linear", "step"):
            raise ParameterError(f"drag schedule transition = {self.transition!r} is not 'linear' or 'step'")
        rows = tuple((float(x), float(area)) for x, area in _pairs(self.rows))
        if not rows:
            raise ParameterError("drag schedule has no rows; give (time or height, drag area) pairs")
        unit = {"time": "s", "height": "m", "speed": "m/s"}[self.by]
        for k, (x, area) in enumerate(rows):
            check_range(f"drag schedule {self.by}[{k}]", x, 0.0, 1e5, unit)
            check_range(f"drag schedule drag area[{k}]", area, 0.0, 50.0, "m^2", low_open=True)
            if k and not (x < rows[k - 1][0] if self.by == "height" else x > rows[k - 1][0]):
                order = {
                    "time": "increasing times",
                    "height": "decreasing heights",
                    "speed": "increasing speeds",
                }[self.by]
                raise ParameterError(
                    f"drag schedule {self.by}[{k}] = {x:g} {unit} is out of order; give {order}"
                )
        object.__setattr__(self, "rows", rows)

    def drag_area(self, at: float) -> float:
        """The drag area [m^2] at ``at`` (a time [s] or a height [m], as the schedule is given)."""
        rows = self.rows
        sign = -1.0 if self.by == "height" else 1.0
        if sign * at <= sign * rows[0][0]:
            return rows[0][1]
        for (x0, a0), (x1, a1) in itertools.pairwise(rows):
            if sign * at < sign * x1:
                return a0 if self.transition == "step" else a0 + (a1 - a0) * (at - x0) / (x1 - x0)
        return rows[-1][1]


def _pairs(rows: Sequence[Sequence[float]]) -> list[tuple[float, ...]]:
    try:
        pairs: list[tuple[float, ...]] = [tuple(row) for row in rows]
    except TypeError:
        raise ParameterError("drag schedule rows must be (time or height, drag area) pairs") from None
    if any(len(pair) != 2 for pair in pairs):
        raise ParameterError("drag schedule rows must be (time or height, drag area) pairs")
    return pairs
