"""The horizontal physics: wind, the aircraft's throw, gliding flight and steering, against facts.

- the vertical model is the special case without horizontal motion, to 1e-12;
- Galilean invariance: in a uniform wind the motion relative to the air is the still-air motion;
- the CARP drift rule D = K A V at a constant fall rate;
- the steady glide's closed form, its scaling with wing loading and density;
- RK4 against DOP853 and its observed order through a wind table's levels.
"""

import dataclasses
import math

import numpy as np
import pytest

from skydyn import Canopy, ConstantDensity, Jumper, Scenario, simulate
from skydyn.constants import FOOT
from skydyn.core import layout as L
from skydyn.core.pack import compile_scenarios
from skydyn.core.run import core_functions
from skydyn.models.flight import Aircraft, Steering
from skydyn.models.polar import GlidePolar, steady_glide
from skydyn.models.wind import WindProfile
from skydyn.studies.paper import paper_cases, paper_scenario

KNOT = 1852.0 / 3600.0
RHO = 1.225
#: A sport ram-air canopy's polar for these tests (the numbers need only be plausible).
POLAR = GlidePolar(drag_min=0.10, k=0.25, lift_at_drag_min=0.3, lift_range=(0.2, 1.2))


def _run(scenario, **options):
    return simulate(scenario, **options)


@pytest.mark.parametrize("case", paper_cases(), ids=lambda c: f"{c[1]:g}m2-{c[0]:g}m")
def test_the_full_state_without_horizontal_motion_is_the_vertical_model(case):
    # The same jump through the full state's right-hand side (forced): equal to 1e-12.
    scenario = paper_scenario(case[1], case[0])
    batch = compile_scenarios([scenario, scenario], 0.05, 3000.0)
    batch.jump_i[1, L.JI_HORIZONTAL] = 1
    out = np.empty((2, L.N_OUT))
    status = np.empty(2, dtype=np.int64)
    core_functions(scenario).simulate_jumps(*batch.arrays(), out, status)
    assert status[0] == status[1] == L.STATUS_LANDED
    vertical, full = out[0], out[1]
    for name in ("landing_time", "impact_speed", "max_speed", "deploy_time", "peak_deceleration_g"):
        k = L.OUTPUT_FIELDS.index(name)
        assert full[k] == pytest.approx(vertical[k], rel=1e-12, abs=1e-12), name
    k = L.OUTPUT_FIELDS.index("final_east")
    assert full[k] == 0.0 and full[k + 1] == 0.0


