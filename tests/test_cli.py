"""The command line, run in-process: every subcommand, its outputs and its errors."""

import csv
import json
import math
import string

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from skydyn.cli import main
from skydyn.cli.simulate import JSON_KEYS
from skydyn.examples import EXAMPLES

CONTRACT = (
    "max_speed",
    "max_speed_time",
    "max_speed_altitude",
    "deploy_time",
    "deploy_altitude",
    "deploy_speed",
    "peak_deceleration_g",
    "impact_speed",
    "landing_time",
    "freefall_time",
    "status",
)


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def run_json(capsys, *argv):
    status, out, err = run(capsys, *argv, "--json")
    assert status == 0, err
    return json.loads(out)


def test_simulate_default_is_the_papers_jumper(capsys):
    status, out, err = run(capsys, "simulate")
    assert status == 0
    assert "landing" in out and "us1976" in out and "53.3" in out
    assert "below the USPA minimum" in err  # 500 m is below every licence's minimum opening


def test_simulate_json_contract(capsys):
    data = run_json(capsys, "simulate")
    assert tuple(data)[: len(JSON_KEYS)] == JSON_KEYS
    assert tuple(JSON_KEYS[: len(CONTRACT)]) == CONTRACT
    assert data["status"] == "landed"
    assert data["deploy_altitude"] == pytest.approx(500.0, abs=1e-6)
    assert data["freefall_time"] == data["deploy_time"]
    assert data["final_time"] == data["landing_time"] and data["final_speed"] == data["impact_speed"]
    assert data["final_altitude"] == pytest.approx(0.0, abs=1e-6)


def test_simulate_reproduces_the_paper_with_its_atmosphere(capsys):
    data = run_json(
        capsys,
        "simulate",
        "--atmosphere",
        "nasa-glenn",
        "--exit-altitude",
        "20000",
        "--canopy-area",
        "15",
        "--method",
        "dop853",
    )
    assert data["max_speed"] == pytest.approx(131.99, abs=0.01)
    assert data["impact_speed"] == pytest.approx(7.43, abs=0.01)


def test_units_on_options_give_the_same_jump(capsys):
    feet = run_json(
        capsys,
        "simulate",
        "--exit-altitude",
        "13500ft",
        "--deploy-altitude",
        "3000 ft",
        "--mass",
        "190lb",
        "--canopy-area",
        "190sqft",
    )
    metres = run_json(
        capsys,
        "simulate",
        "--exit-altitude",
        "4114.8",
        "--deploy-altitude",
        "914.4",
        "--mass",
        str(190 * 0.45359237),
        "--canopy-area",
        str(190 * 0.3048**2),
    )
    for key in ("max_speed", "impact_speed", "landing_time", "deploy_time", "peak_deceleration_g"):
        assert feet[key] == pytest.approx(metres[key], rel=1e-9)


def test_terminal_speed_and_presets(capsys):
    data = run_json(
        capsys,
        "simulate",
        "--jumper",
        "belly",
        "--atmosphere",
        "constant",
        "--no-canopy",
        "--exit-altitude",
        "4000",
        "--gravity",
        "9.80665",
    )
    assert data["impact_speed"] == pytest.approx(120 * 0.44704, rel=1e-9)  # lands at its terminal speed
    assert data["deploy_time"] is None and data["peak_deceleration_g"] is None


def test_time_limit_status(capsys):
    data = run_json(capsys, "simulate", "--exit-altitude", "20000", "--t-max", "300")
    assert data["status"] == "time_limit" and data["impact_speed"] is None
    assert data["final_time"] == 300.0 and data["final_altitude"] > 0


def test_imperial_summary_and_wing_loading(capsys):
    status, out, _ = run(capsys, "simulate", "--preset", "fun-jump", "--units", "imperial")
    assert status == 0
    assert "altitude [ft]" in out and "speed [mph]" in out
    assert "wing loading 1.00 lb/ft^2" in out  # 190 lb on 190 ft^2


