"""The dimensions quantities are read in, and the units each is printed in, by unit system."""

from __future__ import annotations

from types import MappingProxyType
from typing import NamedTuple

__all__ = ["DIMENSIONS", "DISPLAY_UNITS", "UNIT_SYSTEMS", "Dimension", "DisplayUnit"]


class Dimension(NamedTuple):
    """A kind of quantity, with its SI unit and the words used for it in messages."""

    si_unit: str
    """The SI unit values are returned in, as a pint expression."""
    si_label: str
    """The SI unit as printed."""
    noun: str
    """The quantity with its article, as in "not a mass"."""
    spellings: str
    """The units suggested when a value cannot be read, as in "give kg or lb"."""


#: The dimensions :func:`parse_quantity` reads, by name.
DIMENSIONS: MappingProxyType[str, Dimension] = MappingProxyType(
    {
        "length": Dimension("meter", "m", "a length", "m or ft"),
        "mass": Dimension("kilogram", "kg", "a mass", "kg or lb"),
        "area": Dimension("meter ** 2", "m^2", "an area", "m^2 or ft^2"),
        "speed": Dimension("meter / second", "m/s", "a speed", "m/s, km/h, mph or kt"),
        "time": Dimension("second", "s", "a time", "s or min"),
        "temperature": Dimension("kelvin", "K", "a temperature", "K, degC or degF"),
        "temperature_difference": Dimension("kelvin", "K", "a temperature difference", "K, degC or degF"),
        "density": Dimension("kilogram / meter ** 3", "kg/m^3", "a density", "kg/m^3 or lb/ft^3"),
        "pressure": Dimension("pascal", "Pa", "a pressure", "Pa, hPa, inHg or psi"),
        "wing_loading": Dimension("kilogram / meter ** 2", "kg/m^2", "a wing loading", "lb/ft^2 or kg/m^2"),
        "dimensionless": Dimension("dimensionless", "", "a plain number", "a plain number or a percentage"),
        "frequency": Dimension("1 / second", "1/s", "a frequency", "1/s or Hz"),
        "acceleration": Dimension("meter / second ** 2", "m/s^2", "an acceleration", "m/s^2 or ft/s^2"),
        # Angles are degrees throughout skydyn, so a turn rate is in degrees per second. pint counts
        # the radian as dimensionless, so an angle is told from a plain number by its unit's radians
        # (unit_text.angle_power): "30 deg" is 30 deg, not the 0.52 it is as a plain number.
        "angle": Dimension("degree", "deg", "an angle", "deg or rad"),
        "angular_rate": Dimension("degree / second", "deg/s", "a turn rate", "deg/s, rad/s or rpm"),
    }
)


class DisplayUnit(NamedTuple):
    """The unit a dimension is printed in, in one unit system."""

    label: str
    """The unit as printed, in plain text ("ft^2", "lb/ft^2")."""
    unit: str
    """The same unit as a pint expression."""
    decimals: int
    """Digits after the decimal point that :func:`format_quantity` prints by default."""


# Wing loading is printed in lb/ft^2 in both systems, because that is the number jumpers
# know their canopies by; accelerations are printed in multiples of standard gravity.
_SHARED = {
    "time": DisplayUnit("s", "second", 2),
    "wing_loading": DisplayUnit("lb/ft^2", "pound / foot ** 2", 2),
    "dimensionless": DisplayUnit("", "dimensionless", 3),
    "frequency": DisplayUnit("1/s", "1 / second", 3),
    "acceleration": DisplayUnit("g", "standard_gravity", 2),
    "angle": DisplayUnit("deg", "degree", 1),
    "angular_rate": DisplayUnit("deg/s", "degree / second", 1),
}

#: The units values are printed in, by unit system and dimension.
DISPLAY_UNITS: MappingProxyType[str, MappingProxyType[str, DisplayUnit]] = MappingProxyType(
    {
        "si": MappingProxyType(
            {
                "length": DisplayUnit("m", "meter", 1),
                "mass": DisplayUnit("kg", "kilogram", 1),
                "area": DisplayUnit("m^2", "meter ** 2", 2),
                "speed": DisplayUnit("m/s", "meter / second", 1),
                "temperature": DisplayUnit("K", "kelvin", 2),
                "temperature_difference": DisplayUnit("K", "kelvin", 2),
                "density": DisplayUnit("kg/m^3", "kilogram / meter ** 3", 4),
                "pressure": DisplayUnit("hPa", "hectopascal", 2),
                **_SHARED,
            }
        ),
        "imperial": MappingProxyType(
            {
                "length": DisplayUnit("ft", "foot", 0),
                "mass": DisplayUnit("lb", "pound", 1),
                "area": DisplayUnit("ft^2", "foot ** 2", 1),
                "speed": DisplayUnit("mph", "mile / hour", 1),
                "temperature": DisplayUnit("degF", "degree_Fahrenheit", 1),
                "temperature_difference": DisplayUnit("degF", "delta_degree_Fahrenheit", 1),
                "density": DisplayUnit("lb/ft^3", "pound / foot ** 3", 5),
                "pressure": DisplayUnit("inHg", "inch_Hg", 2),
                **_SHARED,
            }
        ),
    }
)

#: The unit systems values can be printed in.
UNIT_SYSTEMS: tuple[str, ...] = tuple(DISPLAY_UNITS)
