"""Angles are read as angles: a bare number is degrees, and so is ``30deg``; ``0.5236 rad`` is 30°.

pint counts the radian as dimensionless, so an angle read as a plain number took ``30deg`` for
0.5236 (its radians) and flew a bank of half a degree. Every angle input (the wind's direction and
veer, the jump run, the canopy's heading, the bank, the latitude; ``--wind SPEED@DIR``, ``skydyn
spot --jump-run``, Monte Carlo distributions, sweeps and the winds' direction errors) reads an
angle in degrees, whatever its unit, and refuses a unit that is not an angle's in one line.
"""

from __future__ import annotations

import json
import math
import tomllib

import pytest

from skydyn.checks import ParameterError
from skydyn.cli import build_parser, main
from skydyn.cli.options import spec_from_args
from skydyn.io.scenario_file import parse_scenario, parse_sweep_values
from skydyn.io.units import parse_quantity
from skydyn.spec import JumpSpec
from skydyn.studies.montecarlo import parse_montecarlo
from skydyn.studies.montecarlo.report import describe

#: A ram-air jump from an aircraft into a wind (from 250 unless a test gives the direction; the
#: last option typed wins), steered to a heading: one in which every angle field has an effect
#: (the latitude with WGS-84 gravity).
CORE = ["--exit-altitude", "1500", "--deploy-altitude", "1000", "--canopy-kind", "ram-air"]
BASE = [
    *CORE,
    "--aircraft-speed",
    "40",
    "--wind-speed",
    "5",
    "--wind-direction",
    "250",
    "--steering",
    "heading",
]
WGS84 = ["--gravity", "wgs84"]
BASE_FILE = (
    '[jump]\nexit_altitude = 1500\n[canopy]\nkind = "ram-air"\ndeploy_altitude = 1000\n'
    '[aircraft]\nairspeed = 40\n[wind]\nspeed = 5\ndirection = 250\n[flight]\nsteering = "heading"\n'
)

#: Each angle field: its option, its place in a scenario file, and a value in degrees whose
#: radians, as Python prints them, read back as the same float.
ANGLES = {
    "wind_direction": ("--wind-direction", "wind", "direction", 270.0),
    "wind_veer": ("--wind-veer", "wind", "veer", -20.0),
    "jump_run": ("--jump-run", "aircraft", "heading", 90.0),
    "canopy_heading": ("--canopy-heading", "flight", "heading", 180.0),
    "bank": ("--bank", "flight", "bank", 45.0),
    "latitude": ("--latitude", "gravity", "latitude", 45.0),
}


def spellings(degrees: float) -> list[str]:
    """The same angle as a bare number, in degrees three ways and in radians two ways."""
    radians = math.radians(degrees)
    assert parse_quantity("angle", f"{radians!r} rad", "angle") == degrees  # the same float
    number = f"{degrees:g}"
    return [number, f"{number}deg", f"{number} degrees", f"{number}°", f"{radians!r}rad", f"{radians!r} rad"]


def option(name: str, text: str) -> list[str]:
    """The option giving field ``name`` as ``text`` (``--wind-veer=-20deg``: argparse would take
    ``-20deg`` for an option), with WGS-84 gravity for a latitude."""
    return [f"{ANGLES[name][0]}={text}", *(WGS84 if name == "latitude" else [])]


def with_key(section: str, line: str, text: str = BASE_FILE) -> str:
    """``text`` with ``line`` in its ``[section]`` (a new table if absent; replacing the base's wind
    direction), with WGS-84 gravity for a latitude."""
    text = text.replace("direction = 250\n", "") if line.startswith("direction =") else text
    if section == "gravity":
        line = f'model = "wgs84"\n{line}'
    head = f"[{section}]\n"
    return text.replace(head, head + line + "\n") if head in text else text + head + line + "\n"


def cli_spec(*argv: str) -> JumpSpec:
    return spec_from_args(build_parser().parse_args(["simulate", *argv]))[0]


