"""Winds tables (CSV with units in the header) and wind text (``15kt@270``): values and refusals."""

import math

import pytest

from skydyn.checks import ParameterError
from skydyn.constants import FOOT
from skydyn.io.wind_table import read_wind_table, write_wind_table
from skydyn.io.wind_text import KNOT, parse_wind
from skydyn.models.wind import WindProfile

MPH = 0.44704  # exact (1959 agreement)


def _write(tmp_path, text):
    path = tmp_path / "winds.csv"
    path.write_text(text)
    return path


def test_a_table_in_feet_and_knots(tmp_path):
    path = _write(
        tmp_path,
        "# Winds at the drop zone\naltitude [ft],speed [kt],direction [deg]\n"
        "3000,8,250\n6000,14,265\n9000,21,270\n",
    )
    wind = read_wind_table(path, ground_altitude=500.0)  # unused: the levels are MSL
    assert wind.altitudes == (3000 * FOOT, 6000 * FOOT, 9000 * FOOT)
    assert wind.source == "winds.csv"
    for z, speed, direction in zip(wind.altitudes, (8, 14, 21), (250, 265, 270), strict=True):
        v, d = wind.report(z)
        assert v == pytest.approx(speed * KNOT, rel=1e-15) and d == pytest.approx(direction, abs=1e-12)
    # 270° blows from the west, toward +east.
    east, north = wind.at(9000 * FOOT)
    assert east == pytest.approx(21 * KNOT, rel=1e-15) and abs(north) < 1e-14
    # Components, not speed and direction, are interpolated: halfway between 265° and 270°.
    e1, n1 = wind.at(6000 * FOOT)
    assert wind.at(7500 * FOOT) == pytest.approx(((e1 + east) / 2, (n1 + north) / 2), abs=1e-12)


def test_heights_above_the_ground_any_order_and_case_other_units(tmp_path):
    path = _write(tmp_path, "Direction [deg],note,SPEED [mph],Height [m]\n180,gusty,10,0\n\n200,,20,1000\n")
    wind = read_wind_table(path, ground_altitude=421.0)
    assert wind.altitudes == (421.0, 1421.0)
    assert wind.report(1421.0)[0] == pytest.approx(20 * MPH, rel=1e-15)
    east, north = wind.at(421.0)  # from the south: toward +north
    assert north == pytest.approx(10 * MPH, rel=1e-15) and abs(east) < 1e-14
    path = _write(tmp_path, "altitude,speed [km/h],direction\n0,36,90\n")
    assert read_wind_table(path).at(0.0) == pytest.approx((-10.0, 0.0), abs=1e-14)  # toward -east


@pytest.mark.parametrize("units", ["si", "imperial"])
def test_write_and_read_back(tmp_path, units):
    wind = WindProfile.from_reports(
        [100.1, 914.4, 2000.0, 4000.0], [0.0, 7.3, 12.345678901234567, 30.0], [0.0, 360.0, 247.3, 281.0]
    )
    path = write_wind_table(wind, tmp_path / "w.csv", units=units)
    header = (
        "altitude [ft],speed [kt],direction [deg]"
        if units == "imperial"
        else "altitude [m],speed [m/s],direction [deg]"
    )
    assert path.read_text().splitlines()[1] == header
    again = read_wind_table(path)
    # Reading converts speed and direction back to components: the same to a few ulps.
    assert again.altitudes == pytest.approx(wind.altitudes, rel=1e-15)
    assert again.east == pytest.approx(wind.east, rel=0, abs=3e-14)
    assert again.north == pytest.approx(wind.north, rel=0, abs=3e-14)
    if units == "si":
        assert again.altitudes == wind.altitudes  # written with repr: exact
    rewritten = write_wind_table(again, tmp_path / "w2.csv", units=units).read_text().splitlines()[2:]
    for line, first in zip(rewritten, path.read_text().splitlines()[2:], strict=True):
        assert [float(x) for x in line.split(",")] == pytest.approx(
            [float(x) for x in first.split(",")], rel=1e-14
        )


