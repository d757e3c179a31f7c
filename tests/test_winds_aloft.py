"""The winds aloft decoder against a bulletin decoded by another library, and hand-decoded codes.

Samples and their sources: tests/data/winds-aloft/README.md. Coding rules: the docstring of
skydyn.io.winds_aloft (Wikipedia "Winds aloft", FAA Pilot's Handbook Figure 12-13 via
flightlearnings.com, U.S. Navy P-304 and P-1246).
"""

import json
import math
from datetime import UTC, datetime
from pathlib import Path

import pytest

from skydyn.checks import ParameterError
from skydyn.constants import FOOT
from skydyn.io.winds_aloft import parse_winds_aloft, read_winds_aloft
from skydyn.io.winds_aloft_groups import decode_group
from skydyn.models.atmosphere import US1976

DATA = Path(__file__).parent / "data" / "winds-aloft"
KNOT = 1852.0 / 3600.0


@pytest.fixture(scope="module")
def alaska():
    return read_winds_aloft(DATA / "FBAK31-2019-09-06.txt")


@pytest.fixture(scope="module")
def conus():
    return read_winds_aloft(DATA / "FBUS31-2026-01-31-excerpt.txt")


@pytest.fixture(scope="module")
def decoded():
    return json.loads((DATA / "FBAK31-2019-09-06-decoded.json").read_text())[0]["parsedProductText"]


def test_every_group_of_fbak31_is_decoded_as_the_reference_decodes_it(alaska, decoded):
    assert alaska.stations == tuple(decoded["data"])  # 36 stations, in the bulletin's order
    assert alaska.levels == (3000, 6000, 9000, 12000, 18000, 24000, 30000, 34000, 39000)
    compared = 0
    for station, levels in decoded["data"].items():
        forecast = alaska.station(station)
        for altitude, expected in levels.items():
            level = forecast.level(int(altitude))
            if expected["windDirectionDegrees"] is None:  # a blank group
                assert level is None and int(altitude) in forecast.missing, (station, altitude)
                compared += 1
                continue
            got = (level.direction, level.speed_kt, level.temperature)
            if expected["windDirectionDegrees"] == "light and variable":
                assert level.light_and_variable and level.direction is None and level.speed_kt == 0.0
                assert expected["windSpeedKnots"] == "light and variable"
                assert level.temperature == expected["tempC"], (station, altitude)
            else:
                want = (expected["windDirectionDegrees"], expected["windSpeedKnots"], expected["tempC"])
                assert got == want, (station, altitude)
            compared += 1
    assert compared == 36 * 9


def test_the_api_json_product_reads_as_its_text(alaska):
    again = read_winds_aloft(DATA / "FBAK31-2019-09-06-decoded.json")
    assert again.forecasts == alaska.forecasts and again.header == alaska.header
    with pytest.raises(ParameterError, match=r"^x.json is JSON without a 'productText'"):
        parse_winds_aloft('{"a": 1}', source="x.json")


def test_the_header_matches_the_reference(alaska, decoded):
    header = decoded["header"]
    assert (alaska.header.wmo_id, alaska.header.office) == (
        header["wmoCollectiveId"],
        header["issuingOffice"],
    )
    assert "{:02d}{:02d}{:02d}".format(*alaska.header.issued) == header["issuanceSeries"]
    assert alaska.header.product == header["productCode"] + header["productLocation"]
    assert alaska.header.negative_above_ft == 24000
    times = alaska.times(2019, 9)

    def iso(text):
        return datetime.fromisoformat(text.replace("Z", "+00:00"))

    assert times.based_on == iso(header["dataBasedOn"])
    assert times.valid == iso(header["timeValid"])
    assert (times.use_from, times.use_to) == (iso(header["timeFrom"]), iso(header["timeTo"]))
    assert times.issued == datetime(2019, 9, 6, 13, 52, tzinfo=UTC)  # issuanceTime of the product


def test_times_across_a_month_end():
    text = "FBUS31 KWNO 311958\nDATA BASED ON 311800Z\nVALID 010000Z   FOR USE 2100-0600Z.\nFT  3000\n"
    times = parse_winds_aloft(text).times(2026, 1)
    assert times.valid == datetime(2026, 2, 1, 0, 0, tzinfo=UTC)
    assert times.use_from == datetime(2026, 1, 31, 21, 0, tzinfo=UTC)
    assert times.use_to == datetime(2026, 2, 1, 6, 0, tzinfo=UTC)


def _level(bulletin, station, altitude_ft):
    level = bulletin.station(station).level(altitude_ft)
    return (level.direction, level.speed_kt, level.temperature)


