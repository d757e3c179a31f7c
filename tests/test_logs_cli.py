"""``skydyn log`` in-process: the summary, JSON, imperial units, plots, the fitted scenario file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from skydyn import load_scenario
from skydyn.cli import main

DATA = Path(__file__).parent / "data" / "flysight"
FS2 = str(DATA / "fs2-speed-with-sensors" / "TRACK.CSV")
BYRON = str(DATA / "fs1-speed" / "ciurana-2019-05-25-18-12-08.CSV")


def test_log_prints_the_jump_from_the_log_alone(capsys):
    assert main(["log", FS2]) == 0
    out = capsys.readouterr().out
    assert "FlySight 2, 10 Hz, 16022 fixes" in out
    assert "exit                      0.00        4170 m" in out
    assert "deployment               38.77         924 m         55.2 m/s" in out
    assert "ground elevation 183.6 m above sea level" in out
    assert "speed score 131.34 m/s (472.81 km/h), valid" in out


def test_log_json_is_si_and_imperial_text_is_in_feet_and_mph(capsys):
    assert main(["log", FS2, "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["speed_score"] == pytest.approx(131.34, abs=0.01) and summary["speed_score_valid"]
    assert summary["freefall_time"] == pytest.approx(38.8, abs=0.05)
    assert len(summary["drag_segments"]) == 4 and summary["mass"] == 80.0
    assert main(["log", FS2, "--units", "imperial", "--mass", "176.4"]) == 0
    out = capsys.readouterr().out
    assert "13682 ft" in out and "293.79 mph" in out and "176.4 lb" in out  # 4170 m, 131.34 m/s, 80 kg


def test_log_without_a_freefall_says_so(capsys):
    assert main(["log", str(DATA / "fs1-edge-cases" / "landgren-2019-05-18-12-19-30-no-freefall.CSV")]) == 0
    out = capsys.readouterr().out
    assert "note: no freefall" in out and "speed score" not in out


def test_a_file_that_is_not_a_log_is_one_line_on_stderr(capsys):
    assert main(["log", str(DATA / "fs2-speed-with-sensors" / "BAD_CSV_FILE.CSV")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("skydyn log: error: BAD_CSV_FILE.CSV line 1: ")


def test_log_plot_writes_a_png(tmp_path, capsys):
    target = tmp_path / "jump.png"
    assert main(["log", BYRON, "--plot", str(target)]) == 0
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_log_fit_writes_a_scenario_that_reproduces_the_freefall(tmp_path, capsys):
    target = tmp_path / "jump.toml"
    assert main(["log", "fit", BYRON, "--out", str(target)]) == 0
    result = load_scenario(target).spec().simulate()
    assert main(["log", BYRON, "--json"]) == 0
    logged = json.loads(capsys.readouterr().out.splitlines()[-1])
    summary = result.summary
    assert summary.freefall_time == pytest.approx(logged["freefall_time"], abs=0.05)
    assert summary.deploy_altitude == pytest.approx(logged["deploy_altitude"], abs=0.5)
    assert summary.ground_altitude == pytest.approx(logged["ground_elevation"], abs=0.05)
    # the pure-drag canopy sinks at the logged sink rate near the ground (within the density's
    # change over the canopy ride, about 5 %)
    assert summary.impact_speed == pytest.approx(logged["canopy"]["sink_rate"], rel=0.06)
