"""The speeds at exit: the aircraft's airspeed (``--exit-speed``, ``--aircraft-speed``) and the
vertical speed (``--vertical-exit-speed``), bounded so that an airspeed is not taken for it."""

from __future__ import annotations

import pytest

from skydyn.checks import ParameterError
from skydyn.cli import build_parser, main
from skydyn.cli.options import spec_from_args
from skydyn.io.scenario_file import parse_scenario
from skydyn.spec import MAX_VERTICAL_EXIT_SPEED, JumpSpec


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def test_vertical_exit_speed_is_the_speed_simulated():
    spec = spec_from_args(build_parser().parse_args(["simulate", "--vertical-exit-speed", "20"]))[0]
    assert spec.to_scenario().exit_speed == 20.0


def test_exit_speed_is_the_aircrafts_airspeed(capsys):
    # As jumpers mean it: the aircraft's airspeed, which the jumper leaves with (the throw).
    spec = spec_from_args(build_parser().parse_args(["simulate", "--exit-speed", "80kt"]))[0]
    scenario = spec.to_scenario()
    assert scenario.aircraft.airspeed == pytest.approx(80 * 1852 / 3600, rel=1e-12)
    assert scenario.exit_speed == 0.0
    status, out, _ = run(capsys, "simulate", "--exit-speed", "80kt", "--deploy-altitude", "1000", "--json")
    assert status == 0
    import json

    summary = json.loads(out)
    assert summary["freefall_drift"] > 100.0  # the forward throw, along the jump run


def test_an_old_files_exit_speed_is_refused_with_both_names():
    with pytest.raises(
        ParameterError, match=r"unknown key jump\.exit_speed; did you mean 'vertical_exit_speed'"
    ):
        parse_scenario({"jump": {"exit_speed": 20}})


def test_a_vertical_airspeed_is_refused_saying_what_the_value_is(capsys):
    status, out, err = run(capsys, "simulate", "--vertical-exit-speed", "130kt")
    assert status == 2 and out == ""
    (line,) = err.strip().splitlines()
    assert "vertical_exit_speed = 66.8778 m/s is outside the valid range [0, 60] m/s" in line
    assert "not the aircraft's airspeed" in line
    with pytest.raises(ParameterError, match="vertical speed at exit"):
        JumpSpec(vertical_exit_speed=MAX_VERTICAL_EXIT_SPEED + 1.0)
    assert JumpSpec(vertical_exit_speed=MAX_VERTICAL_EXIT_SPEED).to_scenario().exit_speed == 60.0


def test_both_names_of_the_airspeed_at_once_are_an_error(capsys):
    status, _, err = run(capsys, "simulate", "--exit-speed", "80kt", "--aircraft-speed", "90kt")
    assert status == 2
    assert "--exit-speed 80kt and --aircraft-speed 90kt both give the aircraft's airspeed" in err
