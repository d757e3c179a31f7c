"""Turns at a stated rate: the steady turning glide, the bank that flies it, and the heading rate of
a simulated turn.

- the steady turn's closed form: tan(mu) = omega V / g, tan(gamma) = (C_D / C_L) / cos(mu),
  V^2 = 2 W cos(gamma) / (rho C_L S cos(mu)); no bank is the straight glide;
- the core's bank (the span's tilt about the reference heading) turns the lift by mu with
  tan(mu) = (tan(bank) cos(gamma) + sin(delta) sin(gamma)) / cos(delta), delta the reference
  heading's 1 m/s nudge a quarter turn from the command;
- a canopy reversing its heading turns at the stated rate a quarter turn from its command;
- --turn-rate and [flight] turn_rate: units, ranges, and one-line errors.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from skydyn import Canopy, ConstantDensity, Jumper, Scenario, simulate
from skydyn.cli import main
from skydyn.models.flight import MAX_BANK, Aircraft, Steering, span_bank, turn_rate_at_bank
from skydyn.models.polar import SPORT_RAM_AIR, steady_glide, steady_turn, turn_at_rate
from skydyn.spec import JumpSpec, valid_range

RHO, G, MASS = 1.225, 9.81, 86.18
CANOPY = Canopy.ram_air(15.8, SPORT_RAM_AIR, 0.93, 0.4, 0.5, deploy_altitude=1000.0)
WEIGHT = MASS * G


@pytest.mark.parametrize("rate", [5.0, 20.0, 60.0])
def test_the_steady_turn_is_the_closed_form(rate):
    turn = turn_at_rate(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area, rate, G)
    mu, gamma = math.radians(turn.velocity_bank), math.radians(turn.glide_angle)
    cl, cd = CANOPY.lift_coefficient, CANOPY.drag_coefficient
    assert turn.turn_rate == pytest.approx(rate, rel=1e-12)
    assert math.tan(mu) == pytest.approx(math.radians(rate) * turn.airspeed / G, rel=1e-12)
    assert math.tan(gamma) == pytest.approx(cd / cl / math.cos(mu), rel=1e-12)
    assert turn.airspeed**2 == pytest.approx(
        2 * WEIGHT * math.cos(gamma) / (RHO * CANOPY.area * cl * math.cos(mu)), rel=1e-12
    )
    assert turn.sink_rate == pytest.approx(turn.airspeed * math.sin(gamma), rel=1e-12)
    assert turn.radius == pytest.approx(turn.airspeed * math.cos(gamma) / math.radians(rate), rel=1e-12)
    glide = steady_glide(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area)
    assert turn.airspeed > glide.airspeed and turn.sink_rate > glide.sink_rate  # descent rises in turns


def test_no_bank_is_the_straight_glide():
    turn = steady_turn(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area, 0.0, G)
    glide = steady_glide(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area)
    assert turn.turn_rate == 0.0 and turn.radius == math.inf
    assert turn.airspeed == pytest.approx(glide.airspeed, rel=1e-14)
    assert turn.glide_angle == pytest.approx(glide.glide_angle, rel=1e-14)


@pytest.mark.parametrize("rate", [5.0, 20.0, 60.0])
def test_the_bank_turns_the_lift_by_the_velocity_bank(rate):
    turn = turn_at_rate(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area, rate, G)
    bank = Steering.from_turn_rate(rate, turn.airspeed, turn.glide_angle, G).bank
    # A quarter turn from the command the core banks by tanh(90° / 15°) of the largest bank.
    phi = math.radians(bank) * math.tanh(6.0)
    gamma = math.radians(turn.glide_angle)
    delta = math.atan2(1.0, turn.airspeed * math.cos(gamma))
    tan_mu = (math.tan(phi) * math.cos(gamma) + math.sin(delta) * math.sin(gamma)) / math.cos(delta)
    assert tan_mu == pytest.approx(math.radians(rate) * turn.airspeed / G, rel=1e-12)  # omega V / g
    assert turn_rate_at_bank(bank, turn.airspeed, turn.glide_angle, G) == pytest.approx(rate, rel=1e-12)
    assert span_bank(rate, turn.airspeed, turn.glide_angle, G) == pytest.approx(bank, rel=1e-12)


def _reversal(steering: Steering) -> tuple[np.ndarray, np.ndarray]:
    """A canopy flying north toward its landing pattern turns onto the downwind leg (south) at
    500 m: (heading error from the downwind leg [deg], heading rate [deg/s]) through the turn."""
    scenario = Scenario(
        jumper=Jumper(mass=MASS),
        canopies=(CANOPY,),
        exit_altitude=1100.0,
        atmosphere=ConstantDensity(RHO),
        gravity=G,
        aircraft=Aircraft(40.0, 0.0),
        steering=steering,
        exit_position=(0.0, -3000.0),
        target=(0.0, 0.0),
    )
    r = simulate(scenario, dt=0.01)
    heading = np.unwrap(np.arctan2(r.east_speed, r.north_speed))  # calm air: the air's track
    rate = -np.degrees(np.gradient(heading, r.time))  # a left turn
    turning = (r.altitude < 500.0) & (r.altitude > 300.0)
    return (np.degrees(heading[turning]) - 180.0) % 360.0, rate[turning]


@pytest.mark.parametrize("rate", [10.0, 20.0])
def test_a_reversal_turns_at_the_stated_rate_a_quarter_turn_from_its_command(rate):
    """The turn starts from the straight glide; its airspeed settles on the turning glide's within
    a few seconds (1.6 s speed relaxation), so for a reversal of 9 s or more the rate a quarter
    turn from the command is the stated one to 0.5 %. Either side of it the reference heading's
    nudge, and below 45° the bank's fade, change it by up to 10 %."""
    turn = turn_at_rate(WEIGHT, RHO, CANOPY.lift_area, CANOPY.drag_area, rate, G)
    steering = Steering.from_turn_rate(
        rate, turn.airspeed, turn.glide_angle, G, mode="pattern", downwind_height=500.0, base_height=200.0
    )
    error, heading_rate = _reversal(steering)
    quarter = np.argmin(np.abs(error - 90.0))
    assert abs(error[quarter] - 90.0) < 0.5
    assert heading_rate[quarter] == pytest.approx(rate, rel=5e-3)
    middle = (error > 45.0) & (error < 135.0)
    assert np.all(np.abs(heading_rate[middle] / rate - 1.0) < 0.1)


