"""A wind as typed on the command line or in a scenario file: ``15kt@270``, ``8 m/s @ 240``, ``calm``.

The form is ``SPEED@DIRECTION``: the speed with its unit (any unit pint reads for a speed:
``kt``, ``m/s``, ``mph``, ``km/h``; see :mod:`skydyn.io.units`), then ``@``, then the direction
the wind blows *from* in degrees true (clockwise from north, 0–360): a bare number of degrees, or
an angle with its unit (``270°``, ``270 deg``, ``4.712 rad``), then ``T`` or ``true`` if wanted.
``calm``, ``0`` or a zero speed is no wind at all.

A bare speed (no unit) is in m/s, or in knots with ``units="imperial"``. Knots rather than the
mph skydyn reads other imperial speeds in, because winds are forecast and reported in knots:
the NWS winds-aloft forecasts (FB/FD products, NWS Directive NWSI 10-812), METARs, and the
surface winds a drop zone reads out.

>>> parse_wind("10 m/s @ 270").at(3000.0)[0]
10.0
>>> parse_wind("calm").is_calm
True
"""

from __future__ import annotations

import math
import re

from ..checks import ParameterError, shown_float
from ..models.wind import CALM, MAX_WIND_SPEED, WindProfile
from .unit_text import shown
from .units import parse_quantity

__all__ = ["KNOT", "parse_wind"]

#: The international knot [m/s]: one nautical mile (exactly 1852 m, International Hydrographic
#: Conference, 1929) per hour.
KNOT = 1852.0 / 3600.0

_FORM = (
    "give SPEED@DIRECTION such as 15kt@270 or '8 m/s @ 240' (the direction the wind blows from, "
    "0-360 deg true), or calm"
)
# "true" after the direction, or "T" after its number or degrees (alone, T is a tesla to pint).
_TRUE = re.compile(r"(?:\s*true|(?:(?<=[\d\s°])|(?<=deg)|(?<=degree)|(?<=degrees))t)\s*$", re.I)
_CALM_WORDS = frozenset({"calm", "none", "0", "0.0"})


def parse_wind(text: str | float, units: str = "si", field: str = "--wind") -> WindProfile:
    """Read a constant wind from text such as ``15kt@270``.

    Parameters
    ----------
    text : str or float
        ``SPEED@DIRECTION`` (see the module docstring), ``calm`` or ``0``. A number is accepted
        when it is zero (a scenario file's ``wind = 0``).
    units : str
        ``"si"``: a bare speed is in m/s; ``"imperial"``: in knots [kt].
    field : str
        The option or key the text came from, for messages.

    Returns
    -------
    skydyn.models.wind.WindProfile
        The same wind at every height (:meth:`WindProfile.constant`), or
        :data:`skydyn.models.wind.CALM`.

    Raises
    ------
    skydyn.checks.ParameterError
        One line naming ``field``, the text and the expected form: no ``@``, a speed that is not a
        speed or outside [0, 150] m/s, a direction that is not an angle in [0, 360] deg.

    Examples
    --------
    >>> wind = parse_wind("15kt@270")
    >>> round(wind.at(1000.0)[0], 6)  # from the west: toward the east
    7.716667
    >>> round(parse_wind("15@270", units="imperial").report(0.0)[0] / KNOT, 9)
    15.0
    """
    if units not in ("si", "imperial"):
        raise ParameterError(f"units = {shown(units)} is not a unit system; give si or imperial")
    if isinstance(text, bool) or not isinstance(text, str | int | float):
        raise ParameterError(f"{field} = {shown(text)} is not a wind; {_FORM}")
    if not isinstance(text, str):
        if text == 0:
            return CALM
        raise ParameterError(f"{field} = {shown(text)} has a speed but no direction; {_FORM}")
    stripped = text.strip()
    if stripped.lower() in _CALM_WORDS:
        return CALM
    if stripped.count("@") != 1:
        what = "has more than one '@'" if "@" in stripped else "has no '@' between speed and direction"
        if "@" not in stripped and _is_zero_speed(stripped):
            return CALM
        raise ParameterError(f"{field} = {shown(text)} {what}; {_FORM}")
    speed_text, direction_text = (part.strip() for part in stripped.split("@"))
    speed = _speed(field, text, speed_text, units)
    direction = _direction(field, text, direction_text)
    if not 0.0 <= direction <= 360.0:
        raise ParameterError(
            f"{field} = {shown(text)}: the direction {shown_float(direction)} deg is outside the valid "
            f"range [0, 360] deg true; {_FORM}"
        )
    if speed == 0.0:
        return CALM
    return WindProfile.constant(speed, direction)


def _direction(field: str, text: str, direction_text: str) -> float:
    """The direction part of a wind [deg]: degrees when bare, else an angle in its unit."""
    angle_text = _TRUE.sub("", direction_text).strip()
    try:
        direction = parse_quantity("direction", angle_text, "angle")
    except ParameterError as error:
        reason = str(error).removeprefix(f"direction = {shown(angle_text)} ").split("; give", 1)[0]
        if reason.startswith("is not a quantity"):
            reason = "is not a number of degrees" + reason.removeprefix("is not a quantity")
        raise ParameterError(
            f"{field} = {shown(text)}: the direction {shown(direction_text)} {reason}; {_FORM}"
        ) from None
    if math.isnan(direction):
        raise ParameterError(
            f"{field} = {shown(text)}: the direction {shown(direction_text)} is not a number of "
            f"degrees; {_FORM}"
        )
    return direction


def _speed(field: str, text: str, speed_text: str, units: str) -> float:
    """The speed part of a wind [m/s], checked to be within [0, MAX_WIND_SPEED]."""
    try:
        speed = float(speed_text) * (KNOT if units == "imperial" else 1.0)
    except ValueError:
        try:
            speed = parse_quantity("speed", speed_text, "speed")
        except ParameterError as error:
            reason = str(error).removeprefix(f"speed = {shown(speed_text)} ")
            reason = reason.split("; give", 1)[0]
            raise ParameterError(
                f"{field} = {shown(text)}: the speed {shown(speed_text)} {reason}; {_FORM}"
            ) from None
    if not math.isfinite(speed) or not 0.0 <= speed <= MAX_WIND_SPEED:
        raise ParameterError(
            f"{field} = {shown(text)}: the speed {shown_float(speed)} m/s is outside the valid range "
            f"[0, {shown_float(MAX_WIND_SPEED)}] m/s; {_FORM}"
        )
    return speed


def _is_zero_speed(text: str) -> bool:
    """Whether ``text`` is a speed of zero with a unit (``0 kt``): a calm needs no direction."""
    try:
        return parse_quantity("speed", text, "speed") == 0.0
    except ParameterError:
        return False
