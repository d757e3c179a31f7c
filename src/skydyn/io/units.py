"""Units at the edges: read quantities as people type them, print them in the units they read.

The physics of skydyn works in SI floats only. This module is the one place where
feet, pounds, miles per hour and square feet are turned into metres, kilograms,
metres per second and square metres, and back again for printing:

>>> from skydyn.io.units import format_quantity, parse_quantity
>>> parse_quantity("exit_altitude", "13500 ft", "length")
4114.8
>>> parse_quantity("canopy_area", "190 sq ft", "area")
17.6515776
>>> parse_quantity("mass", "86.2", "mass")  # a bare number is SI
86.2
>>> format_quantity(4114.8, "length", "imperial")
'13500 ft'
>>> format_quantity(53.6448, "speed", "imperial")
'120.0 mph'

Quantities are named by *dimension* (``"length"``, ``"mass"``, ``"speed"``, ...;
see :data:`DIMENSIONS`), and each dimension has one SI unit in which values are
returned. Text is read as a number followed by a unit; the unit is any unit
expression pint knows (``ft``, ``feet``, ``km/h``, ``lb/ft^2``, ``inHg``, ...),
with the spellings people type accepted as well: ``sq ft`` and ``sqft`` for
``ft**2``, ``ft²`` and ``ft^2`` for powers, ``°C`` and ``deg F`` for temperatures,
``kts`` and ``lbs`` for plurals. A unit name that is not defined is tried once
more in lower case, so ``FT`` and ``LBS`` read as ``ft`` and ``lbs``.

The conversion factors are exact. The international yard and pound agreement of
1959 defines the yard as exactly 0.9144 m and the avoirdupois pound as exactly
0.45359237 kg, so the foot is exactly 0.3048 m, the square foot exactly
0.09290304 m², the statute mile exactly 1609.344 m and the mile per hour exactly
0.44704 m/s; the international nautical mile is exactly 1852 m (International
Hydrographic Conference, 1929) and standard gravity exactly 9.80665 m/s²
(3rd CGPM, 1901). The unit registry is built in rational arithmetic, so every
factor is the float nearest to its exact value, and ``13500 ft`` is the same
float as ``13500 * 0.3048``.

pint is imported, and its registry built, on the first call that needs it
(about 0.3 s); importing this module costs next to nothing. Conversions are
cached per unit text, so reading or printing many values costs a dictionary
look-up each.
"""

from __future__ import annotations

import contextlib
import math
import re
import threading
from fractions import Fraction
from functools import cache, lru_cache
from numbers import Rational, Real
from typing import TYPE_CHECKING, Any, NamedTuple

from ..checks import ParameterError
from .dimensions import DIMENSIONS, DISPLAY_UNITS, UNIT_SYSTEMS, Dimension, DisplayUnit
from .unit_text import UnreadableUnit, angle_power, dimension_words, read_unit, restate_message, shown

if TYPE_CHECKING:
    import pint

__all__ = [
    "DIMENSIONS",
    "DISPLAY_UNITS",
    "UNIT_SYSTEMS",
    "Dimension",
    "DisplayUnit",
    "convert_si",
    "format_quantity",
    "parse_quantity",
    "restate_message",
    "unit_label",
]

# Spellings pint does not know, or knows as something no jumper means ("kmph" would be
# kilo-mile per hour, "mb" a millibarn). Plurals ("lbs", "kts") pint reads itself.
_EXTRA_DEFINITIONS = (
    "@alias kilometer_per_hour = kmh = kmph",
    "@alias square_foot = sqft",
    "foot_per_minute = foot / minute = fpm",
    "mb = millibar",
    "@alias pound = lbm",
)

_registry_instance: pint.UnitRegistry | None = None
_registry_lock = threading.Lock()


