"""Openings against measured ones: a FlySight 2 hard opening and the Red Bull Stratos main."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from skydyn import Canopy, Jumper, Scenario, TimeTrigger, simulate
from skydyn.constants import STANDARD_GRAVITY
from skydyn.models.atmosphere import US1976
from skydyn.models.filling import filling_law
from skydyn.studies.validation.stratos import stratos_case, stratos_scenario

DATA = Path(__file__).parent / "data" / "flysight-opening"
FT2 = 0.3048**2


def _fs2():
    """(IMU time [GPS s of week], specific force [g]) and (GNSS time, speed [m/s], altitude [m])."""
    imu, clock = [], []
    for line in (DATA / "SENSOR.CSV").read_text().splitlines():
        fields = line.split(",")
        if fields[0] == "$IMU":
            imu.append([float(fields[1]), *map(float, fields[5:8])])
        elif fields[0] == "$TIME":
            clock.append(float(fields[2]) - float(fields[1]))
    assert np.ptp(clock) == 0.0  # one offset from the sensor clock to GPS time over the window
    imu_array = np.array(imu)
    force = np.linalg.norm(imu_array[:, 1:], axis=1)  # ax, ay, az in g: the specific force
    tracks = []
    for line in (DATA / "TRACK.CSV").read_text().splitlines():
        if line.startswith("$GNSS,"):
            f = line.split(",")
            hh, mm, ss = f[1][11:-1].split(":")
            # 2024-09-17 is a Tuesday: GPS time of week starts Sunday 00:00 (UTC, as the firmware sets)
            tow = 2 * 86400 + int(hh) * 3600 + int(mm) * 60 + float(ss)
            tracks.append([tow, math.hypot(float(f[5]), float(f[6]), float(f[7])), float(f[4])])
    return imu_array[:, 0] + clock[0], force, np.array(tracks)


def _deceleration_start(t_peak, track):
    """The GNSS fix of the highest speed in the second before the peak: the deceleration starts."""
    before = (track[:, 0] > t_peak - 1.0) & (track[:, 0] <= t_peak)
    return int(np.flatnonzero(before)[np.argmax(track[before, 1])])


def test_the_flysight_2_log_holds_a_6_6_g_opening_within_half_a_second_at_55_8_m_s():
    t, force, track = _fs2()
    k = int(np.argmax(force))
    start = _deceleration_start(t[k], track)
    assert force[k] == pytest.approx(6.6, abs=0.05)
    assert 0.0 < t[k] - track[start, 0] < 0.5
    assert track[start, 1] == pytest.approx(55.8, abs=0.05)
    assert track[start, 2] == pytest.approx(1113.6, abs=0.1)  # m MSL


def _fs2_model(mass=85.0, size=170.0):
    """An estimated jumper for the log: 85 kg on a 170 ft^2 ram-air main (assumptions), at terminal
    speed 55.8 m/s at 1113.6 m MSL (U.S. Standard Atmosphere), the lines stretching there."""
    speed, altitude = 55.8, 1113.6
    rho = US1976().density(altitude)
    jumper = Jumper.from_drag_area(mass, 2 * mass * STANDARD_GRAVITY / (rho * speed**2))
    area = size * FT2
    canopy = Canopy(
        area=area,
        drag_coefficient=1.5,
        trigger=TimeTrigger(0.0),
        line_stretch_time=0.0,
        inflation=filling_law("ram-air", area),
    )
    scenario = Scenario(
        jumper=jumper, canopies=(canopy,), exit_altitude=altitude, exit_speed=speed, ground_altitude=200.0
    )
    return simulate(scenario, t_max=20.0)


def test_the_model_opens_the_flysight_jumper_softer_than_his_hard_opening_within_a_third():
    t, force, track = _fs2()
    k = int(np.argmax(force))
    # The 6.6 g is one sample of the 13 Hz IMU at the snatch; the inflation's plateau, averaged
    # over three samples (0.23 s), peaks at 4.5 g.
    plateau = np.convolve(force, np.ones(3) / 3, mode="same")
    assert plateau.max() == pytest.approx(4.50, abs=0.01)
    result = _fs2_model()
    (opening,) = result.openings()
    snatch_g = opening.snatch_force / (85.0 * STANDARD_GRAVITY)
    assert opening.peak_load_factor == pytest.approx(3.16, abs=0.01)
    assert 0.6 < opening.peak_load_factor / plateau.max() < 1.0  # 0.70
    assert 0.4 < snatch_g / force[k] < 1.0  # 3.2 g of 6.6 g
    # The speed: 55.8 m/s down to 30 m/s in 1.6 s measured, 2.2 s in the model.
    start = _deceleration_start(t[k], track)
    measured = (
        track[np.flatnonzero((track[:, 0] > track[start, 0]) & (track[:, 1] < 30.0))[0], 0] - track[start, 0]
    )
    modelled = result.time[np.flatnonzero(result.speed < 30.0)[0]]
    assert measured == pytest.approx(1.6, abs=0.05)
    assert 1.0 < modelled / measured < 1.5


def test_the_stratos_main_opens_at_the_measured_3_2_to_3_5_g():
    # Red Bull Stratos: 3.21 / 3.49 / 3.27 g on a 270 ft^2 main at 118 kg (secondary source).
    case = stratos_case()
    scenario = stratos_scenario(case.drag_area)
    main = scenario.canopies[0]
    old = simulate(scenario).openings()[0]
    ram_air = dataclasses.replace(main, inflation=filling_law("ram-air", main.area))
    new = simulate(dataclasses.replace(scenario, canopies=(ram_air,))).openings()[0]
    assert old.peak_load_factor > 10.0  # the paper's tau = 0.8 s
    assert new.peak_load_factor == pytest.approx(3.35, abs=0.2)  # 3.19 g
