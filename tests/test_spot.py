"""Spotting: exit intervals against their closed form, the throw, Galilean shifts of the exit, the
green and red lights, groups that cannot reach the target, and ``skydyn spot``'s inputs."""

from __future__ import annotations

import dataclasses
import json
import math
import re
from pathlib import Path

import pytest

from skydyn import Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.cli import main
from skydyn.constants import FOOT
from skydyn.models.atmosphere import get_atmosphere
from skydyn.models.flight import Steering
from skydyn.models.polar import steady_glide
from skydyn.models.wind import CALM, WindProfile
from skydyn.studies.spotting import (
    GROUP_KINDS,
    GROUP_SEPARATION,
    SOLO_SEPARATION,
    Group,
    parse_load,
    plan_spot,
)
from skydyn.studies.spotting.flights import GRAVITY, aircraft_on_track, pattern_turns, unit

WINDS_ALOFT = Path(__file__).parent / "data" / "winds-aloft" / "FBUS31-2026-01-31-excerpt.txt"
EXIT = 13500 * FOOT
KNOT = 1852.0 / 3600.0


def _forward_speed(kind_name: str, altitude: float) -> float:
    """The main's steady forward airspeed at ``altitude`` from the closed-form glide [m/s]."""
    kind = GROUP_KINDS[kind_name]
    main = kind.canopies(0.0)[-1]
    rho = float(get_atmosphere("us1976").density(altitude))
    return steady_glide(kind.jumper.mass * GRAVITY, rho, main.lift_area, main.drag_area).forward_speed


def _kind_jump(kind, aircraft, steering, wind=CALM, exit_position=(0.0, 0.0)):
    """The summary of one jump of a group kind from ``exit_position``, target at the origin."""
    return simulate(
        Scenario(
            jumper=kind.jumper,
            canopies=kind.canopies(0.0),
            exit_altitude=EXIT,
            gravity=GRAVITY,
            wind=wind,
            aircraft=aircraft,
            steering=steering,
            exit_position=exit_position,
            target=(0.0, 0.0),
        )
    ).summary


@pytest.mark.parametrize("count", [1, 3])
def test_exit_interval_is_separation_over_relative_ground_speed(count):
    # A uniform 10 m/s wind from the west and a run into it: V = airspeed - 10, and the canopy
    # before flies along the run at its forward airspeed less 10 m/s.
    wind = WindProfile.constant(10.0, 270.0)
    load = (Group(GROUP_KINDS["belly"], count),) * 3
    plan = plan_spot(load, wind, exit_altitude=EXIT, aircraft_speed=80 * KNOT, jump_run=270.0)
    assert plan.ground_speed == pytest.approx(80 * KNOT - 10.0, rel=1e-12)
    canopy = _forward_speed("belly", plan.groups[0].flight.opening_altitude) - 10.0
    separation = SOLO_SEPARATION if count == 1 else GROUP_SEPARATION
    expected = separation / (plan.ground_speed - canopy)
    for spot in plan.groups[1:]:
        assert spot.interval == pytest.approx(expected, rel=1e-9)
        assert spot.relative_speed == pytest.approx(plan.ground_speed - canopy, rel=1e-12)
        assert spot.separation == separation
    # Exit points are ground speed times the interval apart along the run (Skratch's rule).
    gaps = [b.exit_distance - a.exit_distance for a, b in zip(plan.groups, plan.groups[1:], strict=False)]
    assert gaps == pytest.approx([plan.ground_speed * expected] * 2, rel=1e-9)


@pytest.mark.parametrize(("upper", "code"), [(15.0, "low_relative_speed"), (25.0, "no_usable_separation")])
def test_low_and_unusable_relative_speed_are_flagged(upper, code):
    # A strong headwind at exit over a light one at opening: the aircraft barely outruns the canopy
    # before it (in a uniform wind the relative speed is the two airspeeds' difference).
    wind = WindProfile.from_reports([0.0, 1000.0, 3500.0], [2.0, 2.0, upper], [0.0, 0.0, 0.0])
    plan = plan_spot(
        parse_load("belly:1,belly:1"), wind, exit_altitude=EXIT, aircraft_speed=31.0, jump_run=0.0
    )
    speed = plan.groups[1].relative_speed
    assert speed is not None
    codes = [w.code for w in plan.warnings]
    assert ("no_usable_separation" in codes) == (speed <= 5.0)
    assert ("low_relative_speed" in codes) == (5.0 < speed < 15.0)
    assert code in codes
    canopy = _forward_speed("belly", plan.groups[0].flight.opening_altitude) - 2.0
    assert speed == pytest.approx(31.0 - upper - canopy, rel=1e-9)