def _registry() -> pint.UnitRegistry:
    """Return the unit registry, building it on first use.

    The registry parses its definitions into fractions, so conversion factors are
    exact rationals until they are rounded once to a float. It is private to this
    module: pint cannot print quantities whose factors are fractions.
    """
    global _registry_instance
    if _registry_instance is None:
        with _registry_lock:
            if _registry_instance is None:
                import pint

                registry: pint.UnitRegistry = pint.UnitRegistry(non_int_type=Fraction)
                for definition in _EXTRA_DEFINITIONS:
                    registry.define(definition)
                _registry_instance = registry
    return _registry_instance


def _dimension(dimension: str) -> Dimension:
    try:
        return DIMENSIONS[dimension]
    except (KeyError, TypeError):
        raise ValueError(f"unknown dimension {dimension!r}; known: {', '.join(DIMENSIONS)}") from None


def _display_unit(dimension: str, system: str) -> DisplayUnit:
    _dimension(dimension)
    if not isinstance(system, str) or system not in DISPLAY_UNITS:
        raise ParameterError(
            f"units = {shown(system)} is not a unit system; give {' or '.join(UNIT_SYSTEMS)}"
        )
    return DISPLAY_UNITS[system][dimension]


def _hint(info: Dimension) -> str:
    if not info.si_label:
        return f"give {info.spellings}"
    return f"give {info.spellings} (a bare number is {info.si_label})"


# ---------------------------------------------------------------------------------------
# Reading text

_NUMBER = re.compile(
    r"\s*[+-]?(?:(?:\d(?:_?\d)*(?:\.(?:\d(?:_?\d)*)?)?|\.\d(?:_?\d)*)(?:[eE][+-]?\d+)?"
    r"|(?i:nan|inf(?:inity)?)(?![^\W\d]))"
)


class _Linear(NamedTuple):
    """A conversion ``to = value * scale + offset`` between two units."""

    scale: float
    """The scale, rounded to a float."""
    exact_scale: Fraction
    """The scale, exact."""
    offset: Fraction
    """The offset, exact; zero for all units but temperatures on the Celsius and Fahrenheit scales."""

    @classmethod
    def between(cls, registry: pint.UnitRegistry, source: Any, target: Any) -> _Linear:
        zero = Fraction(registry.Quantity(Fraction(0), source).to(target).magnitude)
        one = Fraction(registry.Quantity(Fraction(1), source).to(target).magnitude)
        return cls(float(one - zero), one - zero, zero)

    def forward(self, value: Any) -> Any:
        """``value * scale + offset``, rounded once for a finite float with an offset."""
        if not self.offset:
            return value * self.scale
        if isinstance(value, (float, Rational)) and math.isfinite(value):
            with contextlib.suppress(OverflowError):  # beyond the largest float: inf below
                return float(Fraction(value) * self.exact_scale + self.offset)
        return value * self.scale + float(self.offset)

    def backward(self, value: Any) -> Any:
        """``(value - offset) / scale``, the inverse of :meth:`forward`."""
        if not self.offset:
            return value / self.scale
        if isinstance(value, (float, Rational)) and math.isfinite(value):
            with contextlib.suppress(OverflowError):
                return float((Fraction(value) - self.offset) / self.exact_scale)
        return (value - float(self.offset)) / self.scale


@lru_cache(maxsize=1024)
def _conversion(unit_text: str, dimension: str) -> _Linear | str:
    """The conversion from the unit to the dimension's SI unit, or the end of a message.

    A string result is what follows
    ``"<field> = <value> "`` in the message of a :class:`ParameterError`.
    """
    info = DIMENSIONS[dimension]
    if unit_text.startswith(",") and unit_text[1:2].isdigit():
        return (
            "is not a quantity: it has a comma in the number (write 13500, not 13,500, and 4.5, not 4,5); "
            + _hint(info)
        )
    registry = _registry()
    try:
        units = read_unit(registry, unit_text, dimension)
    except UnreadableUnit as unreadable:
        return f"is not a quantity: {unreadable.args[0]}; {_hint(info)}"
    target = registry.Unit(info.si_unit)
    angle = angle_power(registry, target)
    if units.dimensionality != target.dimensionality or angle_power(registry, units) != angle:
        words = dimension_words(registry, units)
        said = "is a plain number" if angle and words == "no dimension" else f"has {words}"  # "30 %"
        return f"{said}, not {info.noun}; {_hint(info)}"
    try:
        return _Linear.between(registry, units, target)
    except Exception:  # pint refuses offset units in some products, such as degC**2/degC
        return f"is not a quantity: cannot convert {shown(unit_text)} to {info.si_label}; {_hint(info)}"


