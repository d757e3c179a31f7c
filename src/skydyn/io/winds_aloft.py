"""NWS winds and temperatures aloft forecasts (FB, formerly FD, text products), decoded.

A bulletin lists, per station, one group per level of its ``FT`` line (3 000 to 39 000 ft)::

    FT  3000    6000    9000   12000   18000   24000  30000  34000  39000
    ADK 3222 3021-01 2919-05 3019-11 3023-23 2923-35 282350 292753 292747

The coding rules (summarised in the project's WINDS-ALOFT.md reference, from Wikipedia's
"Winds aloft", the FAA Pilot's Handbook text quoted by flightlearnings.com (Figure 12-13),
humbleaviation.com, avstop.com and the U.S. Navy manuals P-304 and P-1246; the formal
specification is NWS Directive NWSI 10-812):

- ``DDff`` and ``DDff±TT``: direction the wind blows *from* in tens of degrees true, speed in
  knots, temperature in °C (``3127`` is 310° at 27 kt).
- Above 24 000 ft (the header's ``TEMPS NEG ABV 24000``) the sign is left out and the
  temperature is negative: ``274650`` is 270° at 46 kt, −50 °C.
- ``9900`` is light and variable (calm, or under 5 kt); a direction of 99 is variable.
- 100 to 199 kt: 50 is added to the direction and 100 taken from the speed (direction codes 51
  to 86): ``731960`` is 230° at 119 kt, −60 °C; ``7799`` is 270° at 199 kt *or more*.
- A group is left blank at levels within 1 500 ft of the station's elevation (and below it),
  a temperature at levels within 2 500 ft, and the 3 000-ft level has no temperature.
- Levels through 12 000 ft are true altitudes (MSL); from 18 000 ft up they are pressure
  altitudes. The groups are right-aligned under the ``FT`` line's levels.

Here the groups are assigned to levels by their columns under the ``FT`` line, so that blank
groups are seen as missing. A row whose groups are not aligned (text re-spaced on the way) is
read with its groups right-aligned to the highest levels: only low levels are left out.

>>> text = "FT  3000    6000\\nROW      2006\\nBUF 3114 3215-17\\n"
>>> bulletin = parse_winds_aloft(text)
>>> [(lv.altitude_ft, lv.direction, lv.speed_kt, lv.temperature) for lv in bulletin.station("ROW").levels]
[(6000, 200.0, 6.0, None)]
>>> bulletin.station("BUF").levels[1].temperature
-17.0
"""

from __future__ import annotations

import difflib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

from ..checks import ParameterError
from ..models.atmosphere import US1976, Atmosphere, geometric_altitude
from ..models.wind import WindProfile
from .unit_text import shown
from .winds_aloft_groups import NEGATIVE_ABOVE_FT, WindsAloftLevel, decode_group, ft_columns, row_groups
from .winds_aloft_header import BulletinHeader, BulletinTimes, DayTime, header_field

__all__ = [
    "BulletinTimes",
    "DayTime",
    "StationForecast",
    "TemperatureOffset",
    "WindsAloftBulletin",
    "WindsAloftLevel",
    "parse_winds_aloft",
    "read_winds_aloft",
]

#: 0 °C in kelvin (the SI definition of the Celsius scale; exact).
_CELSIUS = 273.15

_FT_LINE = re.compile(r"^\s*FT((?:\s+\d{4,5})+)\s*$")
_STATION = re.compile(r"^([A-Z0-9]{3})(?=\s|$)")
_TRAILERS = frozenset({"$$", "NNNN", "&&", "="})


class TemperatureOffset(NamedTuple):
    """How much warmer than a reference atmosphere a station's forecast is.

    ``mean`` [K] is the average of ``differences`` [K], the forecast temperature minus the
    reference's at each level with a temperature, whose altitudes [m] are ``altitudes`` (the
    geometric altitude, in the reference, at which each level's temperature is compared).
    """

    mean: float
    altitudes: tuple[float, ...]
    differences: tuple[float, ...]