def test_roswell_as_decoded_by_hand(conus):
    # WINDS-ALOFT.md §4.3: 3000 blank (within 1 500 ft of the station), 6000 without temperature
    # (within 2 500 ft), the rest DDff±TT or DDffTT with the minus implied above 24 000 ft.
    row = conus.station("ROW")
    assert row.missing == (3000,)
    assert [(lv.altitude_ft, lv.direction, lv.speed_kt, lv.temperature) for lv in row.levels] == [
        (6000, 200.0, 6.0, None),
        (9000, 350.0, 9.0, -1.0),
        (12000, 340.0, 14.0, -5.0),
        (18000, 330.0, 36.0, -16.0),
        (24000, 340.0, 52.0, -27.0),
        (30000, 340.0, 67.0, -42.0),
        (34000, 330.0, 73.0, -52.0),
        (39000, 330.0, 77.0, -61.0),
    ]
    assert row.level(6000).speed == pytest.approx(3.1, abs=0.05)  # "6 kt (3.1 m/s)"


def test_special_codes_of_the_conus_excerpt(conus):
    assert _level(conus, "ABI", 34000) == (350.0, 100.0, -53.0)  # 850053: 85-50, 00+100
    assert _level(conus, "AMA", 34000) == (350.0, 107.0, -54.0)  # 850754
    assert _level(conus, "BRO", 24000) == (270.0, 101.0, -25.0)  # 7701-25
    assert _level(conus, "BRO", 30000) == (270.0, 119.0, -37.0)  # 771937
    assert _level(conus, "BRO", 34000) == (280.0, 124.0, -46.0)  # 782446
    assert _level(conus, "BUF", 30000) == (None, 0.0, -55.0)  # 990055: light and variable
    assert _level(conus, "TCC", 9000) == (None, 0.0, -3.0)  # 9900-03
    assert _level(conus, "BUF", 12000) == (360.0, 5.0, -25.0)  # 3605-25: from the north
    # Missing low levels: ABQ (5 355 ft) has neither 3000 nor 6000; AMA's and ELP's 6000 is a
    # 4-character group with blanks where the temperature would be.
    assert conus.station("ABQ").missing == (3000, 6000)
    assert conus.station("ABQ").levels[0].altitude_ft == 9000
    assert _level(conus, "AMA", 6000) == (70.0, 8.0, None)
    assert _level(conus, "ELP", 6000) == (30.0, 7.0, None)
    assert _level(conus, "ELP", 9000) == (10.0, 23.0, 1.0)
    assert conus.station("BRO").missing == ()
    assert not any(lv.speed_or_more for s in conus.stations for lv in conus.station(s).levels)


@pytest.mark.parametrize(
    ("group", "altitude_ft", "expected"),
    [
        ("3127", 6000, (310.0, 27.0, None, False)),  # Wikipedia: 310° true at 27 kt
        ("274650", 30000, (270.0, 46.0, -50.0, False)),  # P-304: 270° at 46 kt, -50 °C
        ("731960", 34000, (230.0, 119.0, -60.0, False)),  # 230° at 119 kt, -60 °C
        ("7799", 34000, (270.0, 199.0, None, True)),  # 270° at 199 kt or more
        ("7399", 39000, (230.0, 199.0, None, True)),  # P-1246: 230° at 199 kt
        ("9900", 3000, (None, 0.0, None, False)),  # light and variable
        ("3021-01", 6000, (300.0, 21.0, -1.0, False)),
        ("1607+03", 6000, (160.0, 7.0, 3.0, False)),
    ],
)
def test_the_worked_examples_of_the_coding_rules(group, altitude_ft, expected):
    level = decode_group(group, altitude_ft, 24000, "test")
    assert (level.direction, level.speed_kt, level.temperature, level.speed_or_more) == expected


def test_the_wind_profile_of_a_station(conus):
    wind = conus.station("BRO").wind()
    assert wind.altitudes == tuple(ft * FOOT for ft in conus.levels)
    # 270° at 101 kt blows toward the east; the component is the speed to round-off.
    east, north = wind.at(24000 * FOOT)
    assert east == pytest.approx(101 * KNOT, rel=1e-15) and abs(north) < 1e-12
    # Light and variable is calm; missing levels are left out.
    tcc = conus.station("TCC").wind()
    assert tcc.altitudes[0] == 6000 * FOOT
    assert tcc.at(9000 * FOOT) == (0.0, 0.0)
    assert tcc.source == "FBUS31 KWNO 310158 TCC"
    # Below the lowest level the wind is that level's: 100° at 12 kt.
    speed, direction = tcc.report(0.0)
    assert speed == pytest.approx(12 * KNOT, rel=1e-15) and direction == pytest.approx(100.0, abs=1e-12)


def _isa_temperature(geopotential):
    """The 1976 standard's temperature [K] at a geopotential altitude [m'] below 20 km'."""
    return 288.15 - 0.0065 * geopotential if geopotential < 11000.0 else 216.65