@pytest.mark.parametrize("airspeed", [0.0, 40.0])
def test_a_uniform_wind_carries_the_still_air_jump_along(airspeed):
    # Galilean invariance: the windy jump relative to the air is the calm one; over the ground
    # it is displaced by w t. Drag-only bodies (the paper's jumper and canopy).
    wind = WindProfile.constant(10.0, 300.0)
    aircraft = Aircraft(airspeed=airspeed, heading=90.0)
    calm = _run(Scenario(aircraft=aircraft))
    windy = _run(Scenario(aircraft=aircraft, wind=wind))
    w_east, w_north = wind.at(0.0)
    assert windy.summary.landing_time == pytest.approx(calm.summary.landing_time, rel=1e-12)
    assert windy.summary.impact_speed == pytest.approx(calm.summary.impact_speed, rel=1e-12)
    np.testing.assert_allclose(windy.altitude, calm.altitude, rtol=1e-12)
    t = windy.time
    scale = 1.0 + np.max(np.abs(windy.east)) + np.max(np.abs(windy.north))
    np.testing.assert_allclose(windy.east - w_east * t, calm.east, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(windy.north - w_north * t, calm.north, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(windy.airspeed, calm.airspeed, rtol=1e-10)


def test_drift_at_a_constant_fall_rate_is_the_carp_rule():
    # A jumper at terminal speed in constant-density air, in a uniform wind, leaving with the
    # wind's velocity: D = wind x time, which is the CARP rule D = K A V, K = 156.8 / fall rate
    # (D in m, A in thousands of feet, V in knots; FLIGHT-REFERENCE.md §1).
    jumper = Jumper.from_drag_area(80.0, 0.7)
    fall_rate = jumper.terminal_speed(RHO, 9.81)
    height = 3000.0
    speed_knots = 20.0
    scenario = Scenario(
        jumper=jumper,
        canopies=(),
        exit_altitude=height,
        atmosphere=ConstantDensity(RHO),
        exit_speed=fall_rate,
        wind=WindProfile.constant(speed_knots * KNOT, 270.0),
    )
    s = _run(scenario).summary
    assert s.landing_time == pytest.approx(height / fall_rate, rel=1e-12)
    carp = 156.8 / fall_rate * (height / FOOT / 1000.0) * speed_knots
    assert s.landing_east == pytest.approx(carp, rel=5e-4)  # 156.8 is rounded to 4 digits
    assert s.landing_east == pytest.approx(speed_knots * KNOT * height / fall_rate, rel=1e-12)
    assert abs(s.landing_north) < 1e-9


def _gliding(mass=90.0, area=15.0, density=RHO, cl=0.8, height=1500.0, **options):
    canopy = Canopy.ram_air(area, POLAR, cl, pilot_drag_area=0.4, line_drag_area=0.25, deploy_altitude=height)
    steering = Steering(mode="heading", heading=45.0)
    return Scenario(
        jumper=Jumper(mass=mass),
        canopies=(canopy,),
        exit_altitude=height + 1.0,
        atmosphere=ConstantDensity(density),
        steering=steering,
        gravity=9.81,
        **options,
    )


@pytest.mark.parametrize(
    ("mass", "area", "density"), [(90.0, 15.0, RHO), (120.0, 15.0, RHO), (90.0, 15.0, 0.9)]
)
def test_a_gliding_canopy_settles_on_the_steady_glide(mass, area, density):
    scenario = _gliding(mass, area, density)
    canopy = scenario.canopies[0]
    expected = steady_glide(mass * 9.81, density, canopy.lift_area, canopy.drag_area)
    s = _run(scenario, dt=0.05).summary
    assert s.landing_vertical_speed == pytest.approx(expected.sink_rate, rel=1e-6)
    assert s.landing_ground_speed == pytest.approx(expected.forward_speed, rel=1e-6)
    assert s.landing_airspeed == pytest.approx(expected.airspeed, rel=1e-6)
    # Flown on its heading, 045°.
    assert math.degrees(math.atan2(s.landing_east - s.opening_east, s.landing_north - s.opening_north)) == (
        pytest.approx(45.0, abs=0.5)
    )


def test_sink_scales_with_the_root_of_wing_loading_and_inverse_root_of_density():
    base = _run(_gliding(90.0)).summary.landing_vertical_speed
    heavy = _run(_gliding(90.0 * 1.44)).summary.landing_vertical_speed
    thin = _run(_gliding(90.0, density=RHO / 1.21)).summary.landing_vertical_speed
    # The pilot's drag fades as the canopy inflates, so the steady glide is the canopy system's.
    assert heavy / base == pytest.approx(1.2, rel=1e-6)
    assert thin / base == pytest.approx(1.1, rel=1e-6)


def test_two_sizes_at_one_wing_loading_do_not_fly_alike():
    # The pilot's and the lines' drag over a smaller area: a steeper glide (LeBlanc).
    small = _run(_gliding(mass=60.0, area=10.0)).summary
    big = _run(_gliding(mass=120.0, area=20.0)).summary
    assert small.landing_ground_speed / small.landing_vertical_speed < big.landing_ground_speed / (
        big.landing_vertical_speed
    )


def test_a_canopy_flown_into_the_wind_lands_at_airspeed_less_wind():
    wind = WindProfile.constant(5.0, 200.0)
    scenario = _gliding(wind=wind)
    scenario = dataclasses.replace(scenario, steering=Steering(mode="into_wind"))
    canopy = scenario.canopies[0]
    glide = steady_glide(90.0 * 9.81, RHO, canopy.lift_area, canopy.drag_area)
    r = _run(scenario)
    s = r.summary
    assert s.landing_ground_speed == pytest.approx(glide.forward_speed - 5.0, rel=1e-5)
    heading = math.degrees(math.atan2(r.east_speed[-1], r.north_speed[-1])) % 360.0
    assert heading == pytest.approx(200.0, abs=0.1)  # flying toward where the wind comes from


def _windy_glide(dt, method="rk4"):
    wind = WindProfile.from_reports(
        [0.0, 300.0, 900.0, 3000.0], [3.0, 6.0, 9.0, 15.0], [180.0, 220.0, 250.0, 270.0]
    )
    scenario = Scenario(
        jumper=Jumper(mass=85.0),
        canopies=(Canopy.ram_air(16.0, POLAR, 0.8, 0.4, 0.25, deploy_altitude=1000.0),),
        exit_altitude=3000.0,
        wind=wind,
        aircraft=Aircraft(airspeed=40.0, heading=270.0),
        steering=Steering(mode="pattern"),
        target=(-8000.0, 3000.0),
    )
    return simulate(scenario, method=method, dt=dt, rtol=1e-12, atol=1e-10)


def test_rk4_and_dop853_agree_on_a_windy_gliding_jump():
    rk4 = _windy_glide(0.01).summary
    dop = _windy_glide(0.01, "dop853").summary
    assert rk4.landing_time == pytest.approx(dop.landing_time, abs=1e-4)
    assert math.hypot(rk4.landing_east - dop.landing_east, rk4.landing_north - dop.landing_north) < 1e-3


def test_rk4_keeps_its_order_through_wind_levels_and_pattern_legs():
    reference = _windy_glide(0.01, "dop853").summary
    errors = []
    steps = (0.1, 0.05, 0.025)
    for dt in steps:
        s = _windy_glide(dt).summary
        errors.append(
            math.hypot(s.landing_east - reference.landing_east, s.landing_north - reference.landing_north)
        )
    order = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert order > 3.5, (errors, order)
