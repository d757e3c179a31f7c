"""Opening loads: each canopy's drag force and the load factor, against facts they must obey."""

import numpy as np
import pytest

from skydyn import (
    AadTrigger,
    Canopy,
    ConstantDensity,
    InstantInflation,
    Jumper,
    Scenario,
    TimeTrigger,
    simulate,
)
from skydyn.constants import STANDARD_GRAVITY
from skydyn.studies.paper import paper_scenario


@pytest.mark.parametrize(("dt", "tolerance"), [(0.05, 5e-5), (0.01, 5e-7)])
def test_the_load_factor_is_drag_over_weight_at_the_deceleration_peak(dt, tolerance):
    # With constant gravity, D / m = g + deceleration: the load factor's peak is the summary's
    # peak deceleration (refined on the RK4 solution) plus g / g0.
    result = simulate(paper_scenario(), dt=dt)
    (opening,) = result.openings()
    expected = 9.81 / STANDARD_GRAVITY + result.summary.peak_deceleration_g
    assert opening.peak_load_factor == pytest.approx(expected, rel=tolerance)
    assert opening.peak_load_factor_time == pytest.approx(result.summary.peak_deceleration_time, abs=1e-3)


def test_an_instant_canopy_pulls_hardest_at_line_stretch_with_q_times_its_drag_area():
    canopy = Canopy(area=20.0, drag_coefficient=1.2, deploy_altitude=1000.0, inflation=InstantInflation())
    scenario = Scenario(canopies=(canopy,), exit_altitude=3000.0, atmosphere=ConstantDensity(1.1))
    (opening,) = simulate(scenario).openings()
    assert opening.peak_force_time == opening.line_stretch_time
    q = 0.5 * 1.1 * opening.line_stretch_speed**2
    assert opening.line_stretch_dynamic_pressure == pytest.approx(q, rel=1e-12)
    assert opening.peak_force == pytest.approx(q * canopy.drag_area, rel=1e-12)


def test_every_canopy_that_opens_is_listed_in_order_and_a_released_drogue_pulls_no_more():
    drogue = Canopy(name="drogue", area=1.5, drag_coefficient=1.0, trigger=TimeTrigger(3.0))
    main = Canopy(area=25.0, deploy_altitude=1200.0, releases="drogue")
    result = simulate(Scenario(canopies=(drogue, main), exit_altitude=4000.0))
    first, second = result.openings()
    assert (first.canopy, second.canopy) == ("drogue", "main")
    main_deploy = result.deployments[1].time
    assert first.peak_force_time <= main_deploy and first.peak_load_factor_time <= main_deploy
    assert second.peak_force > first.peak_force and second.peak_load_factor >= 1.0


def test_a_reserve_opened_by_the_aad_is_reported_too():
    reserve = Canopy(name="reserve", area=20.0, trigger=AadTrigger(225.0, 35.0))
    result = simulate(Scenario(jumper=Jumper(90.0), canopies=(reserve,), exit_altitude=3000.0))
    (opening,) = result.openings()
    assert opening.canopy == "reserve" and opening.line_stretch_speed > 35.0
    assert result.to_dict()["openings"][0]["peak_force"] == opening.peak_force


def test_the_summary_prints_each_opening_in_the_units_asked(capsys):
    from skydyn.cli import main

    assert main(["simulate", "--units", "imperial"]) == 0
    out = capsys.readouterr().out
    assert "opening: line stretch at" in out and " psf)" in out and " lbf at " in out
    assert main(["simulate", "--json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert data["openings"][0]["peak_force"] > 5000.0  # N: the paper's 25 m^2 canopy opens at 44 m/s


def test_a_simulate_error_after_imperial_input_states_its_range_in_imperial(capsys):
    from skydyn.cli import main

    assert main(["simulate", "--units", "imperial", "--mass", "3000"]) == 2
    assert "mass = 3000 lb is outside the valid range (0, 2204.623] lb" in capsys.readouterr().err


def test_a_static_line_opening_fills_at_the_speed_through_the_air_not_the_downward_speed():
    """Out of an aircraft at 130 kt, a T-10's lines stretch a second later at about 67 m/s through
    the air while the jumper falls at under 10 m/s: the dynamic pressure, force and snatch come
    from the first."""
    from skydyn import simulate
    from skydyn.spec import JumpSpec

    spec = JumpSpec(
        mass=136.08,
        drag_area=0.5,
        canopy="t10",
        exit_altitude=381.0,
        deploy_altitude=381.0,
        aircraft_speed=66.88,
        jump_run=90.0,
    )
    result = simulate(spec.to_scenario())
    opening = result.openings()[0]
    at = int(np.searchsorted(result.time, opening.line_stretch_time))
    assert result.speed[at] < 10.0 < 60.0 < opening.line_stretch_speed
    assert opening.line_stretch_speed == pytest.approx(result.airspeed[at], rel=1e-12)
    q = 0.5 * result.density[at] * result.airspeed[at] ** 2
    assert opening.line_stretch_dynamic_pressure == pytest.approx(q, rel=1e-12)
    weight = spec.mass * STANDARD_GRAVITY
    assert opening.peak_force > 4.0 * weight  # the opening shock, not the weight under canopy
    assert opening.peak_force == pytest.approx(opening.peak_load_factor * weight, rel=0.1)


def test_a_calm_jump_opens_at_its_downward_speed():
    from skydyn import simulate

    result = simulate(paper_scenario())
    opening = result.openings()[0]
    at = int(np.searchsorted(result.time, opening.line_stretch_time))
    assert opening.line_stretch_speed == result.speed[at]
