"""Winds tables: the wind against altitude as a CSV file, read and written.

The format::

    # Winds at the drop zone, 15 Z (lines starting with # are comments)
    altitude [ft],speed [kt],direction [deg]
    3000,8,250
    6000,14,265
    9000,21,270

The header names the columns ``altitude`` (above mean sea level), ``speed`` and ``direction``,
in any order and case, each optionally followed by its unit in brackets. ``height`` (above the
ground) may replace ``altitude``; the levels are then raised by the ground's altitude. Lengths
and speeds may be in any unit pint reads (``[m]``, ``[ft]``, ``[m/s]``, ``[kt]``, ``[mph]``,
``[km/h]``, see :mod:`skydyn.io.units`); a column without a unit is in SI (m, m/s). The direction
is the one the wind blows *from*, in degrees true (clockwise from north), ``[deg]``. Other
columns are ignored, and so are blank lines.

The levels must rise strictly. Between them the wind's components are interpolated linearly in
altitude and beyond them held constant (:class:`skydyn.models.wind.WindProfile`).
"""

from __future__ import annotations

import math
from pathlib import Path

from ..checks import ParameterError, check_range, shown_float
from ..constants import FOOT
from ..models.wind import MAX_WIND_SPEED, WindProfile, wind_report
from .csv_table import CsvTable, read_csv_table
from .files import atomic_write
from .wind_text import KNOT

__all__ = ["read_wind_table", "wind_from_columns", "write_wind_table"]

_EXAMPLE_HEADER = "altitude [ft],speed [kt],direction [deg]"


def read_wind_table(path: str | Path, ground_altitude: float = 0.0) -> WindProfile:
    """Read a winds table from a CSV file (the format above).

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV file.
    ground_altitude : float
        The ground's altitude above mean sea level [m]; added to the levels of a ``height``
        column, and unused for an ``altitude`` column.

    Returns
    -------
    skydyn.models.wind.WindProfile
        The profile, with altitudes MSL [m] and its source the file's name.

    Raises
    ------
    skydyn.checks.ParameterError
        One line naming the file and, where it applies, the line: a missing or repeated column,
        both ``altitude`` and ``height``, an unknown unit or one of another dimension, a cell that
        is not a number, a speed or direction out of range, altitudes that do not rise, or a table
        with no rows.
    OSError
        If the file cannot be read.
    """
    table = read_csv_table(path, ("altitude", "height", "speed", "direction"), "wind table")
    if "altitude" in table.columns and "height" in table.columns:
        raise ParameterError(
            f"{table.where()}: give either an 'altitude' column (above mean sea level) or a "
            "'height' column (above the ground), not both"
        )
    level = "height" if "height" in table.columns else "altitude"
    for name in (level, "speed", "direction"):
        if name not in table.columns:
            raise ParameterError(
                f"{table.where()}: no {name!r} column; a wind table has the columns altitude (or "
                f"height), speed and direction with units in the header, e.g. {_EXAMPLE_HEADER!r}"
            )
    if not table.rows:
        raise ParameterError(f"{table.where()}: the wind table has no rows; give one row per level")
    shift = (
        check_range("ground altitude", ground_altitude, -1000.0, 100_000.0, "m") if level == "height" else 0.0
    )
    profile = wind_from_columns(table, level, "speed", "direction", shift=shift)
    assert profile is not None  # no blank cells are accepted here
    return profile


def wind_from_columns(
    table: CsvTable,
    altitude: str,
    speed: str,
    direction: str,
    *,
    shift: float = 0.0,
    blank: bool = False,
) -> WindProfile | None:
    """The wind profile in three columns of a CSV table, checked row by row.

    Parameters
    ----------
    table : skydyn.io.csv_table.CsvTable
        The table, which has the three columns.
    altitude, speed, direction : str
        The names of the columns of the levels' heights (length), the speeds and the directions
        the wind blows from [deg true].
    shift : float
        Added to every level [m] (the ground's altitude, for heights above the ground).
    blank : bool
        Whether a row may leave both its speed and direction blank (no wind measured at that
        level); such rows are skipped.

    Returns
    -------
    skydyn.models.wind.WindProfile or None
        The profile; None when ``blank`` and no row gives a wind.
    """
    level_scale = table.scale(altitude, "length")
    speed_scale = table.scale(speed, "speed")
    table.check_degrees(direction)
    levels = table.values(altitude)
    speeds = table.values(speed, blank=blank)
    directions = table.values(direction, blank=blank)
    level_unit = table.columns[altitude].unit or "m"
    speed_unit = table.columns[speed].unit or "m/s"
    kept: tuple[list[float], list[float], list[float]] = ([], [], [])
    previous: float | None = None
    for (line, _), z, v, d in zip(table.rows, levels, speeds, directions, strict=True):
        where = table.where(line)
        assert z is not None
        if not math.isfinite(z):
            raise ParameterError(f"{where}: {altitude} = {z} {level_unit} is not a finite number")
        if previous is not None and z <= previous:
            raise ParameterError(
                f"{where}: {altitude} = {shown_float(z)} {level_unit} is not above the row before it "
                f"({shown_float(previous)} {level_unit}); give the levels in increasing {altitude}"
            )
        previous = z
        if v is None and d is None:
            continue
        if v is None or d is None:
            missing = speed if v is None else direction
            raise ParameterError(f"{where}: {missing} is blank; give both the wind's speed and direction")
        check_range(f"{where}: {speed}", v, 0.0, MAX_WIND_SPEED / speed_scale, speed_unit)
        check_range(f"{where}: {direction}", d, 0.0, 360.0, "deg")
        kept[0].append(z * level_scale + shift)
        kept[1].append(v * speed_scale)
        kept[2].append(d)
    if not kept[0]:
        return None
    try:
        return WindProfile.from_reports(*kept, source=table.source.name)
    except ParameterError as error:
        raise ParameterError(f"{table.source}: {error}") from None


def write_wind_table(profile: WindProfile, path: str | Path, units: str = "si") -> Path:
    """Write a wind profile as CSV in the format :func:`read_wind_table` reads.

    Parameters
    ----------
    profile : skydyn.models.wind.WindProfile
        The profile; each level is written as its speed and direction (the report of its east
        and north components).
    path : str or pathlib.Path
        The file to write, atomically (:func:`skydyn.io.files.atomic_write`).
    units : str
        ``"si"`` (altitude [m], speed [m/s]) or ``"imperial"`` (altitude [ft], speed [kt]: the
        units of winds-aloft forecasts). Values are written with full precision.

    Returns
    -------
    pathlib.Path
        The written file.
    """
    if units not in ("si", "imperial"):
        raise ParameterError(f"units = {units!r} is not a unit system; give si or imperial")
    length, speed = (FOOT, KNOT) if units == "imperial" else (1.0, 1.0)
    labels = ("ft", "kt") if units == "imperial" else ("m", "m/s")
    lines = [
        f"# wind profile: {profile.source}",
        f"altitude [{labels[0]}],speed [{labels[1]}],direction [deg]",
    ]
    for z, east, north in zip(profile.altitudes, profile.east, profile.north, strict=True):
        v, d = wind_report(east, north)
        lines.append(f"{z / length!r},{v / speed!r},{d!r}")
    return atomic_write(path, "\n".join(lines) + "\n")
