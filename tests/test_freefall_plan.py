"""A lifting jumper's freefall flight plan: a heading from exit and up to two turns at heights above
the ground, each ending a segment (the ``EV_LEVEL`` event) as a landing pattern's legs do.

- above a turn's height the jumper flies the heading before it, exactly (calm air, its lift has no
  component across that heading); below, it settles on the next;
- each turn height is a sample of the series, to the event locator's tolerance;
- RK4 keeps its fourth order through the turns, and agrees with DOP853;
- a jumper without lift has no plan; bad plans and their spec text raise one line.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from skydyn import Canopy, Jumper, Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.cli import main
from skydyn.models.flight import Aircraft, Steering
from skydyn.models.polar import GlidePolar
from skydyn.spec import JumpSpec
from skydyn.spec.flight import parse_freefall_plan

#: The Aura 5 wingsuit (hartmandrector/polar, MIT; FLIGHT-REFERENCE.md §2).
AURA_5 = GlidePolar(drag_min=0.1014, k=0.4021, lift_at_drag_min=0.0790, lift_range=(0.0007, 0.9501))
TURNS = ((2500.0, 0.0), (1600.0, 270.0))


def _wingsuit(turns=TURNS, jumper=None, ground=0.0):
    return Scenario(
        jumper=jumper or Jumper.flying(77.5, 2.0, AURA_5, 0.45),
        canopies=(Canopy(area=20.0, drag_coefficient=1.0, deploy_altitude=ground + 1000.0),),
        exit_altitude=ground + 4000.0,
        ground_altitude=ground,
        aircraft=Aircraft(40.0, 90.0),
        steering=Steering(mode="heading", freefall_heading=90.0, freefall_turns=turns),
    )


def _track(result, mask):
    return np.degrees(np.arctan2(result.east_speed[mask], result.north_speed[mask])) % 360.0


@pytest.mark.parametrize("ground", [0.0, 1500.0])
def test_the_jumper_flies_each_legs_heading_and_turns_at_its_height(ground):
    r = simulate(_wingsuit(ground=ground), dt=0.05)
    height = r.altitude - ground
    first = height > TURNS[0][0]
    # East until the first turn, to rounding (sin and cos of 90 degrees: 6e-17 relative).
    assert np.all(np.abs(r.north_speed[first]) < 1e-12 * r.east_speed[first])
    assert np.all(r.east_speed[first] > 0.0)
    # Each turn height is a sample of the series: the segment ends there.
    for turn, _ in TURNS:
        assert np.min(np.abs(height - turn)) < 1e-6
    # Settled on each leg's heading before the next turn (the last 100 m of the leg).
    second = (height < TURNS[0][0] - 0.0) & (height > TURNS[1][0] + 100.0) & (height < TURNS[1][0] + 200.0)
    third = (height < TURNS[1][0] - 500.0) & (height > 1000.0)
    assert np.all(np.abs((_track(r, second) + 180.0) % 360.0 - 180.0) < 1.0)
    assert np.all(np.abs(_track(r, third) - 270.0) < 1.0)


def test_a_plan_of_no_turns_and_a_jumper_without_lift_hold_one_heading():
    straight = simulate(_wingsuit(turns=())).summary
    assert abs(straight.opening_north) < 1e-9 and straight.opening_east > 1000.0
    belly = Jumper(mass=85.0)
    planned = simulate(_wingsuit(jumper=belly)).summary
    plain = simulate(_wingsuit(turns=(), jumper=belly)).summary
    assert planned == plain  # nothing to steer: the turns do nothing, bit for bit


def test_rk4_keeps_its_order_through_the_turns_and_agrees_with_dop853():
    reference = simulate(_wingsuit(), method="dop853", rtol=1e-12, atol=1e-10).summary
    errors = []
    steps = (0.2, 0.1, 0.05)
    for dt in steps:
        s = simulate(_wingsuit(), dt=dt).summary
        errors.append(
            math.hypot(s.opening_east - reference.opening_east, s.opening_north - reference.opening_north)
        )
    order = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert order > 3.5, (errors, order)
    fine = simulate(_wingsuit(), dt=0.01).summary
    assert fine.deploy_time == pytest.approx(reference.deploy_time, abs=1e-6)
    assert (
        math.hypot(fine.opening_east - reference.opening_east, fine.opening_north - reference.opening_north)
        < 1e-3
    )


@pytest.mark.parametrize(
    ("turns", "message"),
    [
        (
            ((2000.0, 0.0), (2500.0, 90.0)),
            "freefall turn 2 height = 2500 m is outside the valid range (0, 2000) m",
        ),
        (((0.0, 0.0),), "freefall turn 1 height = 0 m is outside the valid range (0, 50000] m"),
        (((2000.0, 400.0),), "freefall turn 1 heading = 400 deg is outside the valid range [0, 360] deg"),
        (
            ((3000.0, 0.0), (2000.0, 90.0), (1000.0, 180.0)),
            "freefall turns = 3 turns is outside the valid range [0, 2]",
        ),
        ((3000.0, 0.0), "is not a sequence of (height above ground [m], heading [deg]) pairs"),
    ],
)
def test_bad_plans_raise_one_line(turns, message):
    with pytest.raises(ParameterError) as error:
        Steering(freefall_turns=turns)
    assert message in str(error.value) and "\n" not in str(error.value)


def test_the_spec_reads_a_plan_with_units_and_refuses_it_without_lift():
    plan = parse_freefall_plan("9000ft 90, 2km 0.5rad")
    assert np.asarray(plan) == pytest.approx(np.array([[9000 * 0.3048, 90.0], [2000.0, math.degrees(0.5)]]))
    with pytest.raises(ParameterError, match=r"freefall_plan turn 2 = '2000' is not 'HEIGHT HEADING'"):
        parse_freefall_plan("3000 90, 2000")
    spec = JumpSpec(jumper_lift_coefficient=0.45, freefall_heading=90.0, freefall_plan="2500 0, 1600 270")
    assert spec.to_scenario().steering.freefall_turns == TURNS


def test_the_cli_flies_the_plan_and_refuses_it_for_a_jumper_without_lift(capsys):
    argv = [
        "simulate",
        "--jumper",
        "wingsuit",
        "--deploy-altitude",
        "4000ft",
        "--aircraft-speed",
        "80kt",
        "--jump-run",
        "90",
        "--json",
    ]
    assert main([*argv, "--freefall-heading", "90", "--freefall-plan", "9000ft 0, 6000ft 270"]) == 0
    planned = json.loads(capsys.readouterr().out)
    assert main([*argv, "--freefall-heading", "90"]) == 0
    straight = json.loads(capsys.readouterr().out)
    assert planned["opening_north"] > 500.0 and abs(straight["opening_north"]) < 1e-9
    assert main(["simulate", "--freefall-plan", "9000ft 0"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--freefall-plan" in err and "only a jumper with lift" in err and len(err.splitlines()) == 1


@pytest.mark.parametrize(
    ("plan", "message"),
    [
        (
            "14000ft 0",
            "freefall_plan height[1] = 14000 ft above ground is outside the valid range (4000, 13500) ft",
        ),
        (
            "9000ft 0, 3000ft 90",
            "freefall_plan height[2] = 3000 ft above ground is outside the valid range (4000, 13500)",
        ),
    ],
)
def test_a_turn_outside_the_freefall_is_refused_in_the_users_units(plan, message, capsys):
    argv = ["simulate", "--jumper", "wingsuit", "--deploy-altitude", "4000ft", "--exit-altitude", "13500ft"]
    assert main([*argv, "--units", "imperial", "--freefall-plan", plan]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1


def test_the_summary_says_the_plan_it_flew(capsys):
    argv = ["simulate", "--jumper", "wingsuit", "--deploy-altitude", "4000ft", "--aircraft-speed", "80kt"]
    assert (
        main(
            [
                *argv,
                "--jump-run",
                "90",
                "--freefall-plan",
                "9000 ft 270, 6000 ft 180 deg",
                "--units",
                "imperial",
            ]
        )
        == 0
    )
    text = " ".join(capsys.readouterr().out.split())
    assert "freefall flight 090° from exit, 270° below 9000 ft, 180° below 6000 ft (above the ground)" in text


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "3000 90, 4000 0",
            "freefall_plan height[2] = 4000 m above ground is outside the valid range (0, 3000) m",
        ),
        ("3000 400", "freefall_plan heading[1] = 400 deg is outside the valid range [0, 360] deg"),
        ("3000 0, 2000 90, 1000 180", "has 3 turns: outside the valid range [1, 2] turns"),
    ],
)
def test_the_spec_names_its_own_field_in_a_bad_plan(text, message):
    with pytest.raises(ParameterError) as error:
        parse_freefall_plan(text)
    assert message in str(error.value) and "\n" not in str(error.value)


def test_a_reversal_turns_left_whichever_way_the_jump_points():
    # A turn onto the heading dead behind: its side is the rule's (left), not rounding's, so the
    # jump rotated by any angle is the same jump rotated.
    def opening(run):
        scenario = Scenario(
            jumper=Jumper.flying(77.5, 2.0, AURA_5, 0.45),
            canopies=(Canopy(area=20.0, drag_coefficient=1.0, deploy_altitude=1000.0),),
            exit_altitude=4000.0,
            aircraft=Aircraft(40.0, run),
            steering=Steering(
                mode="heading", freefall_heading=run, freefall_turns=((3000.0, (run + 180.0) % 360.0),)
            ),
        )
        s = simulate(scenario).summary
        d = (math.sin(math.radians(run)), math.cos(math.radians(run)))
        return s.opening_east * d[0] + s.opening_north * d[1], s.opening_east * d[1] - s.opening_north * d[0]

    first = opening(0.0)
    assert first[1] < -100.0  # across the run [m], > 0 to its right: the turn's circle lies left
    for run in (45.0, 90.0, 180.0, 270.0, 333.3):
        assert opening(run) == pytest.approx(first, abs=1e-6)