def one_line_error(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    assert main(list(argv)) == 2
    out, err = capsys.readouterr()
    assert out == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.parametrize("name", ANGLES)
def test_each_angle_option_reads_degrees_in_any_unit(name):
    degrees = ANGLES[name][3]
    specs = [cli_spec(*BASE, *option(name, text)) for text in spellings(degrees)]
    assert [getattr(spec, name) for spec in specs] == [degrees] * len(specs)
    assert all(spec == specs[0] for spec in specs)  # every other field alike: the same jump


@pytest.mark.parametrize("name", ANGLES)
def test_each_angle_key_of_a_scenario_file_reads_degrees_in_any_unit(name):
    _, section, key, degrees = ANGLES[name]
    for text in [f'"{text}"' for text in spellings(degrees)] + [f"{degrees:g}", repr(degrees)]:
        values = parse_scenario(tomllib.loads(with_key(section, f"{key} = {text}"))).values
        assert values[name] == degrees, text
    imperial = tomllib.loads('units = "imperial"\n' + with_key(section, f"{key} = {degrees:g}"))
    assert parse_scenario(imperial).values[name] == degrees  # degrees in every unit system


def test_a_jump_flies_the_same_summary_with_its_angles_in_degrees_or_radians(tmp_path, capsys):
    summaries = []
    for form in range(len(spellings(0.0))):
        argv = [f"{flag}={spellings(degrees)[form]}" for flag, *_, degrees in ANGLES.values()]
        assert main(["simulate", *BASE, *WGS84, *argv, "--json"]) == 0
        summaries.append(json.loads(capsys.readouterr().out))
    text = BASE_FILE
    for _, section, key, degrees in ANGLES.values():
        text = with_key(section, f'{key} = "{math.radians(degrees)!r} rad"', text)
    path = tmp_path / "jump.toml"
    path.write_text(text)
    assert main(["simulate", str(path), "--json"]) == 0
    summaries.append(json.loads(capsys.readouterr().out))
    assert all(summary == summaries[0] for summary in summaries)  # every number to the bit
    assert math.hypot(summaries[0]["landing_east"], summaries[0]["landing_north"]) > 100.0  # it drifts


def test_the_summary_echoes_an_angle_in_degrees(capsys):
    assert main(["simulate", *BASE, "--bank", f"{math.radians(45.0)!r}rad"]) == 0
    assert f"input --bank {math.radians(45.0)!r}rad: 45.0 deg" in capsys.readouterr().out


@pytest.mark.parametrize(
    "text", ["15kt@270", "15kt@270deg", "15kt@270°T", "15 kt @ 4.71238898038469 rad true"]
)
def test_the_wind_option_reads_its_direction_in_any_angle_unit(text):
    spec = cli_spec(*CORE, "--wind", text)
    assert spec == cli_spec(*CORE, "--wind-speed", "15kt", "--wind-direction", "270")


def test_an_angle_in_radians_is_no_longer_its_radians_in_degrees():
    # The slip the reading as a plain number made: 0.785 rad is 45 deg, where 0.785 alone is 0.785 deg.
    assert cli_spec(*BASE, "--bank", "0.7853981633974483rad").bank == 45.0
    assert cli_spec(*BASE, "--bank", "0.7853981633974483").bank == 0.7853981633974483
    assert JumpSpec(bank="45 deg").bank == 45.0
    assert JumpSpec().replace(wind_direction="0.5 turn").wind_direction == 180.0


@pytest.mark.parametrize(("name", "text"), [(n, t) for n in ANGLES for t in ("30 m", "30 %", "30 kg")])
def test_a_unit_that_is_not_an_angle_is_a_one_line_error(capsys, name, text):
    line = one_line_error(capsys, "simulate", *BASE, *option(name, text))
    assert line.startswith(f"skydyn simulate: error: {name} = {text!r} ")
    assert line.endswith("not an angle; give deg or rad (a bare number is deg)")


@pytest.mark.parametrize("name", ANGLES)
def test_a_scenario_key_that_is_not_an_angle_is_a_one_line_error(capsys, tmp_path, name):
    _, section, key, _ = ANGLES[name]
    path = tmp_path / "jump.toml"
    path.write_text(with_key(section, f'{key} = "30 m"'))
    line = one_line_error(capsys, "simulate", str(path))
    assert line.endswith(
        f"{section}.{key} = '30 m' has the dimension of a length, not an angle; give deg or rad "
        "(a bare number is deg)"
    )


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["simulate", *CORE, "--wind", "15kt@270m"],
            "--wind = '15kt@270m': the direction '270m' has the dimension of a length, not an angle",
        ),
        (["spot", "--jump-run", "250 m"], "--jump-run = '250 m' has the dimension of a length, not an angle"),
        (
            ["simulate", *BASE, "--bank", "1.4rad"],
            "bank = 80.2141 deg is outside the valid range [0, 70] deg",
        ),
        (["simulate", *BASE, "--wind-direction", "7rad"], "= 401.07 deg is outside the valid range [0, 360]"),
        (["simulate", *BASE, *WGS84, "--latitude", "2rad"], "= 114.592 deg is outside the valid range"),
        (["simulate", *BASE, "--cd", "30deg"], "has the dimension of an angle, not a plain number"),
        (["simulate", *BASE, "--turn-rate", "10 Hz"], "has the dimension of a frequency, not a turn rate"),
    ],
)
def test_angles_out_of_range_and_in_other_units_are_one_line_errors(capsys, argv, message):
    assert message in one_line_error(capsys, *argv)