def test_outputs_csv_plot_and_out_dir(capsys, tmp_path):
    status, _, _ = run(
        capsys,
        "simulate",
        "--csv",
        tmp_path / "s.csv",
        "--plot",
        tmp_path / "p.svg",
        "--out",
        tmp_path / "run",
    )
    assert status == 0
    with (tmp_path / "s.csv").open() as stream:
        rows = list(csv.reader(stream))
    assert rows[0][:4] == ["time [s]", "altitude [m]", "height [m]", "speed [m/s]"]
    assert float(rows[-1][1]) == pytest.approx(0.0, abs=1e-6)
    assert (tmp_path / "p.svg").read_text().startswith("<?xml")
    for name in ("summary.txt", "summary.json", "series.csv", "jump.png"):
        assert (tmp_path / "run" / name).stat().st_size > 200
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "landed"


def test_imperial_csv(capsys, tmp_path):
    run(
        capsys,
        "simulate",
        "--exit-altitude",
        "13500ft",
        "--csv",
        tmp_path / "s.csv",
        "--csv-units",
        "imperial",
    )
    with (tmp_path / "s.csv").open() as stream:
        rows = list(csv.reader(stream))
    assert rows[0][1] == "altitude [ft]" and rows[0][3] == "speed [mph]"
    assert float(rows[1][1]) == pytest.approx(13500.0, rel=1e-12)


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_every_example_file_parses_and_runs(capsys, tmp_path, name):
    status, text, _ = run(capsys, "example", name)
    assert status == 0
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    if name == "sweep":
        status, out, err = run(capsys, "sweep", path, "--json")
        assert status == 0, err
        assert len(json.loads(out)) == 6
    elif name == "montecarlo":
        argv = ["montecarlo", path, "--samples", "300", "--seed", "3", "--json", "--no-progress"]
        status, out, err = run(capsys, *argv)
        assert status == 0, err
        data = json.loads(out)
        again = json.loads(run(capsys, *argv, "--workers", "1")[1])
        data.pop("runtime_s"), again.pop("runtime_s")
        assert data == again  # the same seed, whatever the number of workers
    else:
        assert run_json(capsys, "simulate", path)["status"] == "landed"


def test_file_values_are_overridden_by_options(capsys, tmp_path):
    path = tmp_path / "jump.toml"
    path.write_text('[jumper]\nmass = "200 lb"\n[canopy]\narea = "170 sqft"\n')
    light = run_json(capsys, "simulate", path, "--mass", "150lb")
    heavy = run_json(capsys, "simulate", path)
    assert light["impact_speed"] < heavy["impact_speed"]
    assert heavy["impact_speed"] == pytest.approx(
        run_json(capsys, "simulate", "--mass", "200lb", "--canopy-area", "170sqft")["impact_speed"], rel=1e-12
    )


def test_drogue_main_and_reserve_file(capsys):
    status, out, _ = run(
        capsys,
        "simulate",
        "--drogue-area",
        "1",
        "--drogue-deploy-time",
        "3",
        "--exit-altitude",
        "4000",
        "--deploy-altitude",
        "1000",
    )
    assert status == 0 and "deploy drogue" in out and "deploy main" in out


def test_sweep_reproduces_table2(capsys, tmp_path):
    status, out, err = run(
        capsys,
        "sweep",
        "--preset",
        "paper-5k-25",
        "--vary",
        "canopy_area=15,25,33",
        "--vary",
        "exit_altitude=5000,20000",
        "--json",
        "--out",
        tmp_path,
    )
    assert status == 0, err
    rows = {(r["canopy_area"], r["exit_altitude"]): r for r in json.loads(out)}
    assert len(rows) == 6
    for area, impact in ((15.0, 7.43), (25.0, 5.79), (33.0, 5.05)):
        for exit_altitude, max_speed in ((5000.0, 53.30), (20000.0, 131.99)):
            row = rows[(area, exit_altitude)]
            assert row["impact_speed"] == pytest.approx(impact, abs=0.01)
            assert row["max_speed"] == pytest.approx(max_speed, abs=0.05)
    for name in ("sweep.csv", "sweep.md", "sweep.png", "speeds.png"):
        assert (tmp_path / name).stat().st_size > 500
    assert (tmp_path / "sweep.png").read_bytes()[:4] == b"\x89PNG"


def test_sweep_ranges_with_units(capsys):
    status, out, err = run(
        capsys, "sweep", "--vary", "deploy_altitude=2000ft:4000ft:3", "--units", "imperial"
    )
    assert status == 0, err
    assert "deploy_altitude [ft]" in out and "3000" in out


