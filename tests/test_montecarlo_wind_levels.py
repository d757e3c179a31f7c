"""Winds drawn level by level in a Monte Carlo study: the drawn speeds and directions have the
stated spread, a spread of zero is the deterministic study to the bit, the landing scatter grows
with the spread, the draws follow the study's seeding rules, and bad settings are refused."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from skydyn.checks import ParameterError
from skydyn.cli import main
from skydyn.spec import JumpSpec
from skydyn.studies.montecarlo import Distribution, WindLevels, parse_montecarlo, run_montecarlo
from skydyn.studies.montecarlo.wind_levels import level_reports

KNOT = 1852.0 / 3600.0
#: Forecast levels [ft MSL, kt, deg from]; a calm level at the ground.
LEVELS = ((0, 0, 0), (3000, 12, 250), (6000, 18, 260), (9000, 25, 270), (12000, 30, 275))


@pytest.fixture
def winds(tmp_path):
    path = tmp_path / "winds.csv"
    rows = "".join(f"{z},{v},{d}\n" for z, v, d in LEVELS)
    path.write_text("altitude [ft],speed [kt],direction [deg]\n" + rows)
    return path


def _base(winds, **fields):
    return JumpSpec(
        exit_altitude=3000.0, deploy_altitude=1000.0, wind_table=str(winds), aircraft_speed=40.0, **fields
    )


def _angle(a, b):
    """a - b in degrees, in [-180, 180)."""
    return (np.asarray(a) - b + 180.0) % 360.0 - 180.0


def test_the_drawn_speeds_and_directions_have_the_stated_spread(winds):
    n, sd, spread = 2000, 2.0, 15.0
    study = run_montecarlo(_base(winds), [], samples=n, seed=7, workers=1, wind_levels=WindLevels(sd, spread))
    # With n samples a mean is within 4 sd/sqrt(n) of the truth and an sd within 4/sqrt(2n) of it
    # relative, each but with probability 6e-5.
    for k, (_, speed, direction) in enumerate(LEVELS[1:], start=1):
        drawn = study.samples[f"input.wind_speed[{k}]"]
        turned = _angle(study.samples[f"input.wind_direction[{k}]"], direction)
        assert abs(drawn.mean() - speed * KNOT) < 4 * sd / math.sqrt(n)  # 12 kt is 3 sd: no folding
        assert abs(drawn.std(ddof=1) / sd - 1) < 4 / math.sqrt(2 * n)
        assert abs(turned.mean()) < 4 * spread / math.sqrt(n)
        assert abs(turned.std(ddof=1) / spread - 1) < 4 / math.sqrt(2 * n)
    # The calm level: |ds| from a uniform direction, a half-normal speed of mean sd sqrt(2/pi).
    calm = study.samples["input.wind_speed[0]"]
    half_normal_sd = sd * math.sqrt(1 - 2 / math.pi)
    assert abs(calm.mean() - sd * math.sqrt(2 / math.pi)) < 4 * half_normal_sd / math.sqrt(n)
    counts = np.histogram(study.samples["input.wind_direction[0]"], bins=4, range=(0, 360))[0]
    assert np.all(np.abs(counts - n / 4) < 4 * math.sqrt(n * 3 / 16))  # binomial, p = 1/4


def test_correlated_levels_have_the_exponential_correlation():
    from skydyn.models.wind import WindProfile

    profile = WindProfile.from_reports([0.0, 500.0, 1000.0, 3000.0], [10, 12, 14, 20], [250, 250, 260, 270])
    levels = WindLevels(2.0, 10.0, correlation_length=1000.0)
    n = 20000
    speed, direction, _ = levels.draw(np.random.default_rng(3), n, profile)
    for i, j in ((0, 1), (0, 2), (1, 3)):
        rho = math.exp(-abs(profile.altitudes[i] - profile.altitudes[j]) / 1000.0)
        for errors in (speed, direction):
            r = np.corrcoef(errors[:, i], errors[:, j])[0, 1]
            assert abs(r - rho) < 4 * (1 - rho**2) / math.sqrt(n)  # the sd of a sample correlation
    assert abs(np.corrcoef(speed[:, 1], direction[:, 1])[0, 1]) < 4 / math.sqrt(n)
    assert np.std(speed[:, 2]) == pytest.approx(2.0, rel=4 / math.sqrt(2 * n))


def test_zero_spread_is_the_deterministic_study_to_the_bit(winds):
    base = _base(winds)
    drawn = [Distribution.normal("mass", 85.0, 5.0)]
    plain = run_montecarlo(base, drawn, samples=40, seed=4, workers=1)
    zero = run_montecarlo(base, drawn, samples=40, seed=4, workers=1, wind_levels=WindLevels(0.0, 0.0))
    for name in ("input.mass", "landing_east", "landing_north", "landing_time", "impact_speed", "max_speed"):
        assert np.array_equal(plain.samples[name], zero.samples[name]), name
    speeds, directions = level_reports(base.to_scenario().wind)
    assert np.all(zero.samples["input.wind_speed[3]"] == speeds[3])
    assert np.all(zero.samples["input.wind_direction[3]"] == directions[3])


def test_the_landing_scatter_grows_with_the_spread(winds):
    """A canopy of pure drag drifts with the air: once the throw has decayed its landing point is
    the forecast's less the speed errors integrated over the fall, linear in them; with the same
    seed the errors scale with the sd, and so does the scatter."""
    base = _base(winds)
    axes = [
        run_montecarlo(base, [], samples=200, seed=5, workers=1, wind_levels=WindLevels(sd, 0.0)).landing
        for sd in (1.0, 2.0, 4.0)
    ]
    major = [scatter.ellipses[1].semi_major for scatter in axes]
    assert major[0] > 50.0
    assert major[1] / major[0] == pytest.approx(2.0, rel=0.01)
    assert major[2] / major[1] == pytest.approx(2.0, rel=0.01)
    turned = run_montecarlo(base, [], samples=200, seed=5, workers=1, wind_levels=WindLevels(1.0, 20.0))
    assert turned.landing.ellipses[1].area > axes[0].ellipses[1].area  # direction errors add to it


def test_the_draws_depend_only_on_the_seed_and_the_index(winds):
    base = _base(winds)
    levels = WindLevels(2.0, 10.0)
    one = run_montecarlo(base, [], samples=1100, seed=9, workers=1, wind_levels=levels)
    chunked = run_montecarlo(base, [], samples=1100, seed=9, workers=2, chunk_size=100, wind_levels=levels)
    for name in ("input.wind_speed[2]", "input.wind_direction[4]", "landing_east"):
        assert np.array_equal(one.samples[name], chunked.samples[name]), name
    other = run_montecarlo(base, [], samples=1100, seed=10, workers=1, wind_levels=levels)
    assert not np.array_equal(one.samples["input.wind_speed[2]"], other.samples["input.wind_speed[2]"])


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        (
            {"wind_speed": 8.0, "wind_direction": 270.0},
            "montecarlo.wind_levels needs a wind profile with levels",
        ),
        ({}, "montecarlo.wind_levels needs a wind profile with levels"),
    ],
)
def test_levels_without_a_profile_are_refused(fields, message):
    base = JumpSpec(exit_altitude=3000.0, deploy_altitude=1000.0, aircraft_speed=40.0, **fields)
    with pytest.raises(ParameterError, match=message):
        run_montecarlo(base, [], samples=4, seed=1, workers=1, wind_levels=WindLevels(1.0, 5.0))


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ({"speed_sd": -1}, "montecarlo.wind_levels.speed_sd = -1 m/s is outside the valid range [0, 50] m/s"),
        ({"direction_sd": 200}, "direction_sd = 200 deg is outside the valid range [0, 180] deg"),
        (
            {"speed_sd": 1, "correlation_length": 0},
            "correlation_length = 0 m is outside the valid range (0, 100000] m",
        ),
        ({"speed_sd": "5 m"}, "montecarlo.wind_levels.speed_sd = '5 m' has the dimension of a length"),
        (
            {"direction_sd": "x deg"},
            "direction_sd = 'x deg' is not a quantity: it does not start with a number",
        ),
        ({"direction_sd": "20 m"}, "direction_sd = '20 m' has the dimension of a length, not an angle"),
        ({"speed_sdd": 1}, "unknown key montecarlo.wind_levels.speed_sdd; did you mean 'speed_sd'?"),
        (
            {"speed_sd": 0, "direction_sd": 0},
            "speed_sd and direction_sd are both 0, so the winds would not vary",
        ),
        ("5 kt", "montecarlo.wind_levels = '5 kt' must be a table"),
    ],
)
def test_bad_wind_levels_are_refused(table, message):
    with pytest.raises(ParameterError) as error:
        parse_montecarlo({"wind_levels": table})
    assert message in str(error.value)


def test_units_in_the_table_and_an_imperial_file():
    levels = parse_montecarlo({"wind_levels": {"speed_sd": "5 kt", "direction_sd": "20 deg"}}).wind_levels
    assert levels == WindLevels(5 * KNOT, 20.0)
    imperial = parse_montecarlo({"wind_levels": {"speed_sd": 10, "correlation_length": 3000}}, "imperial")
    assert imperial.wind_levels == WindLevels(10 * 0.44704, 0.0, 3000 * 0.3048)  # mph, ft


def test_a_spread_that_can_draw_a_wind_beyond_the_fastest_is_refused(winds):
    with pytest.raises(ParameterError, match=r"speed_sd = 50 m/s can draw a wind of 415.4 m/s"):
        run_montecarlo(_base(winds), [], samples=4, seed=1, wind_levels=WindLevels(50.0, 0.0))


def test_the_cli_varies_the_levels_from_the_scenario_file(tmp_path, winds, capsys):
    scenario = tmp_path / "mc.toml"
    scenario.write_text(
        f'[jump]\nexit_altitude = 3000\n[canopy]\ndeploy_altitude = 1000\n[wind]\ntable = "{winds}"\n'
        '[aircraft]\nairspeed = "80 kt"\n[montecarlo]\nsamples = 30\nseed = 2\n'
        'wind_levels = { speed_sd = "4 kt", direction_sd = 15 }\n'
    )
    samples = tmp_path / "samples.csv"
    args = ["montecarlo", str(scenario), "--workers", "1", "--no-progress"]
    assert main([*args, "--json", "--samples-csv", str(samples)]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["wind_levels"] == {
        "speed_sd": pytest.approx(4 * KNOT),
        "direction_sd": 15.0,
        "correlation_length": None,
        "levels": 5,
    }
    header = samples.read_text().splitlines()[0]
    assert "input.wind_speed[4] [m/s]" in header and "input.wind_direction[0] [deg]" in header
    assert main([*args, "--units", "imperial"]) == 0
    out = " ".join(capsys.readouterr().out.split())  # the line wraps
    assert "wind at each of 5 levels ~ speed + normal(sd=4.60312 mph), direction + normal(sd=15 deg)" in out
    calm = tmp_path / "calm.toml"
    calm.write_text(scenario.read_text().replace(f'[wind]\ntable = "{winds}"\n', ""))
    assert main([*args[:1], str(calm), *args[2:]]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "montecarlo.wind_levels needs a wind profile with levels" in line
