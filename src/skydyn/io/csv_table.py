"""CSV tables with the units in the header: the reading shared by soundings and wind tables.

A table is a header row of column names, each optionally followed by its unit in brackets
(``altitude [ft], speed [kt], direction [deg]``), then one row of numbers per level. Blank lines
and lines starting with ``#`` are skipped, and a UTF-8 byte-order mark is ignored. Column names
are matched in any case; columns with names nobody asked for are ignored.

Units are read by :func:`skydyn.io.units.parse_quantity` (pint), so a column may be in any unit
of its dimension; directions are angles, which pint's dimensions do not separate from plain
numbers, so a direction column is in degrees (``[deg]``, ``[°]``, ``[degrees]``, ``[deg true]``).
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass
from pathlib import Path

from ..checks import ParameterError
from .unit_text import shown
from .units import parse_quantity

__all__ = ["DEGREE_UNITS", "HEADER_CELL", "Column", "CsvTable", "data_lines", "read_csv_table"]

#: A header cell: a column name, then optionally its unit in brackets.
HEADER_CELL = re.compile(r"^\s*([A-Za-z_]+)\s*(?:\[\s*([^\]]*?)\s*\])?\s*$")

#: The spellings of a direction's unit, in lower case: degrees clockwise from true north.
DEGREE_UNITS = frozenset({"deg", "degree", "degrees", "°", "deg true", "degrees true", "° true", "degt"})


def data_lines(source: Path) -> list[tuple[int, str]]:
    """(line number, text) of the lines of ``source`` that are neither blank nor ``#`` comments."""
    with source.open(newline="", encoding="utf-8-sig") as stream:
        return [
            (number, line)
            for number, line in enumerate(stream, start=1)
            if line.strip() and not line.lstrip().startswith("#")
        ]


@dataclass(frozen=True)
class Column:
    """One named column of a :class:`CsvTable`.

    Parameters
    ----------
    name : str
        The column's name, in lower case.
    unit : str or None
        The unit written in brackets after the name, or None.
    position : int
        The column's index in each row.
    cell : str
        The header cell as written, for messages.
    """

    name: str
    unit: str | None
    position: int
    cell: str


@dataclass(frozen=True)
class CsvTable:
    """A table read by :func:`read_csv_table`.

    Parameters
    ----------
    source : pathlib.Path
        The file it was read from.
    header_line : int
        The header's line number in the file.
    columns : dict of str to Column
        The columns asked for that the header names, by name.
    rows : list of (int, list of str)
        Each data row's line number and cells.
    """

    source: Path
    header_line: int
    columns: dict[str, Column]
    rows: list[tuple[int, list[str]]]

    def where(self, line: int | None = None) -> str:
        """``"<file>, line <n>"`` for a message (the header's line by default)."""
        return f"{self.source}, line {self.header_line if line is None else line}"

    def scale(self, name: str, dimension: str) -> float:
        """The factor from the unit of column ``name`` to the SI unit of ``dimension``.

        A column with no unit is in SI (factor 1). The dimension must not have an offset
        (temperatures on the Celsius scale are not read this way).

        Raises
        ------
        skydyn.checks.ParameterError
            For a unit pint does not know or of another dimension, naming the header cell.
        """
        column = self.columns[name]
        if column.unit is None:
            return 1.0
        text = f"1 {column.unit}"
        try:
            return parse_quantity(column.cell.strip(), text, dimension)
        except ParameterError as error:
            reason = str(error).split(f"{shown(text)} ", 1)[-1].removeprefix("is not a quantity: ")
            reason = re.sub(r" \(a bare number is [^)]*\)$", "", reason)
            if reason.startswith("has "):
                reason = f"[{column.unit}] {reason}"
            raise ParameterError(f"{self.where()}: column {column.cell.strip()!r}: {reason}") from None

    def check_degrees(self, name: str) -> None:
        """Raise a one-line ParameterError unless column ``name`` is in degrees (or has no unit)."""
        column = self.columns[name]
        if column.unit is not None and column.unit.lower() not in DEGREE_UNITS:
            raise ParameterError(
                f"{self.where()}: column {column.cell.strip()!r}: a direction is given in degrees "
                "true, clockwise from north; write [deg]"
            )

    def values(self, name: str, scale: float = 1.0, *, blank: bool = False) -> list[float | None]:
        """The numbers of column ``name``, times ``scale``; None for a blank cell if ``blank``.

        Raises
        ------
        skydyn.checks.ParameterError
            For a cell that is not a number, naming the line, the column and the cell.
        """
        position = self.columns[name].position
        numbers: list[float | None] = []
        for line, row in self.rows:
            cell = row[position].strip() if position < len(row) else ""
            if blank and not cell:
                numbers.append(None)
                continue
            try:
                numbers.append(float(cell) * scale)
            except ValueError:
                raise ParameterError(f"{self.where(line)}: {name} = {cell!r} is not a number") from None
        return numbers


def read_csv_table(path: str | Path, names: tuple[str, ...], what: str = "table") -> CsvTable:
    """Read the header and rows of a CSV table, keeping the columns ``names``.

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV file.
    names : tuple of str
        The column names wanted, in lower case; the others are ignored.
    what : str
        What the file is, for the message about a missing header ("wind table").

    Raises
    ------
    skydyn.checks.ParameterError
        For a file with no header row, or a column named twice.
    OSError
        If the file cannot be read.
    """
    source = Path(path)
    lines = data_lines(source)
    if not lines:
        raise ParameterError(f"{source}: {what} file has no header row")
    header_line, header_text = lines[0]
    columns: dict[str, Column] = {}
    for position, cell in enumerate(next(csv.reader([header_text]))):
        match = HEADER_CELL.match(cell)
        if match is None or match.group(1).lower() not in names:
            continue
        name = match.group(1).lower()
        if name in columns:
            raise ParameterError(f"{source}, line {header_line}: column {name!r} appears twice")
        columns[name] = Column(name, match.group(2), position, cell)
    data = lines[1:]
    rows = list(zip((number for number, _ in data), csv.reader(text for _, text in data), strict=True))
    return CsvTable(source, header_line, columns, rows)
