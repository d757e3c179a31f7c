"""Drag fits: a closed loop through a noisy synthetic log, and fit-then-predict on six real jumps.

The six FlySight 1 speed jumps (tests/data/flysight/fs1-speed, Byron CA, 2019-05-25, one jumper;
pr3d4t0r/SSScoring, BSD-3) each split into segments: the exit, the head-down run, the slowdown
and the belly fall before deployment.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from skydyn import Canopy, Jumper, Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.logs import (
    Track,
    drag_area_per_fix,
    find_events,
    fit_drag_area,
    fit_segments,
    flysight_text,
    read_track,
    track_from_text,
)

DATA = Path(__file__).parent / "data" / "flysight" / "fs1-speed"
BYRON = sorted(DATA.glob("ciurana-*.CSV"))
MASS = 80.0  # assumed: the fits give drag area over mass, and predictions need only that ratio
TRUE_DRAG_AREA, TRUE_MASS = 0.45, 90.0


@pytest.fixture(scope="module")
def simulated():
    """A belly jump from 4 000 m, a 25 m^2 main at 1 000 m, in still air over ground at 20 m."""
    scenario = Scenario(
        jumper=Jumper.from_drag_area(TRUE_MASS, TRUE_DRAG_AREA),
        canopies=(Canopy(area=25.0, deploy_altitude=1000.0),),
        exit_altitude=4000.0,
        ground_altitude=20.0,
        gravity=9.80665,
    )
    return simulate(scenario)


@pytest.mark.parametrize("version", [1, 2])
def test_closed_loop_fits_the_simulated_drag_area_within_its_uncertainty(simulated, version):
    z = []
    for seed in range(5):
        text = flysight_text(simulated, version=version, seed=seed, ground_velocity=(3.0, -4.0))
        track = track_from_text(text)
        events = find_events(track)
        before = 5.0  # the log starts 5 s before the exit
        assert events.exit_time - before == pytest.approx(0.0, abs=0.15)
        # the deceleration starts at line stretch, 0.5 s after the deployment; the 1-s slope
        # that finds it smears it by up to its half-width
        line_stretch = simulated.summary.deploy_time + 0.5
        assert events.deploy_time - before == pytest.approx(line_stretch, abs=0.5)
        assert events.ground_elevation == pytest.approx(20.0, abs=3 * 1.5)
        (fit,) = fit_segments(track, events, TRUE_MASS)  # one body position: one segment
        z.append((fit.drag_area - TRUE_DRAG_AREA) / fit.uncertainty)
        assert abs(z[-1]) < 3.0
        assert fit.uncertainty < 0.002 * TRUE_DRAG_AREA  # 0.2 %: the fit is sharp as well as right
    assert 0.05 < np.mean(np.square(z)) < 4.0  # the uncertainty is neither far too small nor too large


def test_per_fix_drag_area_of_a_noiseless_log_is_the_simulated_one(simulated):
    track = track_from_text(flysight_text(simulated, speed_noise=0.0, height_noise=0.0, position_noise=0.0))
    events = find_events(track)
    area = drag_area_per_fix(track, TRUE_MASS)
    fast = (track.time > events.exit_time + 5) & (track.time < events.deploy_time - 1)
    # the 1-s slope of a 5 Hz speed series and the 3-decimal heights leave about 0.3 %
    assert np.nanmax(np.abs(area[fast] / TRUE_DRAG_AREA - 1.0)) < 0.005


def test_a_fit_window_without_enough_fixes_is_one_line():
    track = read_track(BYRON[1])
    with pytest.raises(ParameterError, match=r"^fit window = .* needs at least 2 s and 8 fixes$"):
        fit_drag_area(track, MASS, 970.0, 970.5)


@pytest.fixture(scope="module")
def byron():
    jumps = []
    for path in BYRON:
        track = read_track(path)
        events = find_events(track)
        segments = fit_segments(track, events, MASS)
        jumps.append((path.name, track, events, segments, min(segments, key=lambda f: f.drag_area)))
    return jumps


def test_the_six_byron_jumps_fit_a_head_down_and_a_belly_drag_area(byron):
    head_down = np.array([jump[4].drag_area for jump in byron])
    belly = np.array([jump[3][-1].drag_area for jump in byron])
    assert all(len(jump[3]) == 4 for jump in byron)
    # five jumps head-down at 0.134-0.147 m^2; 19-26-07 (its score 93.5 m/s, the others 99.8-107.5)
    # never settles head-down: its run fits 0.184 m^2
    regular = np.array([not name.endswith("19-26-07.CSV") for name, *_ in byron])
    assert np.all((head_down[regular] > 0.13) & (head_down[regular] < 0.15))
    assert head_down[~regular][0] > 1.25 * np.median(head_down[regular])
    assert np.all((belly > 0.42) & (belly < 0.58))  # belly 5.3-7.4 times the head-down drag
    for _, _, events, segments, _ in byron:
        assert segments[-1].end <= events.deploy_time


def _fall(events, drag_area):
    scenario = Scenario(
        jumper=Jumper.from_drag_area(MASS, drag_area),
        canopies=(),
        exit_altitude=events.exit_altitude,
        ground_altitude=events.ground_elevation,
        gravity=9.80665,
    )
    return simulate(scenario)


def _logged_speed(track, events, height):
    fall = (track.time > events.exit_time) & (track.time < events.deploy_time)
    return float(np.interp(-height, -track.hMSL[fall], track.velD[fall]))


def test_fit_one_jump_then_predict_the_others(byron):
    """Fit 18-12-08; predict the other jumps' speeds at the bottom of their head-down run and of
    their belly fall, and their freefall time.

    skydyn's jumper has one drag area, so the prediction takes the head-down drag area from the
    exit to the bottom of the predicted jump's head-down band and the belly one from there to
    its deployment height (each a fall from the exit; the slowdown between is not modelled).
    """
    fitted = next(jump for jump in byron if jump[0].endswith("18-12-08.CSV"))
    head_down, belly = fitted[4].drag_area, fitted[3][-1].drag_area
    errors = {}
    for name, track, events, segments, run in byron:
        if name == fitted[0]:
            continue
        down, flat = _fall(events, head_down), _fall(events, belly)
        speed_run = np.interp(-run.bottom, -down.altitude, down.speed) - _logged_speed(
            track, events, run.bottom
        )
        bottom = segments[-1].bottom
        speed_belly = np.interp(-bottom, -flat.altitude, flat.speed) - _logged_speed(track, events, bottom)
        time = np.interp(-run.bottom, -down.altitude, down.time) + (
            np.interp(-events.deploy_altitude, -flat.altitude, flat.time)
            - np.interp(-run.bottom, -flat.altitude, flat.time)
        )
        errors[name[8:-4]] = (speed_run, speed_belly, time - events.freefall_time)
    regular = {k: v for k, v in errors.items() if k != "2019-05-25-19-26-07"}
    run, flat, time = np.array(list(regular.values())).T
    # the spread of the five regular jumps' head-down drag areas, 0.134-0.147 m^2 (+-4.6 %), is
    # +-2.3 % in speed, 2.4 m/s at 105 m/s; the model running head-down from the exit adds up to
    # about 2 m/s: 5 m/s
    assert np.all(np.abs(run) < 5.0)
    # belly drag areas of the regular jumps 0.496-0.578 m^2 (+-8 %) are +-4 % in speed, 2.2 m/s at
    # 55 m/s, and the belly fall before the opening does not quite reach its terminal speed: 6 m/s
    assert np.all(np.abs(flat) < 6.0)
    # the logged freefall times span 40.1-45.3 s, set by when the jumper slows down: 5.2 s
    assert np.all(np.abs(time) < 5.2)
    # the jump that never settled head-down is predicted 30 m/s too fast: the fit is the jumper's
    assert errors["2019-05-25-19-26-07"][0] > 25.0


def test_any_observed_series_fits_like_a_log(simulated):
    """The simulation's own series (time, height, speed every 0.05 s) as an observed table."""
    s = simulated.summary
    fall = simulated.time <= s.deploy_time
    series = Track.from_series(simulated.time[fall], simulated.altitude[fall], simulated.speed[fall])
    fit = fit_drag_area(series, TRUE_MASS, 2.0, s.deploy_time)
    # the fit integrates the same equation by RK4 on the same 0.05 s steps; only the density,
    # taken linear in time between steps, differs
    assert fit.drag_area == pytest.approx(TRUE_DRAG_AREA, rel=1e-5)
    assert fit.rms_residual < 1e-3
    with pytest.raises(ParameterError, match=r"^series times must increase"):
        Track.from_series([0.0, 0.0], [10.0, 9.0], [1.0, 2.0])


def test_steady_reading_is_the_drag_area_once_the_fall_is_near_terminal(simulated):
    track = track_from_text(flysight_text(simulated, speed_noise=0.0, height_noise=0.0, position_noise=0.0))
    events = find_events(track)
    steady = drag_area_per_fix(track, TRUE_MASS, steady=True)
    late = (track.time > events.exit_time + 25) & (track.time < events.deploy_time - 1)
    # near terminal speed in thickening air the jumper slows by about 0.15 m/s^2: the steady
    # reading 2 m g/(rho v^2) is low by a/(g - a), a the simulated (downward) acceleration
    a = np.interp(track.time[late] - 5.0, simulated.time, simulated.acceleration)
    assert np.all(a < 0) and np.all(a > -0.25)
    assert np.allclose(steady[late] / TRUE_DRAG_AREA - 1.0, a / (9.80665 - a), atol=0.002)
