"""The header of a winds aloft bulletin: which product, based on which data, valid when.

The lines, as in the NWS FB products (see :mod:`skydyn.io.winds_aloft` for the sources)::

    FBAK31 KWNO 061352                    WMO heading: product, office, issue (day, hour, minute)
    FD1AK1                                the product's own id (FD1: the 6-hour forecast)
    DATA BASED ON 061200Z                 the radiosonde run it is based on (00 or 12 Z)
    VALID 061800Z   FOR USE 1400-2100Z. TEMPS NEG ABV 24000

Times carry a day of the month but no month or year; :meth:`BulletinHeader.times` resolves them
given the month and year of issue, each to the date with that day nearest the issue (a product
issued on the 31st may be valid on the 1st), and the ``FOR USE`` window to the hours around the
valid time.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import NamedTuple

from ..checks import ParameterError

__all__ = ["BulletinHeader", "BulletinTimes", "DayTime", "header_field"]

_WMO = re.compile(r"^\(?(?:Extracted from\s+)?(F[BD][A-Z]{2}\d{1,2})\s+([A-Z]{4})\s+(\d{6})\b.*$", re.I)
_PRODUCT = re.compile(r"^\s*(FD\d[A-Z0-9]{1,5})\s*$")
_BASED_ON = re.compile(r"^\s*DATA\s+BASED\s+ON\s+(\d{6})Z", re.I)
_VALID = re.compile(r"\bVALID\s+(\d{6})Z", re.I)
_FOR_USE = re.compile(r"\bFOR\s+USE\s+(\d{4})\s*-\s*(\d{4})Z", re.I)
_NEGATIVE = re.compile(r"\bTEMPS\s+NEG\s+ABV\s+(\d{4,5})\b", re.I)


class DayTime(NamedTuple):
    """A time as a bulletin gives it: day of the month, hour and minute [UTC]."""

    day: int
    hour: int
    minute: int

    @classmethod
    def parse(cls, digits: str) -> DayTime:
        """``"061352"`` → day 6, 13:52."""
        return cls(int(digits[:2]), int(digits[2:4]), int(digits[4:6]))


class BulletinTimes(NamedTuple):
    """A bulletin's times as UTC datetimes (None for those it does not give)."""

    issued: datetime | None
    based_on: datetime | None
    valid: datetime | None
    use_from: datetime | None
    use_to: datetime | None


def header_field(line: str, fields: dict[str, object]) -> bool:
    """If ``line`` is a header line, store what it says in ``fields`` and return True."""
    stripped = line.strip()
    if stripped.isdigit() and len(stripped) <= 4:  # the communications sequence number ("000")
        return True
    if match := _WMO.match(stripped):
        fields.update(wmo_id=match.group(1).upper(), office=match.group(2).upper())
        fields["issued"] = DayTime.parse(match.group(3))
        return True
    if match := _PRODUCT.match(stripped):
        fields["product"] = match.group(1)
        return True
    found = False
    if match := _BASED_ON.match(stripped):
        fields["based_on"] = DayTime.parse(match.group(1))
        found = True
    if match := _VALID.search(stripped):
        fields["valid"] = DayTime.parse(match.group(1))
        found = True
    if match := _FOR_USE.search(stripped):
        fields["use_from"], fields["use_to"] = (
            (int(hhmm[:2]), int(hhmm[2:])) for hhmm in (match.group(1), match.group(2))
        )
        found = True
    if match := _NEGATIVE.search(stripped):
        fields["negative_above"] = int(match.group(1))
        found = True
    return found


@dataclass(frozen=True)
class BulletinHeader:
    """What a bulletin's header says (None for the lines it lacks).

    Parameters
    ----------
    wmo_id : str or None
        The WMO heading's product (``"FBAK31"``).
    office : str or None
        The issuing office (``"KWNO"``: NCEP's central operations).
    issued : DayTime or None
        When it was issued.
    product : str or None
        The product id (``"FD1AK1"``).
    based_on : DayTime or None
        The time of the data it is based on.
    valid : DayTime or None
        The time it is valid at.
    use_from, use_to : tuple of (int, int) or None
        The ``FOR USE`` window's ends (hour, minute) [UTC].
    negative_above_ft : int or None
        ``TEMPS NEG ABV``: above this level [ft] temperatures are negative and coded without sign.
    """

    wmo_id: str | None = None
    office: str | None = None
    issued: DayTime | None = None
    product: str | None = None
    based_on: DayTime | None = None
    valid: DayTime | None = None
    use_from: tuple[int, int] | None = None
    use_to: tuple[int, int] | None = None
    negative_above_ft: int | None = None

    @classmethod
    def from_fields(cls, fields: dict[str, object]) -> BulletinHeader:
        """The header from what :func:`header_field` stored."""
        names = {"negative_above": "negative_above_ft"}
        return cls(**{names.get(key, key): value for key, value in fields.items()})  # type: ignore[arg-type]

    @property
    def name(self) -> str:
        """The bulletin's name in reports: its WMO heading, else its product id."""
        if self.wmo_id is not None:
            issued = "" if self.issued is None else " {:02d}{:02d}{:02d}".format(*self.issued)
            return f"{self.wmo_id} {self.office}{issued}"
        return self.product or "winds aloft bulletin"

    def times(self, year: int, month: int) -> BulletinTimes:
        """The times as UTC datetimes, ``year`` and ``month`` being those of the issue.

        Without an issue time, the first of the based-on and valid times is taken to be in
        ``year`` and ``month``; the others are the dates with their day nearest it.

        Raises
        ------
        skydyn.checks.ParameterError
            If the header gives none of the three times, or a day the month does not have.
        """
        known = [t for t in (self.issued, self.based_on, self.valid) if t is not None]
        if not known:
            raise ParameterError(f"{self.name}: the header gives no issue, data or valid time")
        first = known[0]
        try:
            reference = datetime(year, month, first.day, first.hour, first.minute, tzinfo=UTC)
        except ValueError as error:
            raise ParameterError(f"{self.name}: day {first.day} in {year}-{month:02d}: {error}") from None

        def resolved(time: DayTime | None) -> datetime | None:
            return None if time is None else _nearest(time, reference)

        valid = resolved(self.valid)

        def window(hour_minute: tuple[int, int] | None, later: bool) -> datetime | None:
            if hour_minute is None or valid is None:
                return None
            end = valid.replace(hour=hour_minute[0] % 24, minute=hour_minute[1]) + timedelta(
                days=hour_minute[0] // 24
            )
            if later and end < valid:
                return end + timedelta(days=1)
            return end - timedelta(days=1) if not later and end > valid else end

        return BulletinTimes(
            resolved(self.issued),
            resolved(self.based_on),
            valid,
            window(self.use_from, later=False),
            window(self.use_to, later=True),
        )


def _nearest(time: DayTime, reference: datetime) -> datetime:
    """The datetime with ``time``'s day of month, hour and minute nearest ``reference``."""
    candidates = []
    for step in (-1, 0, 1):
        month_index = reference.year * 12 + reference.month - 1 + step
        try:
            candidates.append(
                datetime(
                    month_index // 12, month_index % 12 + 1, time.day, time.hour, time.minute, tzinfo=UTC
                )
            )
        except ValueError:  # the 31st of a 30-day month
            continue
    return min(candidates, key=lambda candidate: abs(candidate - reference))