def test_calm_opening_is_below_the_exit_plus_the_throw():
    plan = plan_spot(parse_load("belly:1"), CALM, exit_altitude=EXIT, aircraft_speed=80 * KNOT, jump_run=90.0)
    spot = plan.groups[0]
    east, north = spot.flight.opening
    assert abs(north) < 1e-9  # straight along the run (east), nothing across it
    throw = east
    # The same jump simulated on its own opens at the same point.
    kind = GROUP_KINDS["belly"]
    aircraft, _ = aircraft_on_track(80 * KNOT, 90.0, (0.0, 0.0))
    alone = _kind_jump(kind, aircraft, Steering(mode="heading", heading=90.0))
    assert alone.opening_east == pytest.approx(throw, rel=1e-12)
    assert alone.opening_north == pytest.approx(0.0, abs=1e-9)
    # The field's estimates: 150 m below 120 kt (HALO/HARP training), 4 s of ground speed
    # (sf-jumprun, 165 m at 80 kt). An isotropic-drag belly flyer carries its throw longer: 356 m,
    # 8.7 s of ground speed, the e-folding time of the air-relative speed measured on belly flyers
    # (6-8 s, FLIGHT-REFERENCE.md section 1) plus the slower decay before the fall rate builds.
    assert 150.0 < throw < 10.0 * 80 * KNOT
    assert throw / (80 * KNOT) == pytest.approx(8.7, abs=0.1)
    # The opening point is the exit point plus the throw.
    assert spot.opening_point[0] - spot.exit_point[0] == pytest.approx(throw, rel=1e-12)


@pytest.mark.parametrize(
    "wind",
    [
        WindProfile.constant(12.0, 250.0),
        WindProfile.from_reports([0, 1500, 4000], [3, 9, 18], [200, 240, 280]),
    ],
)
def test_shifting_the_exit_along_the_run_shifts_every_point_by_the_same_vector(wind):
    kind = GROUP_KINDS["freefly"]
    aircraft, _ = aircraft_on_track(40.0, 260.0, wind.at(EXIT))
    d = unit(260.0)

    def jump(s):
        return _kind_jump(kind, aircraft, Steering(mode="heading", heading=30.0), wind, (s * d[0], s * d[1]))

    base, moved = jump(0.0), jump(1234.5)
    for name, axis in (("opening", 0), ("landing", 1)):
        for k, direction in enumerate(("east", "north")):
            shift = getattr(moved, f"{name}_{direction}") - getattr(base, f"{name}_{direction}")
            assert shift == pytest.approx(1234.5 * d[k], abs=1e-6), (name, axis)


def test_green_and_red_lights_bracket_the_exits():
    wind = WindProfile.from_reports([0, 1500, 4500], [4, 9, 16], [230, 250, 265])
    plan = plan_spot(parse_load("belly:4,freefly:2,belly:1,student:1,tandem:1"), wind, exit_altitude=EXIT)
    assert plan.green_light is not None and plan.red_light is not None
    assert plan.green_light < plan.red_light
    assert plan.groups[0].exit_distance == pytest.approx(plan.green_light, abs=1e-9)
    margins = []
    for spot in plan.groups:
        assert spot.window is not None
        assert spot.window[0] <= plan.green_light + 1e-9 and plan.red_light <= spot.window[1] + 1e-9
        if spot.exit_distance <= plan.red_light:
            assert spot.reaches and spot.reach_margin >= plan.margin - 1e-6
        margins.append(spot.flight.reach_margin(_target_from_opening(plan, plan.green_light, spot)))
    # At the green light the group that sets it reaches with the margin exactly, none with less.
    assert min(margins) == pytest.approx(plan.margin, abs=1e-6)


def _target_from_opening(plan, distance, spot):
    e, n = plan.point(distance)
    return -e - spot.flight.opening[0], -n - spot.flight.opening[1]


def test_a_group_that_cannot_reach_the_target_is_reported():
    # A wingsuit holding one heading 90 deg off the run for three minutes opens kilometres away.
    straight = dataclasses.replace(GROUP_KINDS["wingsuit"], pattern=False, heading_offset=90.0)
    load = (Group(GROUP_KINDS["belly"], 2), Group(straight))
    plan = plan_spot(load, WindProfile.constant(8.0, 270.0), exit_altitude=EXIT)
    assert [s.group.kind.name for s in plan.groups] == ["belly", "wingsuit"]
    wingsuit = plan.groups[1]
    assert wingsuit.window is None and not wingsuit.reaches and wingsuit.reach_margin < 0.0
    assert [(w.code, w.group) for w in plan.warnings if w.code == "unreachable"] == [("unreachable", 1)]
    assert plan.green_light == pytest.approx(plan.groups[0].window[0])


