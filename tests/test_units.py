"""Reading quantities as people type them and printing them in the units they read.

The exact factors checked here are those of the international yard and pound
agreement of 1959 (1 yd = 0.9144 m, 1 lb = 0.45359237 kg, so 1 ft = 0.3048 m and
1 ft² = 0.09290304 m²), the international nautical mile (1852 m) and standard
gravity (9.80665 m/s²).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skydyn.checks import ParameterError
from skydyn.io.units import (
    DIMENSIONS,
    DISPLAY_UNITS,
    UNIT_SYSTEMS,
    convert_si,
    format_quantity,
    parse_quantity,
    unit_label,
)

FOOT = 0.3048  # m, exact
POUND = 0.45359237  # kg, exact
SQUARE_FOOT = 0.09290304  # m^2, exact
MILE = 1609.344  # m, exact
NAUTICAL_MILE = 1852.0  # m, exact
STANDARD_GRAVITY = 9.80665  # m/s^2, exact


def read(text: object, dimension: str) -> float:
    return parse_quantity("value", text, dimension)  # type: ignore[arg-type]


# ---------------------------------------------------------------------------------------
# Reading


def test_exit_altitude_in_feet() -> None:
    assert math.isclose(read("13500 ft", "length"), 4114.8, rel_tol=1e-12)
    assert read("13500 ft", "length") == 13500 * FOOT


@pytest.mark.parametrize("text", ["190 lb", "190lb", "190 lbs", "190 LBS", "190 pounds", "190 lbm"])
def test_jumper_mass_in_pounds(text: str) -> None:
    mass = read(text, "mass")
    assert math.isclose(mass, 190 * POUND, rel_tol=1e-12)
    assert round(mass, 5) == 86.18255


@pytest.mark.parametrize(
    "text",
    ["190 ft^2", "190ft²", "190 ft²", "190 sqft", "190 sq ft", "190 sq. ft.", "190 square feet", "190 ft**2",
     "190 ft2", "190 SQ FT"],
)  # fmt: skip
def test_canopy_area_spellings(text: str) -> None:
    area = read(text, "area")
    assert math.isclose(area, 190 * SQUARE_FOOT, rel_tol=1e-12)
    assert round(area, 5) == 17.65158


@pytest.mark.parametrize(
    ("text", "metres_per_second"),
    [
        ("120 mph", 53.6448),
        ("120 MPH", 53.6448),
        ("100 kt", 100 * NAUTICAL_MILE / 3600),
        ("100 kts", 100 * NAUTICAL_MILE / 3600),
        ("100 knots", 100 * NAUTICAL_MILE / 3600),
        ("100 km/h", 100 / 3.6),
        ("100 kph", 100 / 3.6),
        ("100 kmh", 100 / 3.6),
        ("100 kmph", 100 / 3.6),
        ("100 ft/s", 30.48),
        ("100 fps", 30.48),
        ("100 m/s", 100.0),
        ("100 m s^-1", 100.0),
        ("100 m·s⁻¹", 100.0),
        ("1000 fpm", 1000 * FOOT / 60),
        ("1000 ft/min", 1000 * FOOT / 60),
        ("1 mi/h", MILE / 3600),
    ],
)
def test_speeds(text: str, metres_per_second: float) -> None:
    assert math.isclose(read(text, "speed"), metres_per_second, rel_tol=1e-12)


@pytest.mark.parametrize(
    ("text", "dimension", "si"),
    [
        ("1 ft", "length", FOOT),
        ("1 mi", "length", MILE),
        ("1 nmi", "length", NAUTICAL_MILE),
        ("1 lb", "mass", POUND),
        ("1 sq ft", "area", SQUARE_FOOT),
        ("1 mph", "speed", 0.44704),
        ("1 lb/ft^2", "wing_loading", POUND / SQUARE_FOOT),
        ("1 lb/ft^3", "density", POUND / FOOT**3),
        ("1 g_0", "acceleration", STANDARD_GRAVITY),
        ("1 ft/s^2", "acceleration", FOOT),
    ],
)
def test_factors_are_the_exact_ones_rounded_once(text: str, dimension: str, si: float) -> None:
    assert read(text, dimension) == si


@pytest.mark.parametrize(
    ("text", "dimension", "si"),
    [
        ("4.5 km", "length", 4500.0),
        ("1 min", "time", 60.0),
        ("2 h", "time", 7200.0),
        ("86 kg", "mass", 86.0),
        ("17.7 m^2", "area", 17.7),
        ("17.7 m²", "area", 17.7),
        ("1.225 kg/m^3", "density", 1.225),
        ("1.225 kg/m³", "density", 1.225),
        ("1.225 kg/m3", "density", 1.225),
        ("101325 Pa", "pressure", 101325.0),
        ("1013.25 hPa", "pressure", 101325.0),
        ("1013.25 mb", "pressure", 101325.0),
        ("29.92 inHg", "pressure", 29.92 * 3386.388640341),
        ("14.7 psi", "pressure", 14.7 * POUND * STANDARD_GRAVITY / 0.0254**2),
        ("4.9 kg/m^2", "wing_loading", 4.9),
        ("1.2 lb/sqft", "wing_loading", 1.2 * POUND / SQUARE_FOOT),
        ("50 %", "dimensionless", 0.5),
        ("50 percent", "dimensionless", 0.5),
        ("2 Hz", "frequency", 2.0),
        ("2 1/s", "frequency", 2.0),
        ("2/s", "frequency", 2.0),
        ("32.174 ft/s^2", "acceleration", 32.174 * FOOT),
        ("9.8 m/s2", "acceleration", 9.8),
        ("3 g_0", "acceleration", 3 * STANDARD_GRAVITY),
        ("20 deg/s", "angular_rate", 20.0),
        ("0.5 rad/s", "angular_rate", 0.5 * 180 / math.pi),
        ("10 rpm", "angular_rate", 60.0),
        ("30 deg", "angle", 30.0),
        ("30 degrees", "angle", 30.0),
        ("30°", "angle", 30.0),
        ("0.5 rad", "angle", 0.5 * 180 / math.pi),
        ("1 turn", "angle", 360.0),
        ("13500 FT", "length", 13500 * FOOT),
        ("−5 m", "length", -5.0),
        ("+5 m", "length", 5.0),
        (".5 m", "length", 0.5),
        ("1e3 ft", "length", 1000 * FOOT),
        ("1_000 ft", "length", 1000 * FOOT),
        ("  13500 ft  ", "length", 13500 * FOOT),
    ],
)
def test_other_quantities(text: str, dimension: str, si: float) -> None:
    assert math.isclose(read(text, dimension), si, rel_tol=1e-12)


@pytest.mark.parametrize(
    ("text", "si"),
    [(86.2, 86.2), (86, 86.0), (np.float64(86.2), 86.2), (np.int64(86), 86.0), ("4114.8", 4114.8),
     ("1e3", 1000.0), (" 5 ", 5.0), ("-3.5", -3.5)],
)  # fmt: skip
def test_a_bare_number_is_si(text: object, si: float) -> None:
    for dimension in DIMENSIONS:
        value = read(text, dimension)
        assert type(value) is float
        assert value == si


@pytest.mark.parametrize(
    ("text", "kelvin"),
    [("10 K", 10.0), ("10 degC", 10.0), ("10 °C", 10.0), ("18 degF", 10.0), ("18 °F", 10.0),
     ("18 delta_degF", 10.0), ("-9 degF", -5.0)],
)  # fmt: skip
def test_temperature_differences(text: str, kelvin: float) -> None:
    assert math.isclose(read(text, "temperature_difference"), kelvin, rel_tol=1e-12)


@pytest.mark.parametrize(
    ("text", "kelvin"),
    [
        ("288.15 K", 288.15),
        ("15 degC", 288.15),
        ("15 °C", 288.15),
        ("15 deg C", 288.15),
        ("15 degrees Celsius", 288.15),
        ("15 celsius", 288.15),
        ("59 degF", 288.15),
        ("59 °F", 288.15),
        ("59 degrees F", 288.15),
        ("-40 degC", 233.15),
        ("-40 degF", 233.15),
        ("-56.5 degC", 216.65),
        ("0 degF", 45967 / 180),
        ("32 degF", 273.15),
    ],
)
def test_absolute_temperatures(text: str, kelvin: float) -> None:
    assert read(text, "temperature") == kelvin  # the offsets are applied exactly, then rounded once


def test_nan_and_inf_are_read_not_checked() -> None:
    assert math.isnan(read("nan", "length"))
    assert math.isnan(read("nan ft", "length"))
    assert read("inf ft", "length") == math.inf
    assert read("-inf degF", "temperature") == -math.inf
    assert read("1e999 ft", "length") == math.inf


# ---------------------------------------------------------------------------------------
# Messages


def test_wrong_dimension_message() -> None:
    with pytest.raises(ParameterError) as error:
        parse_quantity("mass", "5m", "mass")
    assert str(error.value) == (
        "mass = '5m' has the dimension of a length, not a mass; give kg or lb (a bare number is kg)"
    )


@pytest.mark.parametrize(
    ("field", "text", "dimension", "words"),
    [
        ("exit_altitude", "13500 mph", "length", "has the dimension of a speed, not a length"),
        ("canopy_area", "190 ft", "area", "has the dimension of a length, not an area"),
        ("exit_speed", "5 m", "speed", "has the dimension of a length, not a speed"),
        ("wing_loading", "1.2 psi", "wing_loading", "has the dimension of a pressure, not a wing loading"),
        ("pressure", "1.2 lb/ft^2", "pressure", "has the dimension of a mass per area, not a pressure"),
        ("drag_coefficient", "1.2 m", "dimensionless", "has the dimension of a length, not a plain number"),
        ("mass", "5 %", "mass", "has no dimension, not a mass"),
        ("temperature", "15 C", "temperature", "has the dimension of an electric charge, not a temperature"),
        ("acceleration", "3 g", "acceleration", "has the dimension of a mass, not an acceleration"),
        ("exit_speed", "5 m/s^3", "speed", "has the dimension [length]*[time]^-3, not a speed"),
        ("bank", "30 m", "angle", "has the dimension of a length, not an angle"),
        ("exit_altitude", "13500 °", "length", "has the dimension of an angle, not a length"),
        ("bank", "30 %", "angle", "is a plain number, not an angle"),
        ("drag_coefficient", "30 deg", "dimensionless", "has the dimension of an angle, not a plain number"),
        ("turn_rate", "10 Hz", "angular_rate", "has the dimension of a frequency, not a turn rate"),
        ("logistic_rate", "10 rpm", "frequency", "has the dimension of a turn rate, not a frequency"),
    ],
)
def test_wrong_dimension_names_field_value_and_unit(
    field: str, text: str, dimension: str, words: str
) -> None:
    with pytest.raises(ParameterError) as error:
        parse_quantity(field, text, dimension)
    message = str(error.value)
    assert message.startswith(f"{field} = {text!r} {words}; give ")
    assert DIMENSIONS[dimension].spellings in message
    assert "\n" not in message


def test_unknown_unit_message() -> None:
    with pytest.raises(ParameterError) as error:
        parse_quantity("exit_altitude", "13500 fet", "length")
    assert str(error.value) == (
        "exit_altitude = '13500 fet' is not a quantity: unknown unit 'fet'; give m or ft (a bare number is m)"
    )


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("", "it is empty"),
        ("   ", "it is empty"),
        ("ft", "it does not start with a number"),
        ("thirteen thousand feet", "it does not start with a number"),
        ("13,500 ft", "it has a comma in the number"),
        ("13500 ft ft/", "cannot read the unit 'ft ft/'"),
        ("13500 ft 2", "cannot read the unit 'ft 2'"),
        ("13500 (ft", "cannot read the unit '(ft'"),
        ("13500 ft^99", "the power of 'ft' is too large"),
        ("13500 ft^999999999", "cannot read the unit 'ft^999999999'"),
        ("13500 m^(1/0)", "cannot read the unit 'm^(1/0)'"),
        ("13500 " + "(" * 20 + "ft" + ")" * 20, "cannot read the unit"),
    ],
)
def test_text_that_is_not_a_quantity(text: str, reason: str) -> None:
    with pytest.raises(ParameterError) as error:
        parse_quantity("exit_altitude", text, "length")
    assert str(error.value).startswith(f"exit_altitude = {text!r} is not a quantity: {reason}")
    assert str(error.value).endswith("; give m or ft (a bare number is m)")


def read_as_exit_altitude(value: object) -> float:
    return parse_quantity("exit_altitude", value, "length")  # type: ignore[arg-type]


@pytest.mark.parametrize("value", [None, True, [13500], {"ft": 13500}])
def test_values_that_are_neither_numbers_nor_text(value: object) -> None:
    with pytest.raises(ParameterError, match=r"^exit_altitude = .* is not a quantity: it is neither"):
        read_as_exit_altitude(value)


def test_a_long_value_is_shortened_in_the_message() -> None:
    with pytest.raises(ParameterError) as error:
        parse_quantity("exit_altitude", "13500 " + "fet " * 100, "length")
    assert len(str(error.value)) < 250


# Unit text that would make a naive reader run code, hang or overflow the stack: pint's
# own parse_units raises numbers to powers exactly ("9**9**9" does not finish) and
# recurses once per operator.
HOSTILE = [
    ("__import__", "unknown unit '__import__'"),
    ("__import__('os').system('true')", "cannot read the unit"),
    ("ft.__class__", "cannot read the unit 'ft.__class__'"),
    ("[length]", "cannot read the unit '[length]'"),
    ("ft # m", "cannot read the unit 'ft # m'"),
    ("ft; m", "cannot read the unit 'ft; m'"),
    ("lambda: ft", "cannot read the unit 'lambda: ft'"),
    ("ft**99999999", "cannot read the unit 'ft**99999999'"),
    ("ft**1e1", "cannot read the unit 'ft**1e1'"),
    ("9**9**9", "cannot read the unit '9**9**9'"),
    ("ft**9**9**9", "cannot read the unit 'ft**9**9**9'"),
    ("(3 ft)**9999999", "cannot read the unit '(3 ft)**9999999'"),
    ("ft^(2**999999)", "cannot read the unit 'ft^(2**999999)'"),
    ("((ft**999999)**999999)", "the power of 'ft' is too large"),
    ("ft**" + "9" * 5000, "cannot read the unit"),
    ("ft*" + "m/m*" * 10000 + "m", "cannot read the unit"),
    (" ".join(f"a{i}" for i in range(2000)), "cannot read the unit"),
    ("(" * 500 + "ft" + ")" * 500, "cannot read the unit"),
]


def test_hostile_unit_text_is_refused_at_once() -> None:
    # In a child process with a timeout, so that a regression fails instead of hanging.
    code = (
        "import json, sys\n"
        "from skydyn.io.units import parse_quantity\n"
        "from skydyn.checks import ParameterError\n"
        "messages = []\n"
        "for text in json.load(sys.stdin):\n"
        "    try:\n"
        "        messages.append(repr(parse_quantity('exit_altitude', text, 'length')))\n"
        "    except ParameterError as error:\n"
        "        messages.append(str(error))\n"
        "print(json.dumps(messages))\n"
    )
    texts = [f"13500 {unit}" for unit, _ in HOSTILE]
    child = subprocess.run(
        [sys.executable, "-c", code], input=json.dumps(texts), capture_output=True, text=True, timeout=60
    )
    assert child.returncode == 0, child.stderr
    for text, (_, reason), message in zip(texts, HOSTILE, json.loads(child.stdout), strict=True):
        assert message.startswith("exit_altitude = "), (text, message)
        if len(text) < 50:
            assert message.startswith(f"exit_altitude = {text!r} is not a quantity: {reason}"), message
        else:
            assert f"is not a quantity: {reason}" in message
            assert len(message) < 250
        assert "\n" not in message


def test_an_unknown_dimension_is_a_programming_error() -> None:
    with pytest.raises(ValueError, match="unknown dimension 'velocity'") as error:
        parse_quantity("exit_speed", "5 m/s", "velocity")
    assert not isinstance(error.value, ParameterError)


UNIT_LIKE = st.text(
    alphabet=st.sampled_from(list("0123456789.eE+-−*/^()%_ ,°²³⁻¹·'\"\n\tftlbmskgKCFhHzPaiqnu")),
    max_size=30,
)


@settings(max_examples=400, deadline=None)
@given(text=st.one_of(st.text(max_size=40), UNIT_LIKE), dimension=st.sampled_from(list(DIMENSIONS)))
def test_any_text_gives_a_float_or_a_one_line_parameter_error(text: str, dimension: str) -> None:
    try:
        value = parse_quantity("exit_altitude", text, dimension)
    except ParameterError as error:
        message = str(error)
        assert message.startswith("exit_altitude = ")
        assert "\n" not in message
    else:
        assert type(value) is float


NUMBERS = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
UNITS = {
    "length": ["ft", "feet", "m", "km", "mi", "nmi", "in", "yd"],
    "mass": ["lb", "lbs", "kg", "g", "slug"],
    "area": ["ft^2", "sq ft", "sqft", "m^2", "m²", "in^2"],
    "speed": ["mph", "kt", "km/h", "kph", "ft/s", "fps", "m/s"],
    "time": ["s", "min", "h", "ms"],
    "temperature": ["K", "degC", "°C", "degF", "°F"],
    "temperature_difference": ["K", "degC", "degF"],
    "density": ["kg/m^3", "lb/ft^3", "g/cm^3"],
    "pressure": ["Pa", "hPa", "kPa", "inHg", "psi", "mbar", "atm"],
    "wing_loading": ["lb/ft^2", "kg/m^2", "lb/sqft"],
    "dimensionless": ["%", "percent"],
    "frequency": ["Hz", "1/s", "1/min"],
    "acceleration": ["m/s^2", "ft/s^2", "g_0"],
    "angle": ["deg", "degrees", "rad", "°", "arcmin", "turn"],
    "angular_rate": ["deg/s", "rad/s", "rpm", "degree/second"],
}


def test_every_dimension_has_units_to_try() -> None:
    assert set(UNITS) == set(DIMENSIONS)


@settings(max_examples=300, deadline=None)
@given(data=st.data(), number=NUMBERS, dimension=st.sampled_from(list(DIMENSIONS)), space=st.booleans())
def test_a_number_with_a_unit_of_its_dimension_reads(
    data: st.DataObject, number: float, dimension: str, space: bool
) -> None:
    unit = data.draw(st.sampled_from(UNITS[dimension]))
    separator = " " if space or unit[0].isdigit() else ""
    value = parse_quantity("value", f"{number!r}{separator}{unit}", dimension)
    assert math.isfinite(value)


# ---------------------------------------------------------------------------------------
# Printing


@pytest.mark.parametrize(
    ("si", "dimension", "system", "text"),
    [
        (4114.8, "length", "imperial", "13500 ft"),
        (4114.8, "length", "si", "4114.8 m"),
        (53.6448, "speed", "imperial", "120.0 mph"),
        (53.6448, "speed", "si", "53.6 m/s"),
        (190 * POUND, "mass", "imperial", "190.0 lb"),
        (190 * POUND, "mass", "si", "86.2 kg"),
        (190 * SQUARE_FOOT, "area", "imperial", "190.0 ft^2"),
        (190 * SQUARE_FOOT, "area", "si", "17.65 m^2"),
        (62.346, "time", "si", "62.35 s"),
        (288.15, "temperature", "imperial", "59.0 degF"),
        (288.15, "temperature", "si", "288.15 K"),
        (10.0, "temperature_difference", "imperial", "18.0 degF"),
        (1.225, "density", "si", "1.2250 kg/m^3"),
        (1.225, "density", "imperial", "0.07647 lb/ft^3"),
        (101325.0, "pressure", "si", "1013.25 hPa"),
        (101325.0, "pressure", "imperial", "29.92 inHg"),
        (1.2 * POUND / SQUARE_FOOT, "wing_loading", "si", "1.20 lb/ft^2"),
        (1.2 * POUND / SQUARE_FOOT, "wing_loading", "imperial", "1.20 lb/ft^2"),
        (0.5, "dimensionless", "si", "0.500"),
        (2.0, "frequency", "imperial", "2.000 1/s"),
        (3.5 * STANDARD_GRAVITY, "acceleration", "si", "3.50 g"),
        (3.5 * STANDARD_GRAVITY, "acceleration", "imperial", "3.50 g"),
        (-0.1, "length", "imperial", "0 ft"),
        (math.nan, "length", "imperial", "nan ft"),
    ],
)
def test_format_quantity(si: float, dimension: str, system: str, text: str) -> None:
    assert format_quantity(si, dimension, system) == text


def test_format_quantity_digits() -> None:
    assert format_quantity(4114.8, "length", "imperial", digits=2) == "13500.00 ft"
    assert format_quantity(53.6448, "speed", "imperial", digits=0) == "120 mph"
    with pytest.raises(ValueError, match="digits"):
        format_quantity(1.0, "length", "si", digits=-1)


@pytest.mark.parametrize(
    ("dimension", "si_label", "imperial_label"),
    [
        ("length", "m", "ft"),
        ("mass", "kg", "lb"),
        ("area", "m^2", "ft^2"),
        ("speed", "m/s", "mph"),
        ("time", "s", "s"),
        ("temperature", "K", "degF"),
        ("temperature_difference", "K", "degF"),
        ("density", "kg/m^3", "lb/ft^3"),
        ("pressure", "hPa", "inHg"),
        ("wing_loading", "lb/ft^2", "lb/ft^2"),
        ("dimensionless", "", ""),
        ("frequency", "1/s", "1/s"),
        ("acceleration", "g", "g"),
        ("angle", "deg", "deg"),
        ("angular_rate", "deg/s", "deg/s"),
    ],
)
def test_unit_labels(dimension: str, si_label: str, imperial_label: str) -> None:
    assert unit_label(dimension, "si") == si_label
    assert unit_label(dimension, "imperial") == imperial_label


def test_every_dimension_is_displayed_in_every_system() -> None:
    assert UNIT_SYSTEMS == ("si", "imperial")
    for system in UNIT_SYSTEMS:
        assert set(DISPLAY_UNITS[system]) == set(DIMENSIONS)


def test_an_unknown_unit_system_is_a_parameter_error() -> None:
    with pytest.raises(ParameterError, match=r"^units = 'metric' is not a unit system; give si or imperial$"):
        format_quantity(1.0, "length", "metric")
    with pytest.raises(ParameterError):
        unit_label("length", "metric")
    with pytest.raises(ValueError, match="unknown dimension"):
        unit_label("velocity", "si")


def test_convert_si() -> None:
    assert convert_si(4114.8, "length", "imperial") == 13500.0
    assert convert_si(53.6448, "speed", "imperial") == 120.0
    assert math.isclose(convert_si(233.15, "temperature", "imperial"), -40.0, rel_tol=1e-14)
    assert convert_si(101325.0, "pressure", "si") == 1013.25
    assert convert_si(STANDARD_GRAVITY, "acceleration", "imperial") == 1.0
    altitudes = convert_si(np.array([4114.8, 914.4, 0.0]), "length", "imperial")
    np.testing.assert_allclose(altitudes, [13500.0, 3000.0, 0.0], rtol=1e-15)
    temperatures = convert_si(np.array([233.15, 273.15]), "temperature", "imperial")
    np.testing.assert_allclose(temperatures, [-40.0, 32.0], rtol=1e-12)


RANGES = {"temperature": st.floats(min_value=1.0, max_value=1000.0)}


@settings(max_examples=300, deadline=None)
@given(
    data=st.data(),
    dimension=st.sampled_from([name for name in DIMENSIONS if name != "acceleration"]),
    system=st.sampled_from(UNIT_SYSTEMS),
)
def test_printed_values_read_back(data: st.DataObject, dimension: str, system: str) -> None:
    si = data.draw(RANGES.get(dimension, st.floats(min_value=-1e5, max_value=1e5)))
    text = format_quantity(si, dimension, system)
    back = parse_quantity("value", text, dimension)
    decimals = DISPLAY_UNITS[system][dimension].decimals
    display_per_si = abs(convert_si(1.0, dimension, system) - convert_si(0.0, dimension, system))
    half_step = 0.5 * 10.0**-decimals / display_per_si
    assert abs(back - si) <= half_step * (1 + 1e-9) + 1e-12 * abs(si)


def test_accelerations_read_back_through_g_0() -> None:
    text = format_quantity(3.5 * STANDARD_GRAVITY, "acceleration", "imperial")
    number, label = text.split()
    assert label == "g"
    assert parse_quantity("acceleration", f"{number} g_0", "acceleration") == 3.5 * STANDARD_GRAVITY


# ---------------------------------------------------------------------------------------
# Cost


def test_importing_does_not_import_pint() -> None:
    code = (
        "import sys, skydyn.io.units as units\n"
        "assert 'pint' not in sys.modules, 'pint imported'\n"
        "assert units._registry_instance is None\n"
        "units.parse_quantity('exit_altitude', '4114.8', 'length')\n"
        "assert 'pint' not in sys.modules, 'pint imported for a bare number'\n"
        "units.parse_quantity('exit_altitude', '13500 ft', 'length')\n"
        "assert 'pint' in sys.modules\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
