"""Knacke/Pflanz's opening-force method and the snatch: closed forms, the chart, limits."""

import math

import numpy as np
import pytest

from skydyn.checks import ParameterError
from skydyn.models.opening_force import (
    ballistic_parameter,
    drag_integral,
    filling_time,
    mass_ratio,
    moment_fill_constant,
    pflanz_opening,
    steady_force,
    x1_curve,
    x1_factor,
)
from skydyn.models.snatch import SnatchModel, snatch_force

# The corrected worked example (reference notes, FLIGHT-REFERENCE.md section 3): AjoAceite777's
# inputs rho 1.18, m 25 kg, v 24 m/s, C_D0 0.8, S0 12 m^2, C_x 1.4, n 11.7, with D0 = sqrt(4 S0 / pi).
RHO, MASS, SPEED, CD, AREA, CX, N = 1.18, 25.0, 24.0, 0.8, 12.0, 1.4, 11.7
D0 = math.sqrt(4.0 * AREA / math.pi)


def test_the_corrected_worked_example():
    o = pflanz_opening(MASS, CD * AREA, RHO, SPEED, N, D0, CX, exponent=0.5)
    assert pytest.approx(3.909, abs=5e-4) == D0
    assert o.filling_time == pytest.approx(1.91, abs=0.005)
    assert o.ballistic_parameter == pytest.approx(0.0965, abs=5e-5)
    assert o.x1 == pytest.approx(0.215, abs=5e-4)
    assert o.force == pytest.approx(982.0, rel=0.005)  # 980.3 N: X1 to three figures in the notes
    assert o.mass_ratio == pytest.approx(1.404, abs=5e-4)
    assert o.steady_force == pytest.approx(3262.0, rel=5e-4)
    assert o.shock_factor == pytest.approx(CX * o.x1, rel=1e-12)


def test_the_closed_forms():
    t_f = filling_time(N, D0, SPEED)
    assert t_f == N * D0 / SPEED
    a = ballistic_parameter(MASS, CD * AREA, RHO, SPEED, t_f)
    assert a == pytest.approx(2 * MASS / (CD * AREA * RHO * SPEED * t_f), rel=1e-15)
    assert mass_ratio(MASS, CD * AREA, RHO) == pytest.approx(RHO * (CD * AREA) ** 1.5 / MASS, rel=1e-15)
    assert steady_force(RHO, SPEED, CD * AREA) == pytest.approx(0.5 * RHO * SPEED**2 * CD * AREA, rel=1e-15)
    # The moment method: n_gen = v t_f I_D / sqrt(C_D S0), I_D by mass ratio.
    assert [drag_integral(r) for r in (1.4, 0.05, 0.005)] == [0.45, 0.35, 0.2]
    n_gen = moment_fill_constant(SPEED, t_f, CD * AREA, 1.404)
    assert n_gen == pytest.approx(SPEED * t_f * 0.45 / math.sqrt(CD * AREA), rel=1e-15)


@pytest.mark.parametrize("exponent", [0.5, 1.0, 2.0])
def test_x1_reaches_one_in_the_infinite_mass_limit_and_rises_with_the_mass(exponent):
    masses = np.geomspace(0.1, 1e6, 60)
    x1 = [x1_factor(ballistic_parameter(m, 9.6, 1.18, 24.0, 1.91), exponent) for m in masses]
    assert x1[-1] == 1.0 and x1[0] < 0.05
    assert np.all(np.diff(x1) >= 0.0)
    assert all(0.0 < x <= 1.0 for x in x1)


@pytest.mark.parametrize("exponent", [0.5, 1.0, 2.0])
def test_x1_passes_through_every_digitised_point_and_the_table_of_the_notes(exponent):
    a, x1 = x1_curve(exponent)
    assert [x1_factor(p, exponent) for p in a] == pytest.approx(list(x1), rel=1e-12)
    # The reference notes' table, read off the same chart (two to three figures).
    table = {
        0.5: (0.095, 0.142, 0.217, 0.320, 0.485, 0.698, 0.904),
        1.0: (0.044, 0.079, 0.148, 0.261, 0.491, 0.743, 0.917),
        2.0: (0.021, 0.049, 0.121, 0.276, 0.593, 0.844, 0.963),
    }[exponent]
    for ballistic, expected in zip((0.01, 0.03, 0.1, 0.3, 1, 3, 9), table, strict=True):
        assert x1_factor(ballistic, exponent) == pytest.approx(expected, rel=0.03, abs=0.003)


def test_the_second_panel_is_read_at_a_hundred_times_its_axis():
    # Its first points continue the main panel's last ones: A ~ 10 -> 13, X1 0.92 -> 0.94 (n = 1).
    a, x1 = x1_curve(1.0)
    assert np.all(np.diff(a) > 0)
    last_main = int(np.searchsorted(a, 9.2))
    assert a[last_main] == pytest.approx(10.73, abs=0.01) and x1[last_main] == pytest.approx(0.942, abs=1e-3)
    assert x1_factor(20.0, 1.0) == pytest.approx(0.99, abs=0.005)


def test_an_unknown_curve_is_refused():
    with pytest.raises(ParameterError, match="exponent = 3"):
        x1_factor(1.0, 3)


def test_snatch_closed_form_matches_the_spring_damper_solution():
    # Knacke's undamped snatch dv sqrt(k mu), and the Kelvin-Voigt line's peak, against the
    # analytic solution of mu x'' = -k x - c x' sampled on a fine grid.
    for zeta in (0.0, 0.2, 0.5, 0.7):
        model = SnatchModel(3.5, 1e5, zeta, 0.1)
        mu = 3.5 * 85.0 / 88.5
        omega = math.sqrt(1e5 / mu)
        dv = 0.1 * 55.8
        t = np.linspace(0.0, math.pi / omega, 400_001)
        wd = omega * math.sqrt(1 - zeta**2)
        x = dv / wd * np.exp(-zeta * omega * t) * np.sin(wd * t)
        v = dv * np.exp(-zeta * omega * t) * (np.cos(wd * t) - zeta * omega / wd * np.sin(wd * t))
        tension = 1e5 * x + 2 * zeta * math.sqrt(1e5 * mu) * v
        assert snatch_force(model, 55.8, 85.0) == pytest.approx(tension.max(), rel=1e-8)
    assert snatch_force(SnatchModel(3.5, 1e5, 0.0, 0.1), 55.8, 85.0) == pytest.approx(
        dv * math.sqrt(1e5 * mu), rel=1e-14
    )