def parse_quantity(field: str, text: str | float | int, dimension: str) -> float:
    """Read a quantity as typed and return its value in the SI unit of its dimension.

    Parameters
    ----------
    field : str
        The name the user knows the parameter by, for messages.
    text : str, float or int
        A number with a unit, such as ``"13500 ft"``, ``"190sqft"``, ``"120 mph"``
        or ``"15 °C"``; or a bare number (a float, an int, or text such as
        ``"4114.8"`` or ``"1e3"``), which is taken to be in SI units already.
    dimension : str
        One of :data:`DIMENSIONS`: ``"length"`` [m], ``"mass"`` [kg], ``"area"``
        [m²], ``"speed"`` [m/s], ``"time"`` [s], ``"temperature"`` [K],
        ``"temperature_difference"`` [K], ``"density"`` [kg/m³], ``"pressure"``
        [Pa], ``"wing_loading"`` [kg/m², mass per area], ``"dimensionless"`` [-],
        ``"frequency"`` [1/s], ``"acceleration"`` [m/s²], ``"angle"`` [deg] or ``"angular_rate"``
        [deg/s]. An angle is read in its unit (``30 deg``, ``0.5 rad``, ``30°``) and a bare one in
        degrees; a plain number's unit may not be an angle's.

    Returns
    -------
    float
        The value in the SI unit of ``dimension``. For ``"temperature"``, degC and
        degF are points on their scales (``15 degC`` is 288.15 K); for
        ``"temperature_difference"`` they are intervals (``18 degF`` is 10 K).
        Ranges are not checked: ``"nan"`` reads as NaN, and checking the value is
        left to :func:`skydyn.checks.check_range`.

    Raises
    ------
    ParameterError
        If the text is not a number with a unit, names a unit that does not exist,
        or names a unit of another dimension. The message is one line naming the
        field, the value and the units to give.
    ValueError
        If ``dimension`` is not one of :data:`DIMENSIONS`.

    Examples
    --------
    >>> parse_quantity("mass", "190 lbs", "mass")
    86.1825503
    >>> parse_quantity("temperature_offset", "18 degF", "temperature_difference")
    10.0
    >>> parse_quantity("mass", "5m", "mass")
    Traceback (most recent call last):
    ...
    skydyn.checks.ParameterError: mass = '5m' has the dimension of a length, not a mass; \
give kg or lb (a bare number is kg)
    """
    info = _dimension(dimension)
    if isinstance(text, Real) and not isinstance(text, bool):
        return float(text)
    if not isinstance(text, str):
        raise ParameterError(
            f"{field} = {shown(text)} is not a quantity: it is neither a number nor text; " + _hint(info)
        )
    try:
        return float(text)
    except ValueError:
        pass
    stripped = text.strip().replace("−", "-")
    if not stripped:
        raise ParameterError(f"{field} = {shown(text)} is not a quantity: it is empty; {_hint(info)}")
    number = _NUMBER.match(stripped)
    if number is None:
        raise ParameterError(
            f"{field} = {shown(text)} is not a quantity: it does not start with a number; {_hint(info)}"
        )
    value = float(number.group())
    unit_text = stripped[number.end() :].strip()
    if not unit_text:
        return value
    conversion = _conversion(unit_text, dimension)
    if isinstance(conversion, str):
        raise ParameterError(f"{field} = {shown(text)} {conversion}")
    return float(conversion.forward(value))


