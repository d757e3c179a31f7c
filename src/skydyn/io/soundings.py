"""Measured atmospheres (weather-balloon soundings) as CSV files: read and written.

The format::

    # Example sounding (lines starting with # are comments)
    altitude [m],pressure [Pa],temperature [K]
    1100,88600,290.2
    1500,84500,287.9
    ...

The header names the columns ``altitude``, ``pressure`` and either
``temperature`` or ``density``, in any order and case, each optionally
followed by its unit in brackets. Only SI units are accepted: ``[m]``,
``[Pa]``, ``[K]``, ``[kg/m^3]`` (or ``[kg/m3]``). Other columns (humidity,
wind, ...) are ignored by :func:`read_sounding`; blank lines and lines starting with ``#`` are
skipped.

A sounding may also give the wind: the columns ``wind_speed`` and ``wind_direction`` (the
direction it blows *from*, degrees true), read by :func:`read_sounding_wind`. Their units may be
any pint reads (``[kt]``, ``[m/s]``; ``[deg]`` for the direction; none is SI). A level whose
wind cells are both blank has no wind measured and is skipped::

    altitude [m],pressure [Pa],temperature [K],wind_speed [kt],wind_direction [deg]
    1100,88600,290.2,8,240
    1500,84500,287.9,,
    2000,79500,284.6,15,255
"""

from __future__ import annotations

import csv
from pathlib import Path

from ..checks import ParameterError
from ..models.atmosphere import TabulatedAtmosphere
from ..models.atmosphere.soundings import COLUMN_UNITS
from ..models.wind import WindProfile, wind_report
from .csv_table import HEADER_CELL, data_lines, read_csv_table
from .files import atomic_write
from .wind_table import wind_from_columns

__all__ = ["read_sounding", "read_sounding_wind", "write_sounding"]

_TABLE_UNITS = {
    "altitude": ("m",),
    "pressure": ("pa",),
    "temperature": ("k",),
    "density": ("kg/m^3", "kg/m3", "kg m^-3", "kg/m**3"),
}


def read_sounding(path: str | Path) -> TabulatedAtmosphere:
    """Read a measured profile from a CSV file (the format above).

    Raises
    ------
    skydyn.checks.ParameterError
        For a missing or duplicated column, a non-SI unit, a cell that is not a number, or any
        table :class:`~skydyn.models.atmosphere.TabulatedAtmosphere` rejects; the message names the
        file and, where it applies, the line.
    OSError
        If the file cannot be read.
    """
    source = Path(path)
    lines = data_lines(source)
    if not lines:
        raise ParameterError(f"{source}: atmosphere table file has no header row")
    header_number, header_line = lines[0]
    header = next(csv.reader([header_line]))
    positions: dict[str, int] = {}
    for position, cell in enumerate(header):
        match = HEADER_CELL.match(cell)
        if match is None:
            continue
        field, unit = match.group(1).lower(), match.group(2)
        if field not in _TABLE_UNITS:
            continue
        if field in positions:
            raise ParameterError(f"{source}, line {header_number}: column {field!r} appears twice")
        if unit is not None and unit.lower() not in _TABLE_UNITS[field]:
            raise ParameterError(
                f"{source}, line {header_number}: column {cell.strip()!r} is not in SI units; "
                f"give {field} in [{COLUMN_UNITS[field]}]"
            )
        positions[field] = position
    for field in ("altitude", "pressure"):
        if field not in positions:
            raise ParameterError(
                f"{source}, line {header_number}: no {field!r} column "
                f"(need altitude, pressure and temperature or density)"
            )
    if ("temperature" in positions) == ("density" in positions):
        got = "both" if "temperature" in positions else "neither"
        raise ParameterError(
            f"{source}, line {header_number}: need exactly one of the columns 'temperature' "
            f"and 'density', got {got}"
        )
    values: dict[str, list[float]] = {field: [] for field in positions}
    data = lines[1:]
    rows = csv.reader(line for _, line in data)
    for (number, _), row in zip(data, rows, strict=True):
        for field, position in positions.items():
            cell = row[position].strip() if position < len(row) else ""
            try:
                values[field].append(float(cell))
            except ValueError:
                raise ParameterError(f"{source}, line {number}: {field} = {cell!r} is not a number") from None
    try:
        return TabulatedAtmosphere(**values)
    except ParameterError as error:
        raise ParameterError(f"{source}: {error}") from None


def read_sounding_wind(path: str | Path) -> WindProfile | None:
    """Read the wind columns of a sounding CSV file (the format above).

    Parameters
    ----------
    path : str or pathlib.Path
        The sounding; its ``altitude`` column (MSL) gives the levels.

    Returns
    -------
    skydyn.models.wind.WindProfile or None
        The wind at the levels that give one, its source the file's name; None if the file has
        no wind columns, or leaves them blank on every row.

    Raises
    ------
    skydyn.checks.ParameterError
        One line naming the file and the line: one wind column without the other, a unit of
        the wrong dimension, a cell that is not a number, a speed without a direction (or the
        reverse), a speed or direction out of range, altitudes that do not rise.
    OSError
        If the file cannot be read.
    """
    table = read_csv_table(path, ("altitude", "wind_speed", "wind_direction"), "atmosphere table")
    given = [name for name in ("wind_speed", "wind_direction") if name in table.columns]
    if not given:
        return None
    if len(given) == 1:
        other = "wind_direction" if given[0] == "wind_speed" else "wind_speed"
        raise ParameterError(
            f"{table.where()}: a {given[0]!r} column needs a {other!r} column; give both, or neither"
        )
    if "altitude" not in table.columns:
        raise ParameterError(f"{table.where()}: no 'altitude' column for the wind's levels")
    return wind_from_columns(table, "altitude", "wind_speed", "wind_direction", blank=True)


def write_sounding(
    atmosphere: TabulatedAtmosphere, path: str | Path, wind: WindProfile | None = None
) -> Path:
    """Write a profile as CSV in the format :func:`read_sounding` reads, with full precision.

    Parameters
    ----------
    atmosphere : skydyn.models.atmosphere.TabulatedAtmosphere
        The profile.
    path : str or pathlib.Path
        The file to write, atomically.
    wind : skydyn.models.wind.WindProfile, optional
        A wind to write beside it, as the columns ``wind_speed [m/s]`` and ``wind_direction
        [deg]``: the wind's speed and direction at each of the profile's altitudes
        (interpolated between the wind's levels and held constant beyond them).

    Returns
    -------
    pathlib.Path
        The written file.
    """
    columns = atmosphere.columns()
    third = atmosphere.given
    header = f"altitude [m],pressure [Pa],{third} [{COLUMN_UNITS[third]}]"
    altitudes = columns["altitude"].tolist()
    rows = [
        f"{z!r},{p!r},{q!r}"
        for z, p, q in zip(altitudes, columns["pressure"].tolist(), columns[third].tolist(), strict=True)
    ]
    if wind is not None:
        header += ",wind_speed [m/s],wind_direction [deg]"
        reports = [_wind_at(wind, z) for z in altitudes]
        rows = [
            f"{row},{speed!r},{direction!r}" for row, (speed, direction) in zip(rows, reports, strict=True)
        ]
    return atomic_write(path, "\n".join([header, *rows]) + "\n")


def _wind_at(wind: WindProfile, altitude: float) -> tuple[float, float]:
    """The wind's (speed [m/s], direction [deg]) at ``altitude`` [m]: a level's own where it has one."""
    if altitude in wind.altitudes:
        k = wind.altitudes.index(altitude)
        return wind_report(wind.east[k], wind.north[k])
    return wind.report(altitude)