def test_atmosphere_command(capsys, tmp_path):
    data = run_json(capsys, "atmosphere", "--altitude", "0", "11000", "20000")
    assert [row["altitude"] for row in data] == [0.0, 11000.0, 20000.0]
    assert data[0]["density"] == pytest.approx(1.225, rel=1e-5)
    assert data[1]["temperature"] == pytest.approx(216.774, rel=1e-5)  # U.S. Standard Atmosphere 1976
    assert set(data[0]) == {"altitude", "temperature", "pressure", "density", "speed_of_sound"}
    status, out, _ = run(
        capsys,
        "atmosphere",
        "--model",
        "us1976",
        "nasa-glenn",
        "--altitude",
        "5000ft",
        "--units",
        "imperial",
        "--plot",
        tmp_path / "air.png",
    )
    assert status == 0 and "nasa-glenn" in out and "[degF]" in out
    assert (tmp_path / "air.png").stat().st_size > 1000


def test_presets_command(capsys):
    status, out, _ = run(capsys, "presets")
    assert status == 0 and "belly" in out and "t10" in out and "source:" in out
    data = run_json(capsys, "presets")
    assert data["jumper"]["head-down"]["values"]["terminal_speed"] == pytest.approx(160 * 0.44704)


def test_reproduce_writes_every_file(capsys, tmp_path):
    status, _, _ = run(capsys, "reproduce", "--out", tmp_path)
    assert status == 0
    names = {"table2.csv", "table2.md", "report.md", *(f"figure{k}.png" for k in range(4, 8))}
    assert names <= {p.name for p in tmp_path.iterdir()}
    for name in names:
        assert (tmp_path / name).stat().st_size > 500
    report = (tmp_path / "report.md").read_text()
    assert "15.8" in report and "not reproducible" in report
    assert len((tmp_path / "table2.csv").read_text().splitlines()) == 7


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["simulate", "--mass", "-80"], "mass = -80 kg is outside the valid range (0, 1000] kg"),
        (["simulate", "--mass", "5m"], "mass = '5m' has the dimension of a length, not a mass"),
        (["simulate", "--mass", "nan"], "mass = 'nan' is not a number; the valid range (0, 1000] kg"),
        (
            ["simulate", "--exit-altitude", "inf"],
            "exit_altitude = 'inf' is outside the valid range [-1000, 86000] m",
        ),
        (["simulate", "--deploy-altitude", "6000"], "deploy_altitude = 6000 m is outside"),
        (["simulate", "--atmosphere", "venus"], "atmosphere = 'venus' is not one of"),
        (["simulate", "--dt", "0.5"], "too large to be stable"),
        (["simulate", "--dt", "0"], "dt = 0 s is outside the valid range (0, 10] s"),
        (["simulate", "--exit-altitude", "100km"], "exit_altitude = 100000 m is outside"),
        (["simulate", "--plot", "x.gif"], "unknown format"),
        (["simulate", "missing.toml"], "cannot be read"),
        (["sweep", "--vary", "canopy_aera=15,25"], "did you mean 'canopy_area'"),
        (["sweep"], "nothing to sweep"),
        (["atmosphere", "--altitude", "90000"], "outside the us1976 atmosphere's valid range"),
        (["example", "nope"], "invalid choice"),
        (["simulat"], "invalid choice"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, argv, fragment):
    status, out, err = run(capsys, *argv)
    assert status == 2 and out == ""
    assert fragment in err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_malformed_and_misspelled_files(capsys, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[jumper\nmass = 3")
    status, _, err = run(capsys, "simulate", bad)
    assert status == 2 and "is not valid TOML" in err
    typo = tmp_path / "typo.toml"
    typo.write_text("[canopy]\naera = 25\n")
    status, _, err = run(capsys, "simulate", typo)
    assert status == 2 and "unknown key canopy.aera; did you mean 'area'?" in err
    section = tmp_path / "section.toml"
    section.write_text("[canopie]\narea = 25\n")
    assert run(capsys, "simulate", section)[2].strip().endswith("did you mean 'canopy'?")


def test_version_and_help(capsys):
    assert main(["--version"]) == 0
    assert "skydyn" in capsys.readouterr().out
    assert main(["--help"]) == 0
    assert "examples:" in capsys.readouterr().out
    assert main(["simulate", "--help"]) == 0
    assert "13500ft" in capsys.readouterr().out


OPTIONS = [
    "--exit-altitude",
    "--deploy-altitude",
    "--mass",
    "--canopy-area",
    "--cd",
    "--area",
    "--tau",
    "--line-stretch",
    "--terminal-speed",
    "--ground-altitude",
    "--wing-loading",
    "--temperature-offset",
    "--gravity",
    "--inflation",
    "--atmosphere",
    "--drogue-area",
]
values = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**6), 10**6).map(str),
    st.text(string.printable, max_size=12),
    st.sampled_from(["13500ft", "5m", "190lb", "120mph", "-1", "0", "1e308", "nan", "3 parsec", "", "ft"]),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(st.sampled_from(OPTIONS), values), min_size=1, max_size=3))