def test_the_temperature_offset_from_the_standard_atmosphere(conus):
    row = conus.station("ROW")
    offset = row.temperature_offset()
    r0 = 6356766.0  # the 1976 standard's effective Earth radius [m]
    expected = []
    for level in row.levels:
        if level.temperature is None:
            continue
        z = level.altitude_ft * FOOT
        # True altitudes (through 12 000 ft) are geometric; pressure altitudes are geopotential.
        h = z if level.altitude_ft >= 18000 else r0 * z / (r0 + z)
        expected.append(level.temperature + 273.15 - _isa_temperature(h))
    assert offset.differences == pytest.approx(expected, abs=1e-9)
    assert offset.mean == pytest.approx(sum(expected) / len(expected), abs=1e-9)
    assert len(offset.differences) == 7  # 6000 ft has no temperature
    # ROW at 9000 ft (2 742.0 m'): -1 °C = 272.15 K against the standard's 270.33 K.
    assert offset.differences[0] == pytest.approx(1.823, abs=1e-3)
    low = row.temperature_offset(top=12000 * FOOT)
    assert low.differences == offset.differences[:2]
    warm = row.temperature_offset(US1976(temperature_offset=10.0))
    assert warm.mean == pytest.approx(offset.mean - 10.0, abs=1e-9)
    with pytest.raises(ParameterError, match="no level at or below 1000 m has a temperature"):
        row.temperature_offset(top=1000.0)


def test_a_station_not_in_the_bulletin_names_the_closest(conus, alaska):
    assert conus.station("krow") is conus.station("ROW")  # ICAO id, any case
    assert alaska.station("PANC") is alaska.station("ANC")
    with pytest.raises(
        ParameterError, match=r"'ROX' is not in the bulletin FBUS31 KWNO 310158 .*closest: ROW"
    ):
        conus.station("ROX")
    with pytest.raises(ParameterError, match=r"\(10 stations\); it has ABI, ABQ"):
        conus.station("ZZZ")


REJECTED = {
    "not a bulletin": ("Hello\nthis is a METAR: KROW 310153Z 20006KT\n", r"is not a winds aloft bulletin"),
    "bad direction code": (
        "FT  3000\nROW 4512\n",
        r"line 2: station ROW, 3000 ft: group '4512' has the direction code 45",
    ),
    "unsigned low temperature": (
        "FT  6000\nROW 200610\n",
        r"without a sign, which is only coded above 24000 ft",
    ),
    "not a group": ("FT  3000\nROW 20X6\n", r"group '20X6' is not DDff"),
    "too many groups": ("FT  3000    6000\nROW 2006 2006 2006 2006\n", r"4 groups for the 2 levels"),
    "stray line": ("FT  3000\nROW 2006\nthis is not a row\n", r"line 3: 'this is not a row' is neither"),
    "station twice": ("FT  3000\nROW 2006\nROW 2007\n", r"line 3: station ROW is given twice at 3000 ft"),
    "levels falling": ("FT  6000    3000\n", r"levels must increase, got 6000 then 3000"),
}


@pytest.mark.parametrize("case", REJECTED)
def test_text_that_does_not_decode_is_refused_in_one_line(case):
    text, message = REJECTED[case]
    with pytest.raises(ParameterError, match=message) as raised:
        parse_winds_aloft(text, source="fb.txt")
    assert "\n" not in str(raised.value) and str(raised.value).startswith("fb.txt")


def test_a_re_spaced_row_is_read_right_aligned(conus):
    # The same rows with their blanks collapsed (text that went through a reformatter).
    text = (DATA / "FBUS31-2026-01-31-excerpt.txt").read_text()
    squeezed = "\n".join(
        " ".join(line.split()) if line[:3] in conus.stations else line for line in text.splitlines()
    )
    again = parse_winds_aloft(squeezed)
    for station in conus.stations:  # AMA and ELP too, whose 6000-ft group has no temperature
        assert again.station(station).levels == conus.station(station).levels
        assert again.station(station).missing == conus.station(station).missing


def test_a_second_ft_line_adds_levels():
    text = "FT  3000    6000\nROW      2006\nFT    45000  53000\nROW  751558 782362\n"
    row = parse_winds_aloft(text).station("ROW")
    assert [lv.altitude_ft for lv in row.levels] == [6000, 45000, 53000]
    assert (row.levels[1].direction, row.levels[1].speed_kt, row.levels[1].temperature) == (
        250.0,
        115.0,
        -58.0,
    )
    assert row.missing == (3000,)
    assert math.isclose(row.wind().report(53000 * FOOT)[0], 123 * KNOT, rel_tol=1e-14)
