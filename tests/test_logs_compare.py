"""A simulated jump beside a FlySight log: the closed loop, a real log against its fitted scenario,
and ``skydyn simulate --compare``."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from skydyn import load_scenario
from skydyn.cli import main
from skydyn.logs import flysight_text, read_track, track_from_text
from skydyn.logs.compare import compare_jump, comparison_text
from skydyn.plotting.compare import figure_compare
from skydyn.spec import JumpSpec

DATA = Path(__file__).parent / "data" / "flysight"
BYRON = str(DATA / "fs1-speed" / "ciurana-2019-05-25-18-12-08.CSV")


@pytest.fixture(scope="module")
def windy():
    """A ram-air jump from an aircraft at 40 m/s in a west wind of 8 m/s, flown into the wind."""
    spec = JumpSpec(
        exit_altitude=3000.0,
        deploy_altitude=1000.0,
        wind_speed=8.0,
        wind_direction=270.0,
        aircraft_speed=40.0,
        canopy_kind="ram-air",
        steering="into_wind",
    )
    return spec.simulate()


@pytest.fixture(scope="module")
def byron_fit(tmp_path_factory):
    """The scenario ``skydyn log fit`` writes for a Byron speed jump, and its simulation."""
    path = tmp_path_factory.mktemp("fit") / "byron.toml"
    assert main(["log", "fit", BYRON, "--out", str(path)]) == 0
    return path, load_scenario(path).spec().simulate()


def test_closed_loop_residuals_are_the_logs_noise(windy):
    """GNSS-like noise of 1.5 m (height, 10-s Gauss-Markov), 0.3 m/s (each velocity, white) and 2 m
    (east and north): the residuals' rms is that noise, plus the exit's timing in freefall."""
    comparison = compare_jump(windy, track_from_text(flysight_text(windy, seed=1)))
    whole = comparison.residuals()
    assert set(whole) == {"height", "vertical_speed", "horizontal_speed", "track"}
    assert whole["height"].rms < 3.0  # measured 1.55 m
    assert 0.25 < whole["vertical_speed"].rms < 0.4  # measured 0.30 m/s: the white noise itself
    assert 0.25 < whole["horizontal_speed"].rms < 0.4  # measured 0.29 m/s
    # The track: the noiseless log's own residual (0.3 m) and 2 m of correlated noise on each axis
    # (2.8 m of distance), which also moves the exit the log finds: at the aircraft's 40 m/s a
    # few hundredths of a second are metres. Measured 5.4 m with this seed; bounded at twice the noise.
    quiet = flysight_text(windy, seed=0, speed_noise=0.0, height_noise=0.0, position_noise=0.0)
    timing = compare_jump(windy, track_from_text(quiet)).residuals()["track"].rms
    assert whole["track"].rms < math.hypot(timing, 2.0 * 2.0 * math.sqrt(2.0))
    assert [p.phase for p in comparison.phases] == ["freefall", "opening", "canopy", "whole jump"]
    events = {name: (logged, simulated) for name, _, logged, simulated in comparison.events}
    logged, simulated = events["landing from exit"]
    assert logged == pytest.approx(simulated, abs=10.0)  # about 518 m downwind of the exit


def test_a_noiseless_log_leaves_only_the_exit_timing(windy):
    text = flysight_text(windy, seed=0, speed_noise=0.0, height_noise=0.0, position_noise=0.0)
    comparison = compare_jump(windy, track_from_text(text))
    canopy = comparison.residuals("canopy")
    # under canopy the 0.1 s by which the log's exit rule (FlySight Viewer's extrapolation along the
    # acceleration at 9.8 m/s) leads the true exit costs 0.1 s x 2.4 m/s of height
    assert canopy["height"].rms < 0.3 and canopy["vertical_speed"].rms < 0.05
    assert canopy["track"].rms < 0.3
    assert comparison.residuals("freefall")["height"].rms < 5.0  # 0.1 s at up to 48 m/s
    events = {name: (logged, simulated) for name, _, logged, simulated in comparison.events}
    assert events["exit height"][0] == pytest.approx(3000.0, abs=0.5)
    assert events["landing from exit"][0] == pytest.approx(events["landing from exit"][1], abs=1.0)


def test_a_real_log_against_its_fitted_scenario(byron_fit):
    """The fitted scenario's one drag area reproduces the freefall time and the deployment height by
    construction; it cannot follow a head-down dive then a belly slow-down, and the residuals say
    where: the log peaks about 21 m/s faster. Its drag schedule follows the dive."""
    path, scheduled = byron_fit
    result = load_scenario(path).spec().replace(drag_schedule=None).simulate()  # the one drag area
    comparison = compare_jump(result, read_track(BYRON))
    events = {name: (logged, simulated) for name, _, logged, simulated in comparison.events}
    logged, simulated = events["freefall time"]
    assert simulated == pytest.approx(logged, abs=0.05)  # 41.39 s
    assert events["deployment height"][1] == pytest.approx(events["deployment height"][0], abs=1.0)
    assert events["exit height"][1] == pytest.approx(events["exit height"][0], abs=0.5)
    logged_peak, simulated_peak = events["max vertical speed"]
    assert logged_peak - simulated_peak == pytest.approx(21.2, abs=0.5)  # 105.6 and 84.4 m/s
    freefall = comparison.residuals("freefall")
    assert freefall["vertical_speed"].rms > 10.0  # measured 12.6 m/s
    assert "track" not in freefall  # a vertical scenario: only the log moves horizontally
    text = comparison_text(comparison)
    assert "freefall time            41.39 s     41.39 s      +0.00 s" in text
    # The file's drag schedule (its fitted segments) follows the dive: 4.6 m/s rms, peak 97.9 m/s.
    followed = compare_jump(scheduled, read_track(BYRON)).residuals("freefall")
    assert followed["vertical_speed"].rms < 0.5 * freefall["vertical_speed"].rms


def test_simulate_compare_prints_the_table_and_json_block(byron_fit, tmp_path, capsys):
    path, _ = byron_fit
    assert main(["simulate", str(path), "--compare", BYRON, "--json"]) == 0
    block = json.loads(capsys.readouterr().out)["compare"]
    assert block["log"] == Path(BYRON).name and block["fixes"] > 900
    assert block["events"]["freefall time"]["log"] == pytest.approx(41.39, abs=0.01)
    assert set(block["residuals"]) == {"freefall", "opening", "canopy", "whole jump"}
    assert math.isfinite(block["residuals"]["whole jump"]["height"]["rms"])
    plot = tmp_path / "compare.png"
    assert main(["simulate", str(path), "--compare", BYRON, "--units", "imperial", "--plot", str(plot)]) == 0
    out = capsys.readouterr().out
    assert "compared with ciurana-2019-05-25-18-12-08.CSV" in out and "height [ft]" in out
    assert plot.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    ("log", "start"),
    [
        (DATA / "fs2-speed-with-sensors" / "BAD_CSV_FILE.CSV", "BAD_CSV_FILE.CSV line 1: "),
        (DATA / "fs1-edge-cases" / "landgren-2019-05-18-12-19-30-no-freefall.CSV", "--compare "),
        (DATA / "no-such-log.CSV", "--compare "),
    ],
)
def test_a_bad_log_is_one_line_and_exit_2(log, start, capsys):
    assert main(["simulate", "--exit-altitude", "1500", "--compare", str(log)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1
    assert captured.err.startswith("skydyn simulate: error: " + start)


def test_the_overlay_plots_both_tracks(windy):
    comparison = compare_jump(windy, track_from_text(flysight_text(windy, seed=1)))
    figure = figure_compare(comparison, windy, units="imperial")
    plan = figure.axes[3]
    assert plan.get_title() == "ground track (north up)" and plan.get_aspect() == 1.0
    simulated = plan.get_lines()[1]
    assert simulated.get_xdata()[-1] == pytest.approx(windy.east[-1] / 0.3048)
