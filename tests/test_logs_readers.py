"""FlySight readers on every file of tests/data/flysight (pr3d4t0r/SSScoring, BSD-3; see its README)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from skydyn.checks import ParameterError
from skydyn.logs import find_events, read_sensors, read_track, speed_score, track_from_text
from skydyn.logs.flysight import parse_utc
from skydyn.logs.frames import enu_from_geodetic, geodetic_from_enu, track_enu

DATA = Path(__file__).parent / "data" / "flysight"

# (file, fixes kept, rows skipped, rate [Hz]): data lines less the header, units and blank lines
TRACKS = [
    ("fs1-speed/ciurana-2019-05-25-16-35-32.CSV", 13088, 0, 5.0),
    ("fs1-speed/ciurana-2019-05-25-18-12-08.CSV", 6851, 0, 5.0),
    ("fs1-speed/ciurana-2019-05-25-19-26-07.CSV", 7656, 0, 5.0),
    ("fs1-speed/ciurana-2019-05-25-20-21-18.CSV", 5729, 0, 5.0),
    ("fs1-speed/ciurana-2019-05-25-22-11-15.CSV", 6640, 0, 5.0),
    ("fs1-speed/ciurana-2019-05-25-23-17-11.CSV", 9412, 0, 5.0),
    ("fs1-speed/nik-2024-08-14-23-36.CSV", 6755, 0, 5.0),
    ("fs1-edge-cases/landgren-2019-05-18-12-19-30-no-freefall.CSV", 7352, 0, 5.0),
    ("fs1-edge-cases/landgren-2019-05-18-12-45-20-gap-in-freefall.CSV", 11484, 0, 5.0),
    ("fs1-edge-cases/test-data-04-DOS-CRLF.CSV", 8, 0, 5.0),
    ("fs1-edge-cases/test-data-05-warm-up.CSV", 4405, 0, 5.0),
    ("fs1-edge-cases/test-data-06-exceeds-max-alt.CSV", 12696, 0, 5.0),
    ("fs1-edge-cases/test-data-07-BAD-ISC.CSV", 6731, 0, 5.0),
    ("fs2-speed-with-sensors/TRACK.CSV", 16022, 0, 10.0),
]


@pytest.mark.parametrize(("name", "fixes", "skipped", "rate"), TRACKS)
def test_every_track_reads_with_its_row_count(name, fixes, skipped, rate):
    track = read_track(DATA / name)
    assert (len(track), track.skipped_rows) == (fixes, skipped)
    assert track.rate == pytest.approx(rate, rel=1e-6)
    assert np.all(np.diff(track.time) > 0)
    for column in ("lat", "lon", "hMSL", "velN", "velE", "velD", "hAcc", "vAcc", "sAcc", "numSV"):
        assert np.all(np.isfinite(getattr(track, column)))


def test_dos_line_ends_cr_cr_lf_are_read_like_unix_ones():
    raw = (DATA / "fs1-edge-cases/test-data-04-DOS-CRLF.CSV").read_bytes()
    assert raw.count(b"\r\r\n") == 10
    unix = track_from_text(raw.decode().replace("\r", ""))
    dos = read_track(DATA / "fs1-edge-cases/test-data-04-DOS-CRLF.CSV")
    assert np.array_equal(unix.hMSL, dos.hMSL) and dos.hMSL[0] == 174.797


@pytest.mark.parametrize(
    "name",
    [
        "fs2-speed-with-sensors/BAD_CSV_FILE.CSV",
        "fs2-speed-with-sensors/EVENT.CSV",
        "fs2-speed-with-sensors/SENSOR.CSV",
    ],
)
def test_a_file_that_is_not_a_track_is_one_line_naming_file_and_line(name):
    with pytest.raises(ParameterError) as error:
        read_track(DATA / name)
    message = str(error.value)
    assert "\n" not in message and message.startswith(f"{Path(name).name} line 1: ")


FS1_HEAD = (
    "time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,heading,cAcc,gpsFix,numSV\n,(deg),(deg),(m),,,,,,,,,,\n"
)


def test_warm_up_rows_without_a_fix_and_bad_rows_are_dropped_and_counted():
    rows = [
        "2024-01-01T10:00:00.00Z,37.1,-121.1,10.0,0,0,0,50,50,9,0,180,0,2",  # no fix
        "2024-01-01T10:00:00.20Z,37.1,-121.1,10.0,0,0,0,50,50,9,0,180,3,5",
        "2024-01-01T10:00:00.40Z,37.1,-121.1,x,0,0,0,50,50,9,0,180,3,5",  # not a number
        "2024-01-01T10:00:00.60Z,37.1,-121.1,10.0,0,0",  # cut short
        "2024-01-01T10:00:00.80Z,37.1,-121.1,11.0,0,0,0,50,50,9,0,180,3,5",
    ]
    track = track_from_text(FS1_HEAD + "\n".join(rows))
    assert (len(track), track.skipped_rows) == (2, 3)
    assert track.time.tolist() == pytest.approx([0.0, 0.6])


def test_negative_milliseconds_in_a_first_fs2_timestamp():
    assert parse_utc("2024-09-17T18:56:20.-002Z") == pytest.approx(
        parse_utc("2024-09-17T18:56:20.000Z") - 0.002
    )
    head = "$FLYS,1\n$COL,GNSS,time,lat,lon,hMSL,velN,velE,velD,hAcc,vAcc,sAcc,numSV\n$DATA\n"
    rows = (
        "$GNSS,2024-09-17T18:56:20.-002Z,41.4,-88.79,180,0,0,0,5,5,1,8\n"
        "$GNSS,2024-09-17T18:56:20.098Z,41.4,-88.79,180,0,0,0,5,5,1,8\n"
    )
    track = track_from_text(head + rows)
    assert track.time[1] == pytest.approx(0.1, abs=1e-6) and track.start_utc.microsecond == 998000


def test_no_freefall_and_a_gap_over_the_freefall_are_clear_results():
    quiet = find_events(read_track(DATA / "fs1-edge-cases/landgren-2019-05-18-12-19-30-no-freefall.CSV"))
    assert not quiet.freefall and quiet.exit_time is None and quiet.max_vertical_speed == pytest.approx(4.15)
    gap = find_events(read_track(DATA / "fs1-edge-cases/landgren-2019-05-18-12-45-20-gap-in-freefall.CSV"))
    assert not gap.freefall and "87 s gap" in gap.notes[0]
    assert speed_score(read_track(DATA / "fs1-edge-cases/test-data-05-warm-up.CSV"), quiet).score is None


def test_enu_round_trip_and_a_known_distance():
    lat, lon, h = geodetic_from_enu(
        np.array([1000.0, -250.0]), np.array([500.0, 3000.0]), np.array([4000.0, 0.0]), 37.8, -121.6, 10.0
    )
    east, north, up = enu_from_geodetic(lat, lon, h, 37.8, -121.6, 10.0)
    assert np.allclose([east, north, up], [[1000.0, -250.0], [500.0, 3000.0], [4000.0, 0.0]], atol=1e-6)
    # one minute of latitude at 45 deg: the meridian radius a(1 - e^2)/(1 - e^2 sin^2 45)^1.5 times the angle
    e2 = 1 / 298.257223563 * (2 - 1 / 298.257223563)
    arc = 6378137.0 * (1 - e2) / (1 - e2 / 2) ** 1.5 * np.radians(1 / 60)
    assert arc == pytest.approx(1852.20, abs=0.01)
    assert enu_from_geodetic(45.0 + 1 / 120, 0.0, 0.0, 45.0 - 1 / 120, 0.0)[1] == pytest.approx(arc, abs=1e-3)


def test_sensor_clock_is_tied_to_gnss_time_and_the_opening_peak_follows_the_deceleration():
    sensors = read_sensors(DATA / "fs2-speed-with-sensors/SENSOR.CSV")
    assert (len(sensors.imu_time), len(sensors.baro_time), len(sensors.mag_time)) == (29745, 22937, 23682)
    assert sensors.clock_residual < 0.005 and abs(sensors.clock_rate - 1.0) < 1e-5
    track = read_track(DATA / "fs2-speed-with-sensors/TRACK.CSV")
    events = find_events(track)
    time = sensors.on_track_clock(sensors.imu_time, track)
    near = (time > events.deploy_time - 10.0) & (time < events.deploy_time + 15.0)
    peak = np.argmax(np.where(near, sensors.specific_force, 0.0))
    assert 0.0 <= time[peak] - events.deploy_time <= 6.0
    assert sensors.specific_force[peak] == pytest.approx(6.6, abs=0.1)  # the data README's 6.6 g
    assert events.deploy_speed == pytest.approx(55.8, abs=1.0)


def test_positions_are_east_north_up_of_the_landing_point():
    track = read_track(DATA / "fs2-speed-with-sensors/TRACK.CSV")
    events = find_events(track)
    east, north, up = track_enu(track, events)
    at_landing = int(np.argmin(np.abs(track.time - events.landing_time)))
    assert (east[at_landing], north[at_landing]) == (
        pytest.approx(0.0, abs=1e-6),
        pytest.approx(0.0, abs=1e-6),
    )
    assert up[at_landing] == pytest.approx(track.hMSL[at_landing] - events.ground_elevation, abs=0.01)
    at_exit = int(np.argmin(np.abs(track.time - events.exit_time)))
    assert 0.5e3 < np.hypot(east[at_exit], north[at_exit]) < 10e3  # the exit is a few km from the landing