def test_random_options_never_crash_or_leave_half_files(capsys, tmp_path_factory, pairs):
    out = tmp_path_factory.mktemp("out")
    argv = ["simulate", "--csv", str(out / "series.csv"), "--t-max", "400"]
    for option, value in pairs:
        argv += [option, value] if not value.startswith("-") else [f"{option}={value}"]
    status = main(argv)
    _, err = capsys.readouterr()
    assert status in (0, 2)
    if status == 2:
        assert err.count("\n") == 1 and "Traceback" not in err
        assert not (out / "series.csv").exists()
    else:
        with (out / "series.csv").open() as stream:
            rows = list(csv.reader(stream))
        assert all(len(r) == len(rows[0]) for r in rows)
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]


toml_values = st.one_of(
    st.floats(allow_nan=False), st.text(max_size=10), st.booleans(), st.integers(-5, 10**5)
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    st.dictionaries(
        st.sampled_from(
            ["jump", "jumper", "canopy", "drogue", "atmosphere", "gravity", "simulation", "sweep", "x"]
        ),
        st.dictionaries(
            st.sampled_from(
                [
                    "exit_altitude",
                    "mass",
                    "area",
                    "cd",
                    "deploy_altitude",
                    "model",
                    "preset",
                    "enabled",
                    "deploy_time",
                    "canopy_area",
                    "tau",
                ]
            ),
            toml_values,
            max_size=3,
        ),
        max_size=3,
    )
)
def test_random_scenario_files_never_crash(capsys, tmp_path_factory, document):
    folder = tmp_path_factory.mktemp("files")
    lines = []
    for section, table in document.items():
        lines.append(f"[{section}]")
        for key, value in table.items():
            shown = json.dumps(value) if not isinstance(value, float) or math.isfinite(value) else "nan"
            lines.append(f"{key} = {'true' if value is True else 'false' if value is False else shown}")
    path = folder / "jump.toml"
    path.write_text("\n".join(lines) + "\n")
    status = main(["simulate", str(path), "--t-max", "400", "--json"])
    _, err = capsys.readouterr()
    assert status in (0, 2)
    if status == 2:
        assert err.count("\n") == 1 and "Traceback" not in err


def test_a_negative_quantity_with_a_unit_is_a_value_not_an_option(capsys):
    common = ["simulate", "--wind", "10kt@270", "--json"]
    assert main([*common, "--exit-east=-1500ft"]) == 0
    expected = capsys.readouterr().out
    assert main([*common, "--exit-east", "-1500ft"]) == 0
    assert capsys.readouterr().out == expected
    assert main([*common, "--exit-east", "-1500"]) == 0
    assert capsys.readouterr().out != expected  # a bare number is metres: another exit point


def test_example_without_a_name_lists_the_names(capsys):
    assert main(["example"]) == 2
    error = capsys.readouterr().err.strip()
    assert len(error.splitlines()) == 1
    assert all(name in error for name in EXAMPLES)


def test_winds_is_the_winds_table_not_an_abbreviation_of_winds_aloft(capsys, tmp_path):
    table = tmp_path / "w.csv"
    table.write_text("altitude [ft],speed [kt],direction [deg]\n0,5,270\n3000,10,280\n12000,25,290\n")
    assert main(["simulate", "--wind-table", str(table), "--json"]) == 0
    expected = capsys.readouterr().out
    assert main(["simulate", "--winds", str(table), "--json"]) == 0
    assert capsys.readouterr().out == expected
    assert json.loads(expected)["freefall_drift"] > 100.0