def test_the_spot_jump_run_reads_degrees_in_any_unit(capsys):
    plans = []
    for text in spellings(270.0)[::2]:
        assert main(["spot", "--groups", "belly:1", "--wind", "10kt@250", "--jump-run", text, "--json"]) == 0
        plans.append(json.loads(capsys.readouterr().out))
    assert plans[0]["jump_run"] == 270.0
    assert all(plan == plans[0] for plan in plans)


def test_a_monte_carlo_distribution_of_an_angle_is_read_in_degrees():
    for mean, sd in (("270 deg", "10 deg"), (270, 10), ("4.71238898038469 rad", "0.17453292519943295 rad")):
        table = {"wind_direction": {"distribution": "normal", "mean": mean, "sd": sd}}
        (distribution,) = parse_montecarlo(table).distributions
        assert dict(distribution.parameters) == {"mean": 270.0, "sd": 10.0}
    table = {"bank": {"distribution": "uniform", "low": "20 deg", "high": "0.7853981633974483 rad"}}
    (uniform,) = parse_montecarlo(table).distributions
    assert dict(uniform.parameters) == {"low": 20.0, "high": 45.0}
    assert describe(uniform) == "uniform(low=20 deg, high=45 deg)"
    (choice,) = parse_montecarlo(
        {"jump_run": {"distribution": "choice", "values": ["90deg", 270]}}
    ).distributions
    assert choice.values == (90.0, 270.0)
    with pytest.raises(
        ParameterError, match=r"montecarlo\.bank\.mean = '30 m' has the dimension of a length"
    ):
        parse_montecarlo({"bank": {"distribution": "normal", "mean": "30 m", "sd": 5}})


def test_the_winds_direction_errors_and_sweeps_read_angles_in_degrees():
    for sd in (20, "20 deg", "20°", "0.3490658503988659 rad"):
        settings = parse_montecarlo({"wind_levels": {"speed_sd": "5 kt", "direction_sd": sd}})
        assert settings.wind_levels is not None and settings.wind_levels.direction_sd == 20.0
    with pytest.raises(
        ParameterError, match=r"direction_sd = '20 m' has the dimension of a length, not an angle"
    ):
        parse_montecarlo({"wind_levels": {"direction_sd": "20 m"}})
    assert parse_sweep_values("bank", "20deg, 0.7853981633974483rad, 60") == [20.0, 45.0, 60.0]
    swept = parse_sweep_values(
        "wind_direction", {"start": "0 deg", "stop": "3.141592653589793 rad", "num": 3}
    )
    assert swept == [0.0, 90.0, 180.0]