def test_the_spec_converts_the_turn_rate_at_the_turning_glide_halfway_down_the_pattern():
    site = {"ground_altitude": 1000.0, "altitude_reference": "agl", "canopy_kind": "ram-air"}
    spec = JumpSpec(turn_rate="20 deg/s", canopy_area="170 sqft", **site)
    scenario = spec.to_scenario()
    main = scenario.canopy
    ground = scenario.ground_altitude
    g = scenario.gravity_at(ground)
    density = float(scenario.air.density(ground + 0.5 * spec.pattern_downwind))
    turn = turn_at_rate(spec.mass * g, density, main.lift_area, main.drag_area, 20.0, g)
    expected = Steering.from_turn_rate(20.0, turn.airspeed, turn.glide_angle, g).bank
    assert scenario.steering.bank == pytest.approx(expected, rel=1e-12)
    # the same turn rate banks a smaller canopy (a higher airspeed) further
    small = JumpSpec(turn_rate=20.0, canopy_area="120 sqft", **site)
    assert small.to_scenario().steering.bank > scenario.steering.bank


def test_the_turn_rate_states_its_range():
    assert valid_range("turn_rate") == "the valid range [3.5, 121.6] deg/s"
    low = turn_rate_at_bank(0.0, 10.0, 20.0, G)
    high = turn_rate_at_bank(MAX_BANK, 10.0, 20.0, G)
    with pytest.raises(ValueError, match=r"turn rate = 200 deg/s is outside the valid range"):
        Steering.from_turn_rate(200.0, 10.0, 20.0, G)
    assert Steering.from_turn_rate(low, 10.0, 20.0, G).bank == pytest.approx(0.0, abs=1e-9)
    assert Steering.from_turn_rate(high, 10.0, 20.0, G).bank == pytest.approx(MAX_BANK, rel=1e-12)


def _one_line(capsys, *argv):
    assert main(["simulate", *argv]) == 2
    out, err = capsys.readouterr()
    (line,) = err.strip().splitlines()
    assert "Traceback" not in err and out == ""
    return line


def test_the_command_line_and_the_file_take_a_turn_rate(tmp_path, capsys):
    jump = ["--exit-altitude", "1500", "--deploy-altitude", "1000", "--canopy-kind", "ram-air"]
    jump += ["--aircraft-speed", "40", "--jump-run", "0", "--steering", "heading", "--canopy-heading", "180"]
    assert main(["simulate", *jump, "--turn-rate", "0.3490659rad/s", "--json"]) == 0  # 20.00000 deg/s
    typed = json.loads(capsys.readouterr().out)
    path = tmp_path / "jump.toml"
    path.write_text(
        '[jump]\nexit_altitude = 1500\n[canopy]\nkind = "ram-air"\ndeploy_altitude = 1000\n'
        '[aircraft]\nairspeed = 40\nheading = 0\n[flight]\nsteering = "heading"\nheading = 180\n'
        'turn_rate = "20 deg/s"\n'
    )
    assert main(["simulate", str(path), "--json"]) == 0
    read = json.loads(capsys.readouterr().out)
    assert main(["simulate", *jump, "--json"]) == 0  # turns at the default 30° bank
    banked = json.loads(capsys.readouterr().out)
    for key in ("landing_east", "landing_north"):
        assert read[key] == pytest.approx(typed[key], abs=1e-3)
    assert (
        math.dist(
            (read["landing_east"], read["landing_north"]), (banked["landing_east"], banked["landing_north"])
        )
        > 1.0
    )
    path.write_text(path.read_text() + "bank = 25\n")
    line = _one_line(capsys, str(path))
    assert "flight.bank" in line and "turn_rate" in line and "both give the turns' bank" in line


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["--canopy-kind", "ram-air", "--turn-rate", "20deg/s", "--bank", "25"],
            "--bank 25 and --turn-rate 20deg/s both give the turns' bank; give one of: bank or turn_rate",
        ),
        (["--turn-rate", "20deg/s"], "--turn-rate 20deg/s has no effect with canopy_kind = 'drag'"),
        (
            ["--canopy-kind", "ram-air", "--turn-rate", "200deg/s"],
            "turn_rate = 200 deg/s is outside the valid range [3.5, 121.6] deg/s",
        ),
        (
            ["--canopy-kind", "ram-air", "--turn-rate", "20m/s"],
            "has the dimension of a speed, not a turn rate",
        ),
    ],
)
def test_bad_turn_rates_are_one_line_errors(capsys, argv, message):
    assert message in _one_line(capsys, *argv)