@dataclass(frozen=True)
class StationForecast:
    """A station's row of a bulletin, decoded.

    Parameters
    ----------
    station : str
        The station's three-character id (``"ROW"``).
    levels : tuple of WindsAloftLevel
        The levels with a group, in increasing altitude.
    missing : tuple of int
        The levels left blank [ft] (near or below the station's elevation).
    source : str
        The bulletin's name, for reports (``"FBUS31 KWNO 310158"``).
    """

    station: str
    levels: tuple[WindsAloftLevel, ...]
    missing: tuple[int, ...] = ()
    source: str = "winds aloft"

    def level(self, altitude_ft: int) -> WindsAloftLevel | None:
        """The level at ``altitude_ft`` [ft], or None if it is missing or not in the bulletin."""
        return next((lv for lv in self.levels if lv.altitude_ft == altitude_ft), None)

    def wind(self) -> WindProfile:
        """The forecast as a wind profile against altitude [m MSL].

        Light and variable levels are calm; missing levels are skipped. Each level is placed at
        its nominal altitude (ft × 0.3048 m, as MSL): exact for the true altitudes through
        12 000 ft; a pressure altitude (18 000 ft and up) is the geometric height only on a
        standard day. Below the lowest level the profile holds that level's wind.

        Raises
        ------
        skydyn.checks.ParameterError
            If the station has no level with a wind.
        """
        if not self.levels:
            raise ParameterError(f"winds aloft station {self.station}: no level has a forecast wind")
        return WindProfile.from_reports(
            [lv.altitude for lv in self.levels],
            [0.0 if lv.direction is None else lv.speed for lv in self.levels],
            [0.0 if lv.direction is None else lv.direction for lv in self.levels],
            source=f"{self.source} {self.station}",
        )

    def temperature_offset(
        self, atmosphere: Atmosphere | None = None, top: float | None = None
    ) -> TemperatureOffset:
        """The forecast temperatures' mean offset from a reference atmosphere [K].

        Parameters
        ----------
        atmosphere : skydyn.models.atmosphere.Atmosphere, optional
            The reference; by default the U.S. Standard Atmosphere 1976 (``US1976()``), which
            makes the offset the ISA deviation a layered model's ``temperature_offset`` takes.
        top : float, optional
            Use only the levels at or below this altitude [m]; by default all of them.

        Returns
        -------
        TemperatureOffset
            The mean and the per-level differences. A true-altitude level is compared at its
            altitude; a pressure-altitude level at the geometric altitude where the standard
            atmosphere has that pressure (``geometric_altitude(altitude)``: pressure altitude is
            the standard's geopotential altitude).

        Raises
        ------
        skydyn.checks.ParameterError
            If no level (at or below ``top``) has a temperature.
        """
        reference = US1976() if atmosphere is None else atmosphere
        used = [
            lv for lv in self.levels if lv.temperature is not None and (top is None or lv.altitude <= top)
        ]
        if not used:
            below = "" if top is None else f" at or below {top:g} m"
            raise ParameterError(f"winds aloft station {self.station}: no level{below} has a temperature")
        altitudes = tuple(
            float(geometric_altitude(lv.altitude)) if lv.pressure_altitude else lv.altitude for lv in used
        )
        differences = tuple(
            float(lv.temperature) + _CELSIUS - float(reference.temperature(z))  # type: ignore[arg-type]
            for lv, z in zip(used, altitudes, strict=True)
        )
        return TemperatureOffset(sum(differences) / len(differences), altitudes, differences)


@dataclass(frozen=True)
class WindsAloftBulletin:
    """A decoded winds and temperatures aloft bulletin.

    Parameters
    ----------
    header : BulletinHeader
        The product's identification and times (those it gives).
    levels : tuple of int
        The levels of its ``FT`` lines [ft], in increasing order.
    forecasts : dict of str to StationForecast
        The stations' forecasts by id, in the bulletin's order.
    """

    header: BulletinHeader
    levels: tuple[int, ...]
    forecasts: dict[str, StationForecast] = field(default_factory=dict)

    @property
    def stations(self) -> tuple[str, ...]:
        """The stations' ids, in the bulletin's order."""
        return tuple(self.forecasts)

    def times(self, year: int, month: int) -> BulletinTimes:
        """The bulletin's times as UTC datetimes; ``year`` and ``month`` are those of its issue."""
        return self.header.times(year, month)

    def station(self, station: str) -> StationForecast:
        """The forecast of ``station`` (``"ROW"``; any case; ``"KROW"``/``"PANC"`` also find it).

        Raises
        ------
        skydyn.checks.ParameterError
            If the bulletin has no such station; the message names the closest ids.
        """
        wanted = station.strip().upper() if isinstance(station, str) else ""
        if wanted in self.forecasts:
            return self.forecasts[wanted]
        if len(wanted) == 4 and wanted[1:] in self.forecasts:  # an ICAO id: K (CONUS), P (AK, HI)
            return self.forecasts[wanted[1:]]
        close = difflib.get_close_matches(wanted, self.stations, n=5, cutoff=0.5)
        hint = f"closest: {', '.join(close)}" if close else f"it has {', '.join(self.stations[:8])}"
        more = "" if close or len(self.stations) <= 8 else ", ..."
        raise ParameterError(
            f"winds aloft station = {shown(station)} is not in the bulletin {self.header.name} "
            f"({len(self.stations)} stations); {hint}{more}"
        )


