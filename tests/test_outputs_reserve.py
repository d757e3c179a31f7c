"""The reserve and a cutaway in ``simulate --json``'s own keys, and every deployment in order."""

import json

import pytest

from skydyn.cli import main


def _json(capsys, *argv):
    assert main(["simulate", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_a_cutaway_and_the_reserve_are_summary_keys(capsys):
    data = _json(
        capsys,
        "--preset", "fun-jump", "--main-malfunction", "streamer", "--reserve-area", "15",
        "--cutaway-altitude", "600",
    )  # fmt: skip
    assert data["cutaway_altitude"] == pytest.approx(600.0, abs=1e-6)
    assert data["reserve_deploy_altitude"] == pytest.approx(600.0, abs=1e-6)
    assert data["cutaway_time"] == data["reserve_deploy_time"] > data["deploy_time"]
    assert [d["canopy"] for d in data["deployments"]] == ["main", "reserve"]
    assert data["deployments"][1]["releases"] == "main"


def test_without_a_reserve_its_keys_are_null(capsys):
    data = _json(capsys, "--preset", "fun-jump")
    assert data["reserve_deploy_time"] is None and data["cutaway_time"] is None
    assert [d["canopy"] for d in data["deployments"]] == ["main"]


def test_horizontal_inputs_of_a_vertical_jump_are_refused(capsys):
    # Without wind, aircraft speed or lift the jump moves only vertically: a drag ratio to the
    # horizontal relative wind, or a jump-run heading, would change nothing.
    for argv in (["--horizontal-drag-ratio", "2"], ["--jump-run", "270"]):
        assert main(["simulate", *argv]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "has no effect" in err and "moves only vertically" in err
    assert main(["simulate", "--horizontal-drag-ratio", "2", "--exit-speed", "80kt", "--json"]) == 0
