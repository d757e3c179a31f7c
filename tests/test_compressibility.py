"""Mach number, the Mach-dependent drag of a human body, and the supersonic bookkeeping."""

import numpy as np
import pytest

from skydyn import Canopy, Jumper, Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.models.aerodynamics import HUMAN_FREEFALL, MachTable


@pytest.fixture(scope="module")
def stratos_like():
    jumper = Jumper(117.9, HUMAN_FREEFALL, 1.0)
    scenario = Scenario(
        jumper=jumper,
        canopies=(Canopy(area=25.1, deploy_altitude=2566.8),),
        exit_altitude=38969.4,
        atmosphere="us1976",
        gravity="inverse-square",
        ground_altitude=1100.0,
    )
    return simulate(scenario, t_max=400.0)


def test_mach_table_interpolates_and_validates():
    table = MachTable((0.0, 1.0, 2.0), (0.5, 0.7, 0.6))
    assert table(0.5) == pytest.approx(0.6) and table(3.0) == 0.6 and table(-1.0) == 0.5
    assert table.scaled(2.0)(1.0) == pytest.approx(1.4)
    with pytest.raises(ParameterError, match="strictly increasing"):
        MachTable((0.0, 0.0), (0.5, 0.6))
    # The default's rise is about a fifth of a smooth body's roughly doubling (Guerster & Walter 2017).
    rise = max(HUMAN_FREEFALL.drag_coefficient) / HUMAN_FREEFALL.subsonic - 1.0
    assert 0.15 < rise < 0.25


def test_mach_series_is_speed_over_local_sound_speed(stratos_like):
    r = stratos_like
    a = r.scenario.air.speed_of_sound(r.altitude)
    np.testing.assert_allclose(r.mach, r.speed / a, rtol=1e-13)
    np.testing.assert_allclose(r.dynamic_pressure, 0.5 * r.density * r.speed**2, rtol=1e-14)


def test_mach_1_crossings_are_located_events(stratos_like):
    r = stratos_like
    crossings = [e for e in r.events if e.name == "mach1"]
    assert len(crossings) == 2
    for event in crossings:
        h, v = event.state
        assert v / r.scenario.air.speed_of_sound(h) == pytest.approx(1.0, abs=1e-9)
    s = r.summary
    assert s.mach1_time == crossings[0].time and s.mach1_altitude == crossings[0].state[0]
    assert s.supersonic_time == pytest.approx(crossings[1].time - crossings[0].time, abs=1e-12)
    assert s.max_mach > 1.0 and crossings[0].time < s.max_mach_time < crossings[1].time


def test_drag_area_follows_the_mach_table(stratos_like):
    r = stratos_like
    freefall = r.phase == "freefall"
    expected = np.array([HUMAN_FREEFALL(m) for m in r.mach[freefall]])
    np.testing.assert_allclose(r.drag_area[freefall], expected, rtol=1e-13)


def test_transonic_drag_rise_slows_the_jumper():
    constant = Jumper(117.9, 0.60, 1.0)
    rising = Jumper(117.9, HUMAN_FREEFALL, 1.0)
    runs = [
        simulate(Scenario(jumper=j, canopies=(), exit_altitude=38969.4), t_max=80.0).summary
        for j in (constant, rising)
    ]
    assert runs[1].max_speed < runs[0].max_speed
    assert runs[1].supersonic_time < runs[0].supersonic_time


def test_rk4_stays_fourth_order_through_mach_table_kinks():
    scenario = Scenario(jumper=Jumper(117.9, HUMAN_FREEFALL, 1.0), canopies=(), exit_altitude=38969.4)
    # The order from RK4's own sequence: y(dt) - y(dt/2) = (1 - 2^-4) C dt^4 + O(dt^5). A DOP853
    # reference is no yardstick below dt = 0.1 s: at rtol 1e-13 it is itself 5e-9 m/s off the
    # limit the RK4 sequence converges to, by an amount that depends on the machine's libm.
    steps = [0.8, 0.4, 0.2, 0.1, 0.05]
    speeds = [simulate(scenario, dt=dt, t_max=70.0).speed[-1] for dt in steps]
    differences = np.abs(np.diff(speeds))
    slope = np.polyfit(np.log(steps[:-1]), np.log(differences), 1)[0]
    assert slope == pytest.approx(4.0, abs=0.1)
    reference = simulate(scenario, method="dop853", rtol=1e-13, atol=1e-12, t_max=70.0)
    assert speeds[-1] == pytest.approx(reference.speed[-1], rel=1e-10)
