"""Soundings with wind columns: the wind is read beside the atmosphere, which is unchanged."""

import numpy as np
import pytest

from skydyn.checks import ParameterError
from skydyn.io.soundings import read_sounding, read_sounding_wind, write_sounding
from skydyn.io.wind_text import KNOT
from skydyn.models.atmosphere import US1976, TabulatedAtmosphere
from skydyn.models.wind import WindProfile

ROWS = ("1100,88600,290.2", "1500,84500,287.9", "2000,79500,284.6")
WIND = ("8,240", ",", "15,270")


def _sounding(tmp_path, header, winds=WIND):
    path = tmp_path / "balloon.csv"
    lines = [f"{row},{wind}" for row, wind in zip(ROWS, winds, strict=True)]
    path.write_text("# launch 06 UTC\n" + header + "\n" + "\n".join(lines) + "\n")
    return path


def test_the_wind_columns_are_read_in_their_units_and_blank_levels_skipped(tmp_path):
    path = _sounding(
        tmp_path, "altitude [m],pressure [Pa],temperature [K],wind_speed [kt],wind_direction [deg]"
    )
    wind = read_sounding_wind(path)
    assert wind.altitudes == (1100.0, 2000.0)  # 1500 m has no wind measured
    assert wind.source == "balloon.csv"
    assert wind.report(1100.0) == pytest.approx((8 * KNOT, 240.0), abs=1e-12)
    east, north = wind.at(2000.0)  # from 270°: toward +east
    assert east == pytest.approx(15 * KNOT, rel=1e-15) and abs(north) < 1e-14
    # The atmosphere is the one read without the wind columns.
    plain = tmp_path / "plain.csv"
    plain.write_text("altitude [m],pressure [Pa],temperature [K]\n" + "\n".join(ROWS) + "\n")
    with_wind, without = read_sounding(path), read_sounding(plain)
    z = np.linspace(1100.0, 2000.0, 31)
    for quantity in ("temperature", "pressure", "density"):
        assert np.array_equal(getattr(with_wind, quantity)(z), getattr(without, quantity)(z))


def test_a_sounding_without_wind_columns_has_no_wind(tmp_path):
    path = tmp_path / "plain.csv"
    path.write_text("altitude [m],pressure [Pa],temperature [K]\n" + "\n".join(ROWS) + "\n")
    assert read_sounding_wind(path) is None
    path = _sounding(
        tmp_path, "altitude,pressure,temperature,wind_speed,wind_direction", winds=(",", ",", ",")
    )
    assert read_sounding_wind(path) is None  # columns, but no level measured


def test_write_and_read_back_a_sounding_with_wind(tmp_path):
    air = US1976()
    z = np.linspace(0.0, 6000.0, 13) + 0.1
    table = TabulatedAtmosphere(z, air.pressure(z), temperature=air.temperature(z))
    wind = WindProfile.from_reports(
        z.tolist(), np.linspace(2.0, 30.0, 13).tolist(), np.linspace(180.0, 300.0, 13).tolist()
    )
    path = write_sounding(table, tmp_path / "s.csv", wind=wind)
    assert path.read_text().splitlines()[0] == (
        "altitude [m],pressure [Pa],temperature [K],wind_speed [m/s],wind_direction [deg]"
    )
    again = read_sounding_wind(path)
    assert again.altitudes == wind.altitudes
    # Speed and direction back to components: the same to a few ulps of 30 m/s.
    assert again.east == pytest.approx(wind.east, rel=0, abs=3e-14)
    assert again.north == pytest.approx(wind.north, rel=0, abs=3e-14)
    atmosphere = read_sounding(path)
    np.testing.assert_array_equal(atmosphere.temperature(z), table.temperature(z))
    np.testing.assert_array_equal(atmosphere.pressure(z), table.pressure(z))
    # A wind on other levels is written at the sounding's altitudes, interpolated.
    constant = WindProfile.constant(10.0, 270.0)
    again = read_sounding_wind(write_sounding(table, tmp_path / "c.csv", wind=constant))
    assert again.altitudes == tuple(z.tolist())
    assert all(e == pytest.approx(10.0, rel=1e-15) for e in again.east)
    # Without a wind, the file is what it was.
    assert write_sounding(table, tmp_path / "n.csv").read_text().splitlines()[0] == (
        "altitude [m],pressure [Pa],temperature [K]"
    )


HEADER = "altitude [m],pressure [Pa],temperature [K],wind_speed [kt],wind_direction [deg]"
REJECTED = {
    "speed only": (
        "altitude,pressure,temperature,wind_speed",
        ("8", "", "15"),
        r"'wind_speed' column needs a 'wind_direction'",
    ),
    "direction only": (
        "altitude,pressure,temperature,wind_direction",
        ("8", "", "15"),
        r"'wind_direction' column needs",
    ),
    "half a wind": (HEADER, ("8,240", "5,", "15,270"), r"line 4: wind_direction is blank; give both"),
    "bad speed": (HEADER, ("8,240", "x,250", "15,270"), r"line 4: wind_speed = 'x' is not a number"),
    "speed unit": (
        HEADER.replace("[kt]", "[hPa]"),
        WIND,
        r"'wind_speed \[hPa\]': \[hPa\] has the dimension of a pressure",
    ),
    "direction range": (HEADER, ("8,240", ",", "15,370"), r"line 5: wind_direction = 370 deg is outside"),
}


@pytest.mark.parametrize("case", REJECTED)
def test_bad_wind_columns_are_refused_in_one_line(tmp_path, case):
    header, winds, message = REJECTED[case]
    path = _sounding(tmp_path, header, winds)
    with pytest.raises(ParameterError, match=message) as raised:
        read_sounding_wind(path)
    assert "\n" not in str(raised.value) and str(path) in str(raised.value)
