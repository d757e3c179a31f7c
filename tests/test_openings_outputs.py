"""Opening outputs: JSON keys, the summary text in both unit systems, ``skydyn openings``, the
added-mass option and a Monte Carlo on packing scatter."""

import json

import numpy as np
import pytest

from skydyn.cli import main
from skydyn.constants import FOOT, POUND_FORCE
from skydyn.openings import openings
from skydyn.presets import JUMPS
from skydyn.spec import JumpSpec

KEYS = (
    "peak_force",
    "peak_load_factor",
    "opening_shock_factor",
    "snatch_force",
    "filling_time",
    "line_stretch_speed",
    "line_stretch_dynamic_pressure",
    "pflanz_force",
)


def _run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert status == 0, err
    return out


def test_simulate_json_gives_every_opening_its_load_filling_and_snatch(capsys):
    data = json.loads(_run(capsys, "simulate", "--preset", "tandem", "--json"))
    assert [o["canopy"] for o in data["openings"]] == ["drogue", "main"]
    for opening in data["openings"]:
        assert set(KEYS) <= set(opening)
        q = opening["line_stretch_dynamic_pressure"]
        assert q == pytest.approx(0.5 * 1.0 * opening["line_stretch_speed"] ** 2, rel=0.25)  # rho ~ 1


def test_the_summary_prints_the_opening_in_lbf_and_psf(capsys):
    spec = JumpSpec(**JUMPS["sport-jump"].values)
    (opening,) = spec.simulate().openings()
    out = _run(capsys, "simulate", "--preset", "sport-jump", "--units", "imperial")
    psf = opening.line_stretch_dynamic_pressure / (POUND_FORCE / FOOT**2)
    assert f"dynamic pressure {psf:.1f} psf" in out
    assert f"peak force {opening.peak_force / POUND_FORCE:.0f} lbf" in out
    assert f"snatch {opening.snatch_force / POUND_FORCE:.0f} lbf" in out
    assert f"fills in {opening.filling_time:.2f} s" in out
    si = _run(capsys, "simulate", "--preset", "sport-jump")
    assert f"snatch {opening.snatch_force:.0f} N, Knacke/Pflanz {opening.pflanz_force:.0f} N" in si


def test_openings_command_tabulates_a_canopy_against_speed_and_altitude(capsys, tmp_path):
    argv = ("openings", "--jumper", "belly", "--canopy", "sport-190", "--speeds", "30,50,70")
    rows = json.loads(_run(capsys, *argv, "--altitudes", "1000,3000", "--json"))
    assert [(r["altitude"], r["deploy_speed"]) for r in rows] == [
        (a, v) for a in (1000.0, 3000.0) for v in (30.0, 50.0, 70.0)
    ]
    for altitude in (1000.0, 3000.0):
        cells = [r for r in rows if r["altitude"] == altitude]
        # A faster deployment fills sooner and snatches harder.
        assert np.all(np.diff([r["filling_time"] for r in cells]) < 0)
        assert np.all(np.diff([r["snatch_force"] for r in cells]) > 0)
    plot = tmp_path / "openings.png"
    text = _run(capsys, *argv, "--altitudes", "3000ft", "--units", "imperial", "--plot", plot)
    assert "deployed at 3000 ft MSL" in text and "peak force [lbf]" in text and "q [psf]" in text
    assert plot.stat().st_size > 10_000


def test_openings_command_refuses_a_jump_without_a_main(capsys):
    assert main(["openings", "--no-canopy"]) == 2
    assert "no main canopy" in capsys.readouterr().err


def test_added_mass_raises_the_canopy_force_by_its_momentum_rate():
    # RocketPy's ellipsoid added mass (a round canopy's hemispheroid), as an option computed along
    # the trajectory: on the sport jump's main as a canopy of pure drag (C_D 1.5) it raises the
    # peak force by about a fifth.
    values = {**JUMPS["sport-jump"].values, "canopy_kind": "drag", "canopy_cd": 1.5}
    result = JumpSpec(**values).simulate()
    (plain,) = openings(result)
    (added,) = openings(result, added_mass=True)
    assert 1.1 < added.peak_force / plain.peak_force < 1.3
    (porous,) = openings(result, added_mass=True, porosity=0.3)
    assert plain.peak_force < porous.peak_force < added.peak_force


def test_a_monte_carlo_on_packing_scatter_spreads_the_opening_load():
    pytest.importorskip("numba")
    from skydyn.studies.montecarlo import Distribution, run_montecarlo

    base = JumpSpec(**JUMPS["sport-jump"].values)
    spread = [Distribution.uniform("fill_factor", 0.7, 1.3), Distribution.uniform("line_stretch", 0.3, 1.0)]
    study = run_montecarlo(base, spread, 64, 1, workers=1)
    load = study.samples["peak_deceleration_g"]
    fill = study.samples["input.fill_factor"]
    rows = {p.percent: p.value for p in study.percentiles["peak_deceleration_g"]}
    assert 1.0 < rows[5.0] < rows[50.0] < rows[95.0] < 5.0
    # A slower fill (larger fill factor) opens softer: the load falls with it.
    assert np.corrcoef(np.argsort(np.argsort(fill)), np.argsort(np.argsort(load)))[0, 1] < -0.8


def test_a_varied_canopy_size_with_a_filling_law_is_built_as_objects():
    # The size sets the filling distances as well as the drag area: the packed fast path, which
    # writes the drag area alone, must not take it.
    from skydyn.engine.varied import pack_varied

    base = JumpSpec(**JUMPS["sport-jump"].values)
    assert pack_varied(base, {"canopy_area": np.array([15.0, 20.0])}) is None
    assert pack_varied(base.replace(inflation="exponential"), {"canopy_area": np.array([15.0, 20.0])})