def test_the_default_jump_run_is_into_the_upper_winds():
    wind = WindProfile.constant(15.0, 235.0)
    plan = plan_spot(parse_load("belly:1"), wind, exit_altitude=EXIT)
    assert plan.jump_run == pytest.approx(235.0, abs=1e-9)
    assert plan.aircraft_heading == pytest.approx(235.0, abs=1e-9)  # no crosswind, no crab


@pytest.mark.parametrize(
    ("text", "message"),
    [("belly:4,squirrel:1", "group kind = 'squirrel' is not known"), ("belly:0", "group count = 0")],
)
def test_bad_loads_raise_one_line(text, message):
    with pytest.raises(ParameterError, match=message):
        parse_load(text)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--groups", "belly:2,base:1"], "group kind = 'base' is not known"),
        (["--groups", "belly:0"], "group count = 0 is outside the valid range [1, 100]"),
        (["--separation", "-100"], "solo separation = -100 m is outside the valid range [0, 5000] m"),
        (["--winds-aloft", str(WINDS_ALOFT), "--wind-station", "XYZ"], "XYZ"),
        (["--wind", "15kt@270", "--wind-table", "w.csv"], "both give the wind"),
    ],
)
def test_cli_bad_inputs_exit_2_with_one_line(argv, message, capsys):
    assert main(["spot", *argv]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("skydyn spot: error: ")
    assert message in lines[0]


def test_cli_json_and_text_agree(capsys, tmp_path):
    argv = ["spot", "--winds-aloft", str(WINDS_ALOFT), "--wind-station", "ABQ", "--ground-altitude", "5350ft"]
    argv += ["--groups", "belly:1,belly:1,student:1", "--exit-altitude", "12500ft"]
    assert main([*argv, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [g["kind"] for g in data["groups"]] == ["belly", "belly", "student"]
    first = data["groups"][0]
    assert first["exit_distance"] == pytest.approx(data["green_light"])
    assert first["opening_altitude"] == pytest.approx(5350 * FOOT + 3000 * FOOT, abs=1.0)
    assert main([*argv, "--units", "imperial", "--plot", str(tmp_path / "spot.png")]) == 0
    text = capsys.readouterr().out
    green = abs(data["green_light"]) / FOOT
    assert f"green light {green:.0f} ft" in text
    assert (tmp_path / "spot.png").stat().st_size > 0
    assert math.isfinite(data["red_light"])


def test_a_least_interval_holds_groups_that_fly_off_the_line():
    wind = WindProfile.constant(8.0, 270.0)
    free = plan_spot(parse_load("belly:1,tracking:1"), wind, exit_altitude=EXIT)
    held = plan_spot(parse_load("belly:1,tracking:1"), wind, exit_altitude=EXIT, min_interval=6.0)
    assert free.groups[1].interval is not None and held.groups[1].interval is not None
    assert held.groups[1].interval == pytest.approx(max(6.0, free.groups[1].interval), abs=1e-12)


def test_readme_spot_example_is_what_the_command_prints(capsys):
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    block = readme.split("$ skydyn spot ", 1)[1].split("```", 1)[0]
    argv = block.splitlines()[0].split()
    assert main(["spot", *argv]) == 0
    printed = capsys.readouterr().out
    rows = [line for line in block.splitlines() if line.strip()[:1].isdigit()]
    assert len(rows) == 4
    for row in rows:
        assert row in printed
    green = next(line for line in block.splitlines() if "green light" in line)
    assert green.split(" (the canopies", 1)[0] in printed


def test_the_planned_opening_points_are_where_a_jump_from_the_planned_exit_opens():
    # The inversion's vector arithmetic against a direct simulation from each planned exit point.
    wind = WindProfile.from_reports([0, 1500, 4500], [4, 9, 16], [230, 250, 265])
    plan = plan_spot(parse_load("belly:2,tandem:1"), wind, exit_altitude=EXIT)
    aircraft, _ = aircraft_on_track(80 * KNOT, plan.jump_run, wind.at(EXIT))
    for spot in plan.groups:
        kind = spot.group.kind
        summary = _kind_jump(kind, aircraft, Steering(mode="target"), wind, spot.exit_point)
        assert summary.opening_east == pytest.approx(spot.opening_point[0], abs=1e-6)
        assert summary.opening_north == pytest.approx(spot.opening_point[1], abs=1e-6)
        # Flown to the target, a canopy the plan says reaches it lands near it.
        assert spot.reaches
        assert math.hypot(summary.landing_east, summary.landing_north) < 100.0


def test_a_later_group_that_opens_first_is_taken_flying_back_toward_the_earlier_groups_opening():
    # Freefliers fall faster than the belly group before them and open 5 s before it: their canopy,
    # flying back along the run, must still be the separation away when the belly group opens.
    wind = WindProfile.constant(15 * KNOT, 270.0)
    plan = plan_spot(parse_load("belly:4,freefly:2"), wind, exit_altitude=EXIT, aircraft_speed=80 * KNOT)
    belly, freefly = plan.groups
    belly_opens = belly.exit_time + belly.flight.opening_time
    freefly_opens = freefly.exit_time + freefly.flight.opening_time
    assert freefly_opens < belly_opens
    d = (math.sin(math.radians(plan.jump_run)), math.cos(math.radians(plan.jump_run)))
    w = wind.at(freefly.flight.opening_altitude)
    speed = freefly.flight.canopy_speed
    back = (-speed * d[0] + w[0], -speed * d[1] + w[1])
    flown = belly_opens - freefly_opens
    at = (freefly.opening_point[0] + back[0] * flown, freefly.opening_point[1] + back[1] * flown)
    gap = math.dist(at, belly.opening_point)
    assert gap == pytest.approx(GROUP_SEPARATION, rel=1e-9)  # the interval is the least that holds it


@pytest.mark.parametrize(
    ("wind", "abeam"),
    [(WindProfile.from_reports([0, 1500, 4500], [4, 9, 16], [230, 250, 265]), 150.0), (CALM, 400.0)],
)
def test_a_wingsuit_flies_its_pattern_and_opens_abeam_its_exit_within_reach(wind, abeam):
    # Out to the left of the run, along it, back in: the along leg solved so that the opening lies
    # abeam the exit. A direct simulation of the printed plan from the planned exit opens where the
    # plan says, and its canopy flown to the target lands on it.
    plan = plan_spot(parse_load("belly:4,wingsuit:1"), wind, exit_altitude=EXIT)
    wingsuit = plan.groups[1]
    flight = wingsuit.flight
    d = unit(plan.jump_run)
    along = flight.opening[0] * d[0] + flight.opening[1] * d[1]
    # Abeam to within a turning circle: in calm air the shortest along leg back (8 % of the height)
    # opens 361 m back along the run, and the shortest forward one over a kilometre forward (the
    # turns switch sides between them); in the wind the interpolated split is within 150 m.
    assert abs(along) < abeam
    assert wingsuit.reaches and wingsuit.window is not None
    assert wingsuit.window[0] <= wingsuit.exit_distance <= wingsuit.window[1]
    # Past the red light (a long interval for separation at its late opening), the plan says so.
    past = plan.red_light is not None and wingsuit.exit_distance > plan.red_light
    assert past == any(w.code == "after_red_light" and w.group == 1 for w in plan.warnings)
    assert flight.freefall_heading == pytest.approx((plan.jump_run - 90.0) % 360.0)
    # Its drawn freefall path runs from the exit to the opening; a belly group's is a straight line.
    assert flight.freefall_path[0] == pytest.approx((0.0, 0.0), abs=1e-9)
    assert flight.freefall_path[-1] == pytest.approx(flight.opening, abs=1e-6)
    assert plan.groups[0].flight.freefall_path == ()
    turns = flight.freefall_turns
    assert turns[-1][1] == pytest.approx((plan.jump_run + 90.0) % 360.0)  # back in toward the run
    opening = wingsuit.group.kind.opening_height
    out = plan.exit_altitude - plan.ground_altitude - turns[0][0]
    # The out and in legs share the height left by the along leg equally (all of it, with none).
    assert out == pytest.approx(turns[-1][0] - opening, rel=1e-9)
    aircraft, _ = aircraft_on_track(80 * KNOT, plan.jump_run, wind.at(EXIT))
    kind = wingsuit.group.kind
    plan_flown = Steering(
        mode="target", freefall_heading=flight.freefall_heading, freefall_turns=flight.freefall_turns
    )
    summary = _kind_jump(kind, aircraft, plan_flown, wind, wingsuit.exit_point)
    assert summary.opening_east == pytest.approx(wingsuit.opening_point[0], abs=1e-6)
    assert summary.opening_north == pytest.approx(wingsuit.opening_point[1], abs=1e-6)
    assert math.hypot(summary.landing_east, summary.landing_north) < 100.0


def test_a_pattern_kinds_plan_keeps_the_translation_invariance_the_inversion_rests_on():
    wind = WindProfile.from_reports([0, 1500, 4000], [3, 9, 18], [200, 240, 280])
    kind = GROUP_KINDS["wingsuit"]
    aircraft, _ = aircraft_on_track(40.0, 260.0, wind.at(EXIT))
    d = unit(260.0)
    heading, turns = pattern_turns(kind, 260.0, 0.4, EXIT - kind.opening_height)
    turns = tuple((kind.opening_height + h, t) for h, t in turns)

    def jump(s):
        steering = Steering(mode="heading", freefall_heading=heading, freefall_turns=turns)
        return _kind_jump(kind, aircraft, steering, wind, (s * d[0], s * d[1]))

    base, moved = jump(0.0), jump(-2345.6)
    for name in ("opening", "landing"):
        for k, direction in enumerate(("east", "north")):
            shift = getattr(moved, f"{name}_{direction}") - getattr(base, f"{name}_{direction}")
            assert shift == pytest.approx(-2345.6 * d[k], abs=1e-6)


def test_groups_that_may_leave_together_are_warned_of():
    # A tracker's pattern takes its opening off the line: separation at opening alone lets it
    # follow the freefliers at once, and the plan says that freefall separation is not assessed.
    plan = plan_spot(
        parse_load("freefly:2,tracking:1"), WindProfile.constant(20 * KNOT, 270.0), exit_altitude=EXIT
    )
    together = [w for w in plan.warnings if w.code == "together"]
    interval = plan.groups[1].interval
    assert interval is not None
    assert (interval < 1.0) == bool(together)
    held = plan_spot(
        parse_load("freefly:2,tracking:1"),
        WindProfile.constant(20 * KNOT, 270.0),
        exit_altitude=EXIT,
        min_interval=5.0,
    )
    assert not [w for w in held.warnings if w.code == "together"]


def test_in_calm_air_a_rotated_jump_run_rotates_the_plan_and_changes_nothing_else():
    # Calm air has no direction: the flying groups' plans, openings and reach turn with the run.
    # (A reversal's side once came from rounding errors, and a run of 90 deg flew another plan.)
    plans = {
        run: plan_spot(parse_load("belly:1,tracking:1,wingsuit:1"), CALM, exit_altitude=EXIT, jump_run=run)
        for run in (0.0, 45.0, 90.0, 180.0, 270.0)
    }

    def frame(spot, run):  # the opening along and across the run [m]
        d = unit(run)
        e, n = spot.flight.opening
        return e * d[0] + n * d[1], e * d[1] - n * d[0]

    for run, plan in plans.items():
        for spot, first in zip(plan.groups, plans[0.0].groups, strict=True):
            assert frame(spot, run) == pytest.approx(frame(first, 0.0), abs=1e-6)
            assert [h for h, _ in spot.flight.freefall_turns] == pytest.approx(
                [h for h, _ in first.flight.freefall_turns], abs=1e-9
            )
            assert spot.reach_margin == pytest.approx(first.reach_margin, abs=1e-6)


def test_the_right_side_pattern_is_the_left_ones_mirror_image_in_calm_air():
    load = parse_load("tracking:1,wingsuit:1")
    left = plan_spot(load, CALM, exit_altitude=EXIT, jump_run=0.0)
    right = plan_spot(load, CALM, exit_altitude=EXIT, jump_run=0.0, flying_side="right")
    assert right.to_dict()["flying_side"] == "right"
    for a, b in zip(left.groups, right.groups, strict=True):
        # The run points north: across it is east. Mirrored: the same along, the opposite across.
        assert b.flight.opening == pytest.approx((-a.flight.opening[0], a.flight.opening[1]), abs=1e-6)
        assert b.flight.freefall_heading == pytest.approx(360.0 - a.flight.freefall_heading)
        assert b.reach_margin == pytest.approx(a.reach_margin, abs=1e-6)
    with pytest.raises(ParameterError, match="flying side = 'up' is not 'left' or 'right'"):
        plan_spot(load, CALM, exit_altitude=EXIT, flying_side="up")


def test_warnings_in_imperial_units_round_as_the_plan_prints(capsys):
    argv = ["spot", "--groups", "belly:4,freefly:2,tracking:1,wingsuit:1", "--exit-altitude", "13500ft"]
    assert main([*argv, "--units", "imperial"]) == 0
    err = capsys.readouterr().err
    assert "ft past the red light" in err and "ft margin" in err
    assert not re.findall(r"\d+\.\d+ ft", err)  # whole feet, as the table prints distances
    assert main(argv) == 0
    assert re.search(r"exits \d+ m past the red light", capsys.readouterr().err)  # SI as stated
