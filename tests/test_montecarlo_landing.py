"""The landing scatter of a Monte Carlo study on a windy jump: ellipses, the probability of landing
near the target, winds as distributions."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from skydyn.cli import main
from skydyn.engine.varied import pack_varied
from skydyn.plotting.montecarlo import figure_landing
from skydyn.spec import JumpSpec, numeric_fields
from skydyn.studies.montecarlo import Distribution, run_montecarlo
from skydyn.studies.montecarlo.landing import clopper_pearson, landing_scatter

WINDY = JumpSpec(
    exit_altitude=2500.0, deploy_altitude=1000.0, wind_speed=8.0, wind_direction=270.0, aircraft_speed=40.0
)


def _inside(points, scatter, ellipse):
    """Which points lie inside ``ellipse`` (Mahalanobis distance from the sample's own moments)."""
    k2 = -2.0 * math.log1p(-ellipse.probability)
    delta = points - np.array(scatter.mean)[:, None]
    inverse = np.linalg.inv(np.array(scatter.covariance))
    return np.einsum("in,ij,jn->n", delta, inverse, delta) <= k2


def test_the_ellipses_of_a_bivariate_normal_sample_hold_50_and_95_percent():
    rng = np.random.default_rng(7)
    bearing = math.radians(30.0)  # the major axis, clockwise from north
    axis = np.array([math.sin(bearing), math.cos(bearing)])
    across = np.array([math.cos(bearing), -math.sin(bearing)])
    n = 200_000
    points = np.outer(axis, rng.normal(0.0, 100.0, n)) + np.outer(across, rng.normal(0.0, 30.0, n))
    points += np.array([[500.0], [-200.0]])
    scatter = landing_scatter(points[0], points[1])
    fifty, ninety_five = scatter.ellipses
    # a fresh sample of the same distribution: the fraction inside is p within 4 binomial sd
    fresh = np.outer(axis, rng.normal(0.0, 100.0, n)) + np.outer(across, rng.normal(0.0, 30.0, n))
    fresh += np.array([[500.0], [-200.0]])
    for ellipse in (fifty, ninety_five):
        p = ellipse.probability
        assert np.mean(_inside(fresh, scatter, ellipse)) == pytest.approx(
            p, abs=4 * math.sqrt(p * (1 - p) / n)
        )
    # semi-axes k sd along the known axes (k^2 = -2 ln(1 - p)), to the sample's 1 % scatter
    assert fifty.semi_major == pytest.approx(math.sqrt(2 * math.log(2)) * 100.0, rel=0.01)
    assert ninety_five.semi_minor == pytest.approx(math.sqrt(-2 * math.log(0.05)) * 30.0, rel=0.01)
    assert fifty.bearing == pytest.approx(30.0, abs=0.5)
    assert fifty.area == pytest.approx(math.pi * fifty.semi_major * fifty.semi_minor, rel=1e-12)


def test_the_probability_interval_contains_the_true_probability():
    sigma, within = 80.0, 100.0
    truth = 1.0 - math.exp(-(within**2) / (2 * sigma**2))  # Rayleigh: 0.542 for an isotropic normal
    for seed in range(5):
        east, north = np.random.default_rng([11, seed]).normal(0.0, sigma, (2, 2000))
        scatter = landing_scatter(east, north, (0.0, 0.0), within)
        assert scatter.low <= truth <= scatter.high
        assert scatter.probability == pytest.approx(truth, abs=4 * math.sqrt(truth * (1 - truth) / 2000))
    # none of n inside: the exact upper end is 1 - (alpha/2)^(1/n) (Clopper & Pearson 1934)
    low, high = clopper_pearson(0, 300)
    assert low == 0.0 and high == pytest.approx(1.0 - 0.025 ** (1.0 / 300), rel=1e-9)


def test_the_wind_fields_are_varied_through_the_object_path():
    assert {"wind_speed", "wind_direction", "wind_scale", "wind_veer"} <= set(numeric_fields())
    assert pack_varied(WINDY, {"wind_speed": np.array([7.0, 9.0])}) is None


@pytest.mark.parametrize("spread", [0.5, 2.0])
def test_the_scatter_grows_with_the_wind_speed_spread(spread):
    """In a uniform wind the jump relative to the air is the still-air jump, so the landing point
    moves downwind by (the wind speed) x (the time in the air): its spread is the wind's spread
    times the landing time, exactly."""
    study = run_montecarlo(
        WINDY, [Distribution.uniform("wind_speed", 8.0 - spread, 8.0 + spread)], samples=64, seed=3, workers=1
    )
    scatter = study.landing
    assert scatter is not None and scatter.count == 64
    landing_time = study.samples["landing_time"]
    assert np.ptp(landing_time) < 1e-9  # the same air-relative jump in every sample
    wind = study.samples["input.wind_speed"]
    sd_east = math.sqrt(scatter.covariance[0][0])
    assert sd_east == pytest.approx(float(np.std(wind, ddof=1)) * landing_time[0], rel=1e-9)
    fifty = scatter.ellipses[0]
    assert fifty.semi_major == pytest.approx(math.sqrt(2 * math.log(2)) * sd_east, rel=1e-9)
    assert fifty.bearing == pytest.approx(90.0, abs=1e-6)  # along the wind, from the west
    assert fifty.semi_minor < 1e-6 and fifty.area < 1e-3


def test_no_spread_is_an_ellipse_of_zero_area():
    study = run_montecarlo(WINDY, [Distribution.choice("wind_speed", [8.0])], samples=16, seed=0, workers=1)
    assert study.landing is not None
    assert all(e.area < 1e-6 and e.semi_major < 1e-6 for e in study.landing.ellipses)
    assert study.landing.inside in (0, 16)


def test_a_vertical_jump_has_no_landing_scatter():
    base = JumpSpec(exit_altitude=1500.0, deploy_altitude=800.0)
    study = run_montecarlo(base, [Distribution.normal("mass", 80.0, 5.0)], samples=16, seed=1, workers=1)
    assert study.landing is None and "landing" not in study.to_dict()


def test_the_cli_reports_the_scatter_in_si_json_and_imperial_text(tmp_path, capsys):
    scenario = tmp_path / "windy.toml"
    scenario.write_text(
        '[jump]\nexit_altitude = "2500 m"\n[canopy]\ndeploy_altitude = "1000 m"\n'
        '[wind]\nspeed = "15 kt"\ndirection = 270\n[aircraft]\nairspeed = "80 kt"\n'
        "[montecarlo]\nsamples = 40\nseed = 1\n"
        'wind_speed = { distribution = "uniform", low = "10 kt", high = "20 kt" }\n'
        'wind_veer = { distribution = "uniform", low = -20, high = 20 }\n'
    )
    args = ["montecarlo", str(scenario), "--workers", "1", "--within", "3000", "--units", "imperial"]
    assert main([*args, "--json"]) == 0
    landing = json.loads(capsys.readouterr().out)["landing"]
    assert landing["within"] == pytest.approx(3000 * 0.3048)  # a bare number in feet, SI in JSON
    assert landing["landed"] == 40 and landing["low"] <= landing["probability"] <= landing["high"]
    assert [e["probability"] for e in landing["ellipses"]] == [0.5, 0.95]
    assert main([*args, "--out", str(tmp_path / "mc")]) == 0
    out = capsys.readouterr().out
    assert "P(within 3000 ft of the target)" in out and "Clopper–Pearson" in out
    assert (tmp_path / "mc" / "landing-scatter.png").read_bytes()[:4] == b"\x89PNG"


def test_the_landing_figure_draws_both_ellipses_and_the_circle():
    study = run_montecarlo(
        WINDY, [Distribution.uniform("wind_direction", 250.0, 290.0)], samples=32, seed=5, workers=1
    )
    ax = figure_landing(study).axes[0]
    labels = [patch.get_label() for patch in ax.patches]
    assert labels[:2] == ["50 % ellipse", "95 % ellipse"] and labels[2].startswith("within 50 m")
    assert ax.patches[1].width == pytest.approx(2 * study.landing.ellipses[1].semi_major)


def test_a_wind_speed_and_direction_drawn_together_from_a_calm_base():
    """Neither field alone makes a wind; drawn together they do, and the samples land downwind."""
    calm = JumpSpec(exit_altitude=2500.0, deploy_altitude=1000.0)
    winds = [
        Distribution.uniform("wind_speed", 5.0, 10.0),
        Distribution.uniform("wind_direction", 200.0, 220.0),
    ]
    study = run_montecarlo(calm, winds, samples=16, seed=1, workers=1)
    assert study.landing is not None
    east, north = study.landing.mean
    # the wind blows from 200-220°, so toward 20-40°: the mean landing lies within that sector
    assert 20.0 <= math.degrees(math.atan2(east, north)) <= 40.0
    with pytest.raises(ValueError, match="wind_speed alone does not give a wind"):
        run_montecarlo(calm, winds[:1], samples=4, seed=1, workers=1)