def read_winds_aloft(path: str | Path) -> WindsAloftBulletin:
    """Read and decode a bulletin from a text file (see :func:`parse_winds_aloft`).

    Raises
    ------
    skydyn.checks.ParameterError
        As :func:`parse_winds_aloft`, the message starting with the file's name.
    OSError
        If the file cannot be read.
    """
    source = Path(path)
    return parse_winds_aloft(source.read_text(encoding="utf-8-sig", errors="replace"), source=str(source))


def parse_winds_aloft(text: str, source: str = "winds aloft bulletin") -> WindsAloftBulletin:
    """Decode the text of an FB/FD winds and temperatures aloft bulletin.

    Parameters
    ----------
    text : str
        The product text: header lines (the WMO heading ``FBUS31 KWNO 310158``, the product id
        ``FD1US1``, ``DATA BASED ON``, ``VALID ... FOR USE ...``, ``TEMPS NEG ABV 24000``), then
        one or more ``FT`` lines, each followed by the station rows it heads. Only the ``FT``
        line is required. An api.weather.gov product in JSON (an object with ``productText``, or
        a list of them: the first is read) is read for its text.
    source : str
        What the text is, for messages (a file name).

    Returns
    -------
    WindsAloftBulletin

    Raises
    ------
    skydyn.checks.ParameterError
        One line: text with no ``FT`` line (not a bulletin), a line that is neither, a group
        that does not decode (its line, station and level named), a station given twice.
    """
    text = _product_text(text, source)
    header: dict[str, object] = {}
    columns: list[tuple[int, int]] | None = None
    all_levels: set[int] = set()
    rows: dict[str, list[WindsAloftLevel]] = {}
    missing: dict[str, list[int]] = {}
    for number, raw in enumerate(text.expandtabs().splitlines(), start=1):
        line = raw.rstrip()
        where = f"{source}, line {number}"
        ft_line = _FT_LINE.match(line)
        if ft_line:
            columns = ft_columns(line, where)
            all_levels.update(level for level, _ in columns)
        elif not line.strip() or line.strip() in _TRAILERS or header_field(line, header):
            continue
        elif columns is None:
            continue  # text before the first FT line that is not a header: a title, a banner
        elif (station := _STATION.match(line)) is None:
            raise ParameterError(
                f"{where}: {shown(line.strip())} is neither a station's row nor a header line"
            )
        else:
            limit = header.get("negative_above")
            negative_above = limit if isinstance(limit, int) else NEGATIVE_ABOVE_FT
            _add_row(rows, missing, station.group(1), row_groups(line, columns, where), negative_above, where)
    if columns is None:
        raise ParameterError(
            f"{source} is not a winds aloft bulletin (an NWS FB/FD product): it has no 'FT' line of "
            "levels, such as 'FT  3000    6000    9000 ...'"
        )
    info = BulletinHeader.from_fields(header)
    forecasts = {
        ids: StationForecast(
            ids,
            tuple(sorted(levels, key=lambda lv: lv.altitude_ft)),
            tuple(sorted(missing.get(ids, []))),
            info.name,
        )
        for ids, levels in rows.items()
    }
    return WindsAloftBulletin(info, tuple(sorted(all_levels)), forecasts)


def _add_row(
    rows: dict[str, list[WindsAloftLevel]],
    missing: dict[str, list[int]],
    station: str,
    groups: list[tuple[int, str | None]],
    negative_above: int,
    where: str,
) -> None:
    """Decode a station's groups into ``rows`` (and its blank levels into ``missing``)."""
    levels = rows.setdefault(station, [])
    blank = missing.setdefault(station, [])
    for level, group in groups:
        if level in blank or any(lv.altitude_ft == level for lv in levels):
            raise ParameterError(f"{where}: station {station} is given twice at {level} ft")
        if group is None:
            blank.append(level)
        else:
            levels.append(decode_group(group, level, negative_above, f"{where}: station {station}"))


def _product_text(text: str, source: str) -> str:
    """The bulletin in ``text``: itself, or the ``productText`` of an api.weather.gov JSON product."""
    if not text.lstrip().startswith(("{", "[")):
        return text
    try:
        product = json.loads(text)
    except ValueError:
        return text  # not JSON after all: the FT-line check says what it is
    if isinstance(product, list) and product:
        product = product[0]
    if isinstance(product, dict) and isinstance(product.get("productText"), str):
        return str(product["productText"])
    raise ParameterError(f"{source} is JSON without a 'productText': not a winds aloft product")
