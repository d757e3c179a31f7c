"""A body that changes position: the drag schedule against closed forms, DOP853, and a real log.

- a step schedule in constant-density air is the closed-form fall with a drag area that changes
  at the row (tanh from rest, then the approach to the new terminal speed);
- a linear schedule: RK4 against DOP853, and RK4's fourth order through the rows' kinks;
- a height schedule switches at its height (the row is an event);
- the schedule ``skydyn log fit`` writes reproduces a speed jump's freefall better than its one
  drag area.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from skydyn import ConstantDensity, Jumper, Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.cli import main
from skydyn.io.scenario_file import load_scenario
from skydyn.logs import read_track
from skydyn.logs.events import find_events
from skydyn.models.schedule import DragSchedule
from skydyn.spec import JumpSpec
from skydyn.spec.flight import parse_drag_schedule

G, MASS, RHO = 9.81, 80.0, 1.225
BYRON = Path(__file__).parent / "data" / "flysight" / "fs1-speed" / "ciurana-2019-05-25-18-12-08.CSV"


def _fall(schedule, t_max=40.0, **options):
    jumper = dataclasses.replace(Jumper.from_drag_area(MASS, 0.5), drag_schedule=schedule)
    scenario = Scenario(
        jumper=jumper, canopies=(), exit_altitude=8000.0, atmosphere=ConstantDensity(RHO), gravity=G
    )
    return simulate(scenario, t_max=t_max, **options)


def _terminal(area):
    return math.sqrt(2 * MASS * G / (RHO * area))


def test_a_step_schedule_is_the_closed_form_fall_with_a_change_of_drag():
    # 0.5 m^2 to 12 s, then 0.15 m^2 (a dive to head-down): from rest v = V1 tanh(g t / V1); after
    # the switch, below the new terminal speed V2, v = V2 tanh(g (t - 12) / V2 + atanh(v1 / V2)).
    r = _fall(DragSchedule("time", ((0.0, 0.5), (12.0, 0.15)), "step"))
    v1, v2 = _terminal(0.5), _terminal(0.15)
    at_switch = v1 * math.tanh(G * 12.0 / v1)
    expected = np.where(
        r.time <= 12.0,
        v1 * np.tanh(G * r.time / v1),
        v2 * np.tanh(G * (r.time - 12.0) / v2 + math.atanh(at_switch / v2)),
    )
    np.testing.assert_allclose(r.speed, expected, rtol=1e-8)
    assert 12.0 in r.time  # the row is stepped to exactly


def _linear(dt, method="rk4"):
    schedule = DragSchedule("time", ((3.0, 0.5), (9.0, 0.14), (25.0, 0.14), (31.0, 0.45)))
    s = _fall(schedule, t_max=35.0, dt=dt, method=method, rtol=1e-12, atol=1e-10).summary
    return s.final_altitude, s.final_speed


def test_a_linear_schedule_keeps_rk4s_order_and_agrees_with_dop853():
    reference = _linear(0.01, "dop853")
    errors = [abs(_linear(dt)[0] - reference[0]) for dt in (0.4, 0.2, 0.1)]
    order = np.polyfit(np.log([0.4, 0.2, 0.1]), np.log(errors), 1)[0]
    assert order > 3.5, (errors, order)
    assert _linear(0.05)[0] == pytest.approx(reference[0], abs=1e-4)


def test_a_height_schedule_changes_the_drag_at_its_height():
    r = _fall(DragSchedule("height", ((8000.0, 0.5), (7000.0, 0.15)), "step"))
    k = int(np.argmin(abs(r.altitude - 7000.0)))
    assert abs(r.altitude[k] - 7000.0) < 1e-6  # an output point on the row
    assert r.drag_area[k + 1] == pytest.approx(0.15, rel=1e-12) and r.drag_area[k - 1] == pytest.approx(0.5)


def test_schedules_are_read_from_text_with_units_and_refused_when_malformed():
    schedule = parse_drag_schedule("height step: 10000ft 5ft^2, 5000ft 1.5ft^2")
    assert schedule.by == "height" and schedule.transition == "step"
    assert schedule.rows[0] == pytest.approx((3048.0, 5 * 0.3048**2))
    spec = JumpSpec(drag_schedule="time: 0 0.5, 8s 0.14")
    assert spec.to_scenario().jumper.drag_schedule.rows == ((0.0, 0.5), (8.0, 0.14))
    for text, match in (
        ("time 5 0.4", "is not a schedule"),
        ("time: 5 0.4, 3 0.2", r"time\[1\] = 3 s is out of order"),
        ("pace: 5 0.4", "is not a schedule"),
        ("time: 5 0.4 1", "is not 'TIME_OR_HEIGHT DRAG_AREA'"),
        ("time: 5 -0.4", r"drag area\[0\]"),
    ):
        with pytest.raises(ParameterError, match=match):
            parse_drag_schedule(text)


def test_the_fitted_schedule_reproduces_a_speed_jump_better_than_one_drag_area(tmp_path):
    # The Byron speed jump: head-down at 105.6 m/s, then belly. Its one calibrated drag area falls
    # at 84 m/s at most; the schedule of its fitted segments reaches the log's speeds.
    path = tmp_path / "byron.toml"
    assert main(["log", "fit", str(BYRON), "--out", str(path)]) == 0
    spec = load_scenario(path).spec()
    track = read_track(BYRON)
    events = find_events(track)
    logged = events.max_vertical_speed
    scheduled = spec.simulate().summary
    single = spec.replace(drag_schedule=None).simulate().summary
    assert abs(scheduled.max_speed - logged) < 0.5 * abs(single.max_speed - logged)
    assert scheduled.max_speed == pytest.approx(logged, rel=0.1)
    assert scheduled.freefall_time == pytest.approx(events.freefall_time, abs=2.0)


def test_stratos_falls_its_260_s_with_a_second_drag_area_below_the_peak():
    # One calibrated drag area (0.594 m^2) ends the freefall 28 s short; with the schedule the
    # area stays above the peak (the maximum speed unchanged) and grows below it to 0.786 m^2.
    from skydyn.studies.validation.data import STRATOS_MAX_SPEED
    from skydyn.studies.validation.stratos_positions import stratos_positions

    positions = stratos_positions()
    s = positions.result.summary
    assert s.max_speed == pytest.approx(STRATOS_MAX_SPEED, rel=1e-9)
    assert s.final_time == pytest.approx(260.0, abs=0.01)
    assert positions.below == pytest.approx(0.786, abs=0.005) and positions.below > positions.above


def _coth_fall(v0, area, t):
    """Speed [m/s] t [s] after falling at v0 above the terminal speed of ``area``, constant density."""
    vt = _terminal(area)
    return vt / np.tanh(G * t / vt + math.atanh(vt / v0))


def test_a_speed_schedule_switches_at_its_speed_speeding_up_and_slowing_down():
    # Speeding up: 0.5 m^2 until 40 m/s, then 0.15 m^2 (tanh from rest, then toward 84 m/s).
    r = _fall(DragSchedule("speed", ((30.0, 0.5), (40.0, 0.15)), "step"), t_max=30.0)
    v1, v2 = _terminal(0.5), _terminal(0.15)
    t1 = v1 / G * math.atanh(40.0 / v1)
    (hit,) = [e.time for e in r.events if e.name == "speed" and abs(e.state[1] - 40.0) < 1e-6]
    assert hit == pytest.approx(t1, rel=1e-9)
    expected = np.where(
        r.time <= t1,
        v1 * np.tanh(G * r.time / v1),
        v2 * np.tanh(G * (r.time - t1) / v2 + math.atanh(40.0 / v2)),
    )
    np.testing.assert_allclose(r.speed, expected, rtol=1e-8)
    # Slowing down from 60 m/s: 0.6 m^2 above 50 m/s, 0.8 m^2 below (coth toward 46.2, then 40.0 m/s).
    jumper = dataclasses.replace(
        Jumper.from_drag_area(MASS, 0.5),
        drag_schedule=DragSchedule("speed", ((40.0, 0.8), (50.0, 0.6)), "step"),
    )
    scenario = Scenario(
        jumper=jumper,
        canopies=(),
        exit_altitude=8000.0,
        exit_speed=60.0,
        atmosphere=ConstantDensity(RHO),
        gravity=G,
    )
    r = simulate(scenario, t_max=30.0, dt=0.01)  # a steeper deceleration: a finer step
    vt = _terminal(0.6)
    t2 = vt / G * (math.atanh(vt / 50.0) - math.atanh(vt / 60.0))
    (hit,) = [e.time for e in r.events if e.name == "speed"]
    assert hit == pytest.approx(t2, rel=1e-9)
    expected = np.where(r.time <= t2, _coth_fall(60.0, 0.6, r.time), _coth_fall(50.0, 0.8, r.time - t2))
    np.testing.assert_allclose(r.speed, expected, rtol=1e-8)
