"""The groups of a winds aloft bulletin's station rows: where each level's is, and what it says.

The coding rules are those listed in :mod:`skydyn.io.winds_aloft` (WINDS-ALOFT.md's sources:
Wikipedia's "Winds aloft", the FAA Pilot's Handbook text (Figure 12-13) quoted by
flightlearnings.com, the U.S. Navy manuals P-304 and P-1246; NWS Directive NWSI 10-812).
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

from ..checks import ParameterError
from ..constants import FOOT
from .unit_text import shown
from .wind_text import KNOT

__all__ = [
    "NEGATIVE_ABOVE_FT",
    "PRESSURE_ALTITUDE_FROM_FT",
    "WindsAloftLevel",
    "decode_group",
    "ft_columns",
    "row_groups",
]

#: The lowest level forecast as a pressure altitude [ft]; the levels below are true altitudes MSL.
PRESSURE_ALTITUDE_FROM_FT = 18000
#: Where temperatures are negative and coded without a sign when the header does not say [ft].
NEGATIVE_ABOVE_FT = 24000

_GROUP = re.compile(r"^(\d\d)(\d\d)(?:([+-]\d\d)|(\d\d))?$")


@dataclass(frozen=True)
class WindsAloftLevel:
    """One decoded group: the forecast wind (and temperature) at one level.

    Parameters
    ----------
    altitude_ft : int
        The level [ft]: MSL true altitude through 12 000 ft, pressure altitude from 18 000 ft.
    direction : float or None
        The direction the wind blows from [deg true, 0 to 360]; None when light and variable.
    speed_kt : float
        The speed [kt]; 0 for light and variable (``9900``).
    temperature : float or None
        The temperature [°C], None where none is forecast.
    group : str
        The group as coded.
    speed_or_more : bool
        True for a speed coded as 199 kt, which means 199 kt or more.
    """

    altitude_ft: int
    direction: float | None
    speed_kt: float
    temperature: float | None
    group: str
    speed_or_more: bool = False

    @property
    def altitude(self) -> float:
        """The level [m]: ``altitude_ft`` times the foot (0.3048 m), taken as MSL."""
        return self.altitude_ft * FOOT

    @property
    def speed(self) -> float:
        """The speed [m/s] (1 kt = 1852/3600 m/s)."""
        return self.speed_kt * KNOT

    @property
    def light_and_variable(self) -> bool:
        """True for a light and variable wind (``99`` direction), read as calm."""
        return self.direction is None

    @property
    def pressure_altitude(self) -> bool:
        """True for the levels forecast as pressure altitudes (18 000 ft and up)."""
        return self.altitude_ft >= PRESSURE_ALTITUDE_FROM_FT


def ft_columns(line: str, where: str) -> list[tuple[int, int]]:
    """(level [ft], column where its groups end) for each level of an ``FT`` line."""
    columns = [(int(m.group()), m.end()) for m in re.finditer(r"\d{4,5}", line)]
    for (low, _), (high, _) in itertools.pairwise(columns):
        if high <= low:
            raise ParameterError(f"{where}: the FT line's levels must increase, got {low} then {high} ft")
    return columns


def row_groups(line: str, columns: list[tuple[int, int]], where: str) -> list[tuple[int, str | None]]:
    """Each level's group in a station's row (None where blank): by column, else right-aligned.

    Groups are blank only at low levels (near or below the station), so a row read by column
    that leaves a level blank above one it gives is not aligned (re-spaced text), and is read
    right-aligned instead.
    """
    tokens = [(m.group(), m.start(), m.end()) for m in re.finditer(r"\S+", line[3:])]
    tokens = [(token, start + 3, end + 3) for token, start, end in tokens]
    groups: dict[int, str] = {}
    aligned = True
    for token, start, end in tokens:
        for k, (level, stop) in enumerate(columns):
            begin = columns[k - 1][1] if k else 3
            last = k == len(columns) - 1
            if start >= begin and (end <= stop or last) and level not in groups:
                groups[level] = token
                break
        else:
            aligned = False
    given = [level in groups for level, _ in columns]
    if aligned and (not any(given) or all(given[given.index(True) :])):
        return [(level, groups.get(level)) for level, _ in columns]
    if len(tokens) > len(columns):
        raise ParameterError(
            f"{where}: {len(tokens)} groups for the {len(columns)} levels of the FT line: "
            f"{shown(line.strip())}"
        )
    padded: list[str | None] = [None] * (len(columns) - len(tokens)) + [t for t, _, _ in tokens]
    return [(level, group) for (level, _), group in zip(columns, padded, strict=True)]


def decode_group(group: str, altitude_ft: int, negative_above: int, where: str) -> WindsAloftLevel:
    """Decode one group (``DDff``, ``DDff±TT`` or ``DDffTT``) forecast at ``altitude_ft`` [ft].

    ``negative_above`` [ft] is the header's ``TEMPS NEG ABV``: above it a six-digit group's
    temperature is negative. ``where`` starts the message of a group that does not decode.
    """
    match = _GROUP.match(group)
    expected = (
        "DDff or DDff+TT (direction in tens of degrees, speed in kt, temperature in degC), or DDffTT "
        f"above {negative_above} ft"
    )
    if match is None:
        raise ParameterError(f"{where}, {altitude_ft} ft: group {shown(group)} is not {expected}")
    code, speed_code, signed, unsigned = match.groups()
    if unsigned is not None and altitude_ft <= negative_above:
        raise ParameterError(
            f"{where}, {altitude_ft} ft: group {shown(group)} has a temperature without a sign, which is "
            f"only coded above {negative_above} ft (TEMPS NEG ABV {negative_above})"
        )
    temperature = float(signed) if signed is not None else -float(unsigned) if unsigned is not None else None
    dd, ff = int(code), int(speed_code)
    if dd == 99:
        return WindsAloftLevel(altitude_ft, None, float(ff), temperature, group)
    if 51 <= dd <= 86:  # 100 kt or more: 50 added to the direction, 100 taken from the speed
        return WindsAloftLevel(altitude_ft, (dd - 50) * 10.0, ff + 100.0, temperature, group, ff == 99)
    if dd <= 36:
        return WindsAloftLevel(altitude_ft, dd * 10.0, float(ff), temperature, group)
    raise ParameterError(
        f"{where}, {altitude_ft} ft: group {shown(group)} has the direction code {code}, which is not "
        "00-36 (tens of degrees), 51-86 (100 kt and more) or 99 (light and variable)"
    )
