"""Polar tables: a gliding wing's drag coefficient against its lift coefficient, as a CSV file.

The format::

    # A sport main's polar, measured (lines starting with # are comments)
    cl,cd
    0.3,0.094
    0.6,0.122
    0.9,0.180
    1.2,0.266

The header names the columns ``cl`` and ``cd`` (or ``lift_coefficient`` and
``drag_coefficient``), in any order and case; other columns are ignored, and so are blank lines.
Both are coefficients on the wing's area, without a unit; C_L must rise from row to row. Between
the rows C_D is interpolated by :class:`skydyn.models.polar.TabulatedPolar` (monotone cubic,
PCHIP); outside them the table does not reach, and a trim C_L there is refused.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..checks import ParameterError
from ..models.polar import TabulatedPolar
from .csv_table import CsvTable, read_csv_table

__all__ = ["read_polar_table"]

#: The column names read, each with the other spelling of the same column.
_NAMES = {"cl": "lift_coefficient", "cd": "drag_coefficient"}


def _column(table: CsvTable, short: str) -> str:
    long = _NAMES[short]
    if short in table.columns and long in table.columns:
        raise ParameterError(f"{table.where()}: give either a {short!r} or a {long!r} column, not both")
    name = short if short in table.columns else long
    if name not in table.columns:
        raise ParameterError(
            f"{table.where()}: no {short!r} column; a polar table has the columns cl and cd "
            "(the lift and drag coefficients on the wing's area), e.g. 'cl,cd'"
        )
    column = table.columns[name]
    if column.unit is not None and column.unit.strip() not in ("", "-", "1"):
        raise ParameterError(
            f"{table.where()}: column {column.cell.strip()!r}: a coefficient has no unit; write {name}"
        )
    return name


def read_polar_table(path: str | Path) -> TabulatedPolar:
    """Read a polar table from a CSV file (the format above).

    Returns
    -------
    skydyn.models.polar.TabulatedPolar
        The points, its source the file's name.

    Raises
    ------
    skydyn.checks.ParameterError
        One line naming the file and, where it applies, the line: a missing or repeated column, a
        unit on a coefficient, a cell that is not a number, a C_L that does not rise, a C_D that is
        not positive, or fewer than two rows.
    OSError
        If the file cannot be read.
    """
    table = read_csv_table(path, tuple(_NAMES) + tuple(_NAMES.values()), "polar table")
    lift_name, drag_name = _column(table, "cl"), _column(table, "cd")
    lift, drag = table.values(lift_name), table.values(drag_name)
    for (line, _), cl, cd in zip(table.rows, lift, drag, strict=True):
        for name, value in ((lift_name, cl), (drag_name, cd)):
            if value is None or not math.isfinite(value):
                raise ParameterError(f"{table.where(line)}: {name} = {value} is not a finite number")
    if len(table.rows) < 2:
        raise ParameterError(
            f"{table.where()}: the polar table has {len(table.rows)} row(s); give at least 2 points"
        )
    try:
        return TabulatedPolar(tuple(lift), tuple(drag), source=Path(path).name)  # type: ignore[arg-type]
    except ParameterError as error:  # the point's row in the file
        message = str(error)
        for k, (line, _) in enumerate(table.rows):
            if f"[{k}]" in message:
                raise ParameterError(f"{table.where(line)}: {message}") from None
        raise