# ---------------------------------------------------------------------------------------
# Printing values


@cache
def _display_conversion(dimension: str, system: str) -> _Linear:
    """The conversion from the display unit to SI.

    Printing runs it backwards, dividing by the exact factor rather than multiplying
    by its rounded inverse, so that 4114.8 m prints as exactly 13500 ft.
    """
    if DISPLAY_UNITS[system][dimension].unit == DIMENSIONS[dimension].si_unit:
        # Printing in the SI unit itself: no registry (and no pint import) needed.
        return _Linear(1.0, Fraction(1), Fraction(0))
    registry = _registry()
    source = registry.Unit(DISPLAY_UNITS[system][dimension].unit)
    return _Linear.between(registry, source, registry.Unit(DIMENSIONS[dimension].si_unit))


def convert_si(value: Any, dimension: str, system: str) -> Any:
    """Convert a value from SI to the unit it is printed in.

    Parameters
    ----------
    value : float or numpy.ndarray
        The value in the SI unit of ``dimension`` (see :data:`DIMENSIONS`).
    dimension : str
        The dimension of the value, one of :data:`DIMENSIONS`.
    system : str
        ``"si"`` or ``"imperial"`` (see :data:`DISPLAY_UNITS`).

    Returns
    -------
    float or numpy.ndarray
        The value in the display unit, :func:`unit_label` of the same arguments.

    Raises
    ------
    ParameterError
        If ``system`` is not a unit system.
    ValueError
        If ``dimension`` is not one of :data:`DIMENSIONS`.

    Examples
    --------
    >>> convert_si(4114.8, "length", "imperial")
    13500.0
    >>> round(convert_si(288.15, "temperature", "imperial"), 9)
    59.0
    """
    _display_unit(dimension, system)
    return _display_conversion(dimension, system).backward(value)


def unit_label(dimension: str, system: str) -> str:
    """Return the plain-text label of the unit a dimension is printed in.

    Parameters
    ----------
    dimension : str
        One of :data:`DIMENSIONS`.
    system : str
        ``"si"`` or ``"imperial"``.

    Returns
    -------
    str
        The label, such as ``"ft"``, ``"mph"``, ``"ft^2"``, ``"lb/ft^2"`` or
        ``"m/s"``; empty for ``"dimensionless"``.

    Examples
    --------
    >>> unit_label("speed", "imperial"), unit_label("speed", "si")
    ('mph', 'm/s')
    """
    return _display_unit(dimension, system).label


def format_quantity(value: float, dimension: str, system: str, digits: int | None = None) -> str:
    """Format an SI value in the unit it is printed in, with its unit label.

    Parameters
    ----------
    value : float
        The value in the SI unit of ``dimension``.
    dimension : str
        One of :data:`DIMENSIONS`.
    system : str
        ``"si"`` or ``"imperial"``.
    digits : int, optional
        Digits after the decimal point; by default the display unit's
        :attr:`DisplayUnit.decimals` (0 for ft, 1 for mph, 2 for lb/ft^2, ...).

    Returns
    -------
    str
        The number and the label, such as ``"13500 ft"`` or ``"120.0 mph"``; the
        number alone for ``"dimensionless"``.

    Examples
    --------
    >>> format_quantity(17.6515776, "area", "imperial", digits=0)
    '190 ft^2'
    >>> format_quantity(9.80665 * 3.5, "acceleration", "si")
    '3.50 g'
    """
    display = _display_unit(dimension, system)
    decimals = display.decimals if digits is None else digits
    if decimals < 0:
        raise ValueError(f"digits = {digits} must be 0 or more")
    number = f"{float(convert_si(value, dimension, system)):.{decimals}f}"
    if number.startswith("-") and not math.isnan(float(number)) and float(number) == 0.0:
        number = number[1:]  # no "-0 ft"
    return f"{number} {display.label}" if display.label else number
