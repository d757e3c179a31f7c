"""Speed scores (FlySight Viewer's rules) on the real logs, and wind from canopy turns."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import numpy as np
import pytest

from skydyn.logs import JumpEvents, Track, canopy_polar, estimate_wind, find_events, read_track, speed_score
from skydyn.logs.scoring import MAX_EXIT_HEIGHT

DATA = Path(__file__).parent / "data" / "flysight"


def _score(name):
    track = read_track(DATA / name)
    return speed_score(track, find_events(track))


def test_the_fs2_speed_jump_scores_what_ssscoring_reports():
    # SSScoring's README: 01-00-00:v2 (this TRACK.CSV) scores 472 km/h, maximum speed 475 km/h
    score = _score("fs2-speed-with-sensors/TRACK.CSV")
    assert score.valid and not score.reasons
    assert score.score * 3.6 == pytest.approx(472.0, abs=1.0)
    assert score.window_top == pytest.approx(4170.0, abs=5.0)  # the data README's exit of about 4 176 m
    assert score.window_bottom == pytest.approx(score.window_top - 2256.0)
    assert score.validation_top == pytest.approx(score.window_bottom + 1006.0)
    events = find_events(read_track(DATA / "fs2-speed-with-sensors/TRACK.CSV"))
    assert events.max_vertical_speed * 3.6 == pytest.approx(475.0, abs=1.0)


# score [m/s] as measured here; window and validity by the rules
SCORES = [
    ("fs1-speed/ciurana-2019-05-25-16-35-32.CSV", 103.61, True),
    ("fs1-speed/ciurana-2019-05-25-18-12-08.CSV", 103.72, True),
    ("fs1-speed/ciurana-2019-05-25-19-26-07.CSV", 93.49, True),
    ("fs1-speed/ciurana-2019-05-25-20-21-18.CSV", 103.45, True),
    ("fs1-speed/ciurana-2019-05-25-22-11-15.CSV", 99.85, True),
    ("fs1-speed/ciurana-2019-05-25-23-17-11.CSV", 107.53, True),
    ("fs1-speed/nik-2024-08-14-23-36.CSV", 145.54, True),
    ("fs1-edge-cases/test-data-06-exceeds-max-alt.CSV", 137.72, True),
]


@pytest.mark.parametrize(("name", "expected", "valid"), SCORES)
def test_scores_are_the_fastest_three_seconds_below_the_peak_speed(name, expected, valid):
    track = read_track(DATA / name)
    events = find_events(track)
    score = speed_score(track, events)
    assert score.score == pytest.approx(expected, abs=0.01)
    assert score.valid is valid
    # a 3-s mean cannot beat the fastest fix; at the peak of a speed run it is within 3 %
    assert 0.97 * events.max_vertical_speed < score.score <= events.max_vertical_speed


def test_exits_over_the_maximum_or_too_low_for_a_full_window_are_flagged_not_voided():
    high = _score("fs1-edge-cases/test-data-06-exceeds-max-alt.CSV")
    assert high.window_top > MAX_EXIT_HEIGHT and "over the maximum" in high.reasons[0]
    low = _score("fs1-speed/ciurana-2019-05-25-18-12-08.CSV")
    assert (
        low.window_top < 1707 + 2256 and low.window_bottom == 1707.0 and "window is short" in low.reasons[0]
    )


def test_a_log_whose_freefall_is_lost_in_a_gap_has_no_score():
    score = _score("fs1-edge-cases/test-data-07-BAD-ISC.CSV")
    events = find_events(read_track(DATA / "fs1-edge-cases/test-data-07-BAD-ISC.CSV"))
    assert score.score is None and not score.valid
    assert not events.freefall and "gap" in events.notes[0]


def test_a_constant_speed_fall_scores_its_speed_and_a_noisy_vacc_voids_it():
    time = np.arange(0.0, 60.0, 0.2)
    speed = np.where(time < 10.0, 0.0, 100.0)
    height = 4500.0 - np.concatenate(([0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * 0.2)))
    zeros = np.zeros_like(time)

    def track(v_acc):
        return Track(
            time=time, start_utc=dt.datetime(2026, 1, 1, tzinfo=dt.UTC), lat=zeros + 37.0, lon=zeros - 121.0,
            hMSL=height, velN=zeros, velE=zeros, velD=speed, hAcc=zeros + 2.0, vAcc=zeros + v_acc,
            sAcc=zeros + 0.3, numSV=zeros + 12,
        )  # fmt: skip

    events = JumpEvents(freefall=True, exit_time=10.0, exit_altitude=4500.0, ground_elevation=0.0)
    good = speed_score(track(1.0), events)
    assert good.score == pytest.approx(100.0, abs=1e-9) and good.valid
    bad = speed_score(track(3.3), events)  # 1.960 * sqrt(2) * 3.3 / 3 = 3.05 m/s
    assert not bad.valid and bad.max_score_error == pytest.approx(1.960 * np.sqrt(2) * 3.3 / 3)


def test_wind_and_airspeed_from_a_noisy_canopy_circle_and_the_trim_glide():
    rng = np.random.default_rng(3)
    time = np.arange(0.0, 120.0, 0.2)
    turn = (time >= 20.0) & (time < 44.0)  # one 360-degree turn in 24 s
    heading = np.where(turn, 2 * np.pi * (time - 20.0) / 24.0, 0.0)
    heading = np.where(time >= 44.0, 0.0, heading)
    wind = np.array([4.0, -3.0])  # east, north: 5 m/s blowing to 127 deg, from 307 deg
    east = wind[0] + 12.0 * np.sin(heading) + rng.normal(0, 0.2, time.size)
    north = wind[1] + 12.0 * np.cos(heading) + rng.normal(0, 0.2, time.size)
    down = np.full(time.size, 5.0)
    zeros = np.zeros_like(time)
    track = Track(
        time=time, start_utc=dt.datetime(2026, 1, 1, tzinfo=dt.UTC), lat=zeros + 37.0, lon=zeros - 121.0,
        hMSL=1000.0 - 5.0 * time, velN=north, velE=east, velD=down, hAcc=zeros + 2, vAcc=zeros + 2,
        sAcc=zeros + 0.2, numSV=zeros + 12,
    )  # fmt: skip
    events = JumpEvents(freefall=True, opening_time=0.0, landing_time=120.0)
    fit, turns = estimate_wind(track, events)
    assert len(turns) == 1 and fit is not None
    assert (fit.east, fit.north) == (pytest.approx(4.0, abs=0.1), pytest.approx(-3.0, abs=0.1))
    assert fit.airspeed == pytest.approx(12.0, abs=0.1) and fit.direction == pytest.approx(306.87, abs=1.5)
    polar = canopy_polar(track, events, fit)
    assert polar is not None and polar.wind_corrected
    assert polar.airspeed == pytest.approx(12.0, abs=0.2) and polar.glide_ratio == pytest.approx(
        2.4, abs=0.05
    )


def test_the_one_full_canopy_turn_of_a_byron_jump_gives_its_wind():
    track = read_track(DATA / "fs1-speed/ciurana-2019-05-25-16-35-32.CSV")
    events = find_events(track)
    wind, turns = estimate_wind(track, events)
    assert len(turns) == 1 and wind is not None
    # measured: 7.9 m/s from 276 deg, 11.1 m/s horizontal airspeed in a slow 40-s turn at 450 m;
    # the ground velocities lie within 1.0 m/s rms of the circle (sAcc is under 0.5 m/s: the rest
    # is the turn's changing bank and airspeed)
    assert wind.speed == pytest.approx(7.9, abs=0.05) and wind.direction == pytest.approx(276.0, abs=1.0)
    assert wind.airspeed == pytest.approx(11.1, abs=0.05) and wind.rms_residual < 1.05
    polar = canopy_polar(track, events, wind)
    assert polar is not None and polar.wind_corrected and 1.5 < polar.glide_ratio < 3.5


@pytest.mark.parametrize(("name", "expected", "valid"), SCORES)
def test_the_height_score_agrees_with_the_mean_doppler_speed(name, expected, valid):
    """SSScoring scores the mean of velD over 3 s; the rules, height lost over 3 s. The two are
    independent measurements (Doppler velocity, and position) of one speed."""
    track = read_track(DATA / name)
    events = find_events(track)
    score = speed_score(track, events)
    height = track.hMSL - events.ground_elevation
    inside = (
        (track.time >= events.exit_time)
        & (height >= score.window_bottom)
        & (track.time <= events.deploy_time)
    )
    t, v = track.time[inside], track.velD[inside]
    doppler = max(v[(t <= end) & (t >= end - 3.0)].mean() for end in t)
    assert doppler == pytest.approx(score.score, rel=0.007)  # measured: 0.03-0.6 %