HEADER = "altitude [ft],speed [kt],direction [deg]\n"
REJECTED = {
    "no header": ("# nothing\n\n", r"wind table file has no header row"),
    "no rows": (HEADER, r"line 1: the wind table has no rows"),
    "no speed": ("altitude [ft],direction [deg]\n0,270\n", r"line 1: no 'speed' column; .*altitude \[ft\]"),
    "no altitude": ("speed,direction\n5,270\n", r"no 'altitude' column"),
    "both levels": (
        "altitude,height,speed,direction\n0,0,5,270\n",
        r"either an 'altitude' column .* not both",
    ),
    "twice": ("altitude,speed,speed,direction\n0,1,1,270\n", r"column 'speed' appears twice"),
    "unknown unit": (
        "altitude [ft],speed [knotz],direction\n0,5,270\n",
        r"column 'speed \[knotz\]': .*unknown unit",
    ),
    "wrong dimension": (
        "altitude [kt],speed,direction\n0,5,270\n",
        r"\[kt\] has the dimension of a speed, not a length",
    ),
    "radians": (
        "altitude,speed,direction [rad]\n0,5,4\n",
        r"'direction \[rad\]': a direction is given in degrees",
    ),
    "bad number": (HEADER + "0,5,270\n1000,five,270\n", r"line 3: speed = 'five' is not a number"),
    "blank cell": (HEADER + "0,,270\n", r"line 2: speed = '' is not a number"),
    "falling": (
        HEADER + "3000,5,270\n3000,6,270\n",
        r"line 3: altitude = 3000 ft is not above the row before it \(3000 ft\)",
    ),
    "nan altitude": (HEADER + "nan,5,270\n", r"line 2: altitude = nan ft is not a finite number"),
    "negative speed": (HEADER + "0,-5,270\n", r"line 2: speed = -5 kt is outside the valid range \[0, 291.5"),
    "direction": (
        HEADER + "0,5,400\n",
        r"line 2: direction = 400 deg is outside the valid range \[0, 360\] deg",
    ),
    "too high": ("altitude [km],speed,direction\n200,5,270\n", r"wind altitude\[0\] = 200000 m is outside"),
}


@pytest.mark.parametrize("case", REJECTED)
def test_bad_tables_are_refused_in_one_line(tmp_path, case):
    content, message = REJECTED[case]
    path = _write(tmp_path, content)
    with pytest.raises(ParameterError, match=message) as raised:
        read_wind_table(path)
    assert "\n" not in str(raised.value) and str(path) in str(raised.value)


# --- wind text --------------------------------------------------------------------------------


def test_wind_text_forms():
    wind = parse_wind("15kt@270")
    east, north = wind.at(0.0)
    assert east == 15 * KNOT and abs(north) < 1e-14  # from the west: toward +east
    assert parse_wind("8 m/s @ 240").report(0.0) == pytest.approx((8.0, 240.0), abs=1e-12)
    assert parse_wind("15 KT @ 270°").at(0.0) == wind.at(0.0)
    assert parse_wind("15kt@270T").at(0.0) == wind.at(0.0)
    east, north = parse_wind("10@360").at(0.0)  # from the north: toward -north
    assert north == -10.0 and abs(east) < 1e-14
    # A bare speed is m/s, and knots in imperial units (how winds are reported).
    assert parse_wind("15@270").at(0.0)[0] == 15.0
    assert parse_wind("15@270", units="imperial").at(0.0)[0] == 15 * KNOT
    assert parse_wind("20mph@90").at(0.0)[0] == pytest.approx(-20 * MPH, rel=1e-15)
    for calm in ("calm", "CALM", "0", " 0 ", "0 kt", "0@270", 0, 0.0):
        assert parse_wind(calm).is_calm


WIND_REJECTED = {
    "15kt": r"--wind = '15kt' has no '@' between speed and direction; give SPEED@DIRECTION",
    "15kt@400": r"--wind = '15kt@400': the direction 400 deg is outside the valid range \[0, 360\] deg true",
    "15kt@-10": r"the direction -10 deg is outside the valid range",
    "15kt@west": r"the direction 'west' is not a number of degrees",
    "15kg@270": r"the speed '15kg' has the dimension of a mass, not a speed",
    "fast@270": r"the speed 'fast' is not a quantity",
    "400kt@270": r"the speed 205.7777778 m/s is outside the valid range \[0, 150\] m/s",
    "-3@270": r"the speed -3 m/s is outside",
    "5@@270": r"has more than one '@'",
    "": r"has no '@'",
}


@pytest.mark.parametrize("text", WIND_REJECTED)
def test_bad_wind_text_is_refused_in_one_line(text):
    with pytest.raises(ParameterError, match=WIND_REJECTED[text]) as raised:
        parse_wind(text)
    message = str(raised.value)
    assert "\n" not in message and message.startswith(f"--wind = {text!r}")
    assert "SPEED@DIRECTION such as 15kt@270" in message


def test_wind_text_names_its_field_and_refuses_non_text():
    with pytest.raises(ParameterError, match=r"^wind = 5 has a speed but no direction"):
        parse_wind(5, field="wind")
    with pytest.raises(ParameterError, match=r"^--wind = True is not a wind"):
        parse_wind(True)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match=r"units = 'metric' is not a unit system"):
        parse_wind("5@270", units="metric")
    assert math.isclose(KNOT, 0.514444, rel_tol=1e-6)
