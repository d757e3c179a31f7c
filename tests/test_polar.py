"""Tabulated lift polars: the interpolant, its error on a sampled parabola, the steady glide they
fly, and the errors of bad tables.

- the interpolant is scipy's PCHIP to 1e-14 (it is written out so as not to import scipy);
- a table sampled from the sport parabola gives the parabola's C_D, and so its steady glide,
  exactly at a node; between nodes within the Hermite error bound derived below;
- a canopy on a table polar settles on the closed-form glide V = sqrt(2 W / (rho S C_R)),
  tan(gamma) = C_D / C_L;
- bad tables are refused in one line naming the point, the value and the valid range.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from skydyn import Canopy, ConstantDensity, Jumper, Scenario, simulate
from skydyn.checks import ParameterError
from skydyn.cli import main
from skydyn.io.polar_table import read_polar_table
from skydyn.models.flight import Steering
from skydyn.models.polar import SPORT_RAM_AIR, GlidePolar, TabulatedPolar, steady_glide
from skydyn.spec import JumpSpec

RHO = 1.225
G = 9.81
#: The sport polar tabulated every 0.1 in C_L over its range, 0.3 to 1.3.
NODES = tuple(round(0.3 + 0.1 * k, 10) for k in range(11))


def _ram_air(polar, cl=0.93, area=15.8, **options):
    return Canopy.ram_air(area, polar, cl, pilot_drag_area=0.4, line_drag_area=0.5, **options)


@pytest.mark.parametrize("seed", range(6))
def test_the_interpolant_is_scipys_pchip(seed):
    rng = np.random.default_rng(seed)
    n = 2 + seed
    lift = np.cumsum(rng.uniform(0.05, 0.4, n)) - 0.5
    drag = rng.uniform(0.05, 0.6, n) if seed % 2 else 0.08 + 0.4 * (lift - 0.2) ** 2
    polar = TabulatedPolar(tuple(lift), tuple(drag))
    points = np.linspace(lift[0], lift[-1], 401)
    ours = np.array([polar.drag(x) for x in points])
    np.testing.assert_allclose(ours, PchipInterpolator(lift, drag)(points), rtol=1e-14, atol=1e-15)
    # it stays between the values of the points around it: no overshoot below the least drag
    k = np.clip(np.searchsorted(lift, points, side="right") - 1, 0, n - 2)
    assert np.all(ours >= np.minimum(drag[k], drag[k + 1]) - 1e-15)


def test_a_sampled_parabola_is_exact_at_the_nodes_with_the_same_steady_glide():
    table = TabulatedPolar.sampled(SPORT_RAM_AIR, NODES)
    weight = 86.18 * G
    for cl in NODES:
        assert table.drag(cl) == SPORT_RAM_AIR.drag(cl)
        exact, tabulated = _ram_air(SPORT_RAM_AIR, cl), _ram_air(table, cl)
        assert tabulated.drag_coefficient == exact.drag_coefficient
        a = steady_glide(weight, RHO, exact.lift_area, exact.drag_area)
        b = steady_glide(weight, RHO, tabulated.lift_area, tabulated.drag_area)
        assert a == b


def _hermite_bound(polar: GlidePolar, h: float, x0: float, x1: float) -> float:
    """The largest C_D error of PCHIP between nodes x0 and x1 of a table of ``polar`` spaced h.

    On a parabola of curvature k the secants of a uniform table are the slopes at the midpoints,
    f'(x) -+ k h; PCHIP's interior slope, their harmonic mean, is f'(x) - k^2 h^2 / f'(x), and its
    end slope (the three-point formula) is exact. Cubic Hermite interpolation reproduces a
    parabola from exact slopes, so the error is h (H10(t) e0 + H11(t) e1), e the slope errors,
    with |H10|, |H11| <= 4/27: at most 4/27 h (|e0| + |e1|).
    """
    low, high = NODES[0], NODES[-1]

    def slope_error(x: float) -> float:
        if math.isclose(x, low) or math.isclose(x, high):
            return 0.0
        return polar.k**2 * h**2 / abs(2.0 * polar.k * (x - polar.lift_at_drag_min))

    return 4.0 / 27.0 * h * (slope_error(x0) + slope_error(x1))


def test_between_nodes_the_drag_and_the_glide_are_within_the_hermite_bound():
    table = TabulatedPolar.sampled(SPORT_RAM_AIR, NODES)
    weight, worst = 86.18 * G, 0.0
    for x0, x1 in itertools.pairwise(NODES):
        bound = _hermite_bound(SPORT_RAM_AIR, 0.1, x0, x1)
        for cl in np.linspace(x0, x1, 41)[1:-1]:
            error = abs(table.drag(cl) - SPORT_RAM_AIR.drag(cl))
            assert error <= bound * (1 + 1e-9)
            worst = max(worst, error / bound)
            # The glide: tan(gamma) = C_D / C_L moves by dC_D / C_L, the airspeed as C_R^-1/2
            # by at most C_D dC_D / (2 C_R^2) relative.
            exact, tabulated = _ram_air(SPORT_RAM_AIR, cl), _ram_air(table, cl)
            a = steady_glide(weight, RHO, exact.lift_area, exact.drag_area)
            b = steady_glide(weight, RHO, tabulated.lift_area, tabulated.drag_area)
            cd, resultant = exact.drag_coefficient, math.hypot(cl, exact.drag_coefficient)
            assert abs(1 / b.glide_ratio - 1 / a.glide_ratio) <= bound / cl * (1 + 1e-9)
            assert abs(b.airspeed / a.airspeed - 1) <= cd * bound / (2 * resultant**2) * 1.01 + 1e-15
    assert worst > 0.9  # the bound is attained (at t = 1/3 of the first interval), not loose
    assert _hermite_bound(SPORT_RAM_AIR, 0.1, 0.3, 0.4) < 1.4e-4  # under 0.1 % of the C_D, 0.12


def test_a_canopy_on_a_table_polar_settles_on_the_closed_form_glide():
    polar = TabulatedPolar((0.3, 0.55, 0.8, 1.05, 1.3), (0.11, 0.16, 0.24, 0.35, 0.52))
    mass, area, cl = 90.0, 16.0, 0.9
    canopy = Canopy.ram_air(area, polar, cl, pilot_drag_area=0.4, line_drag_area=0.25, deploy_altitude=1500.0)
    scenario = Scenario(
        jumper=Jumper(mass=mass),
        canopies=(canopy,),
        exit_altitude=1501.0,
        atmosphere=ConstantDensity(RHO),
        steering=Steering(mode="heading", heading=45.0),
        gravity=G,
    )
    s = simulate(scenario).summary
    cd = polar.drag(cl) + (0.4 + 0.25) / area
    resultant = math.hypot(cl, cd)
    airspeed = math.sqrt(2 * mass * G / (RHO * area * resultant))
    assert s.landing_airspeed == pytest.approx(airspeed, rel=1e-6)
    assert s.landing_vertical_speed / s.landing_ground_speed == pytest.approx(cd / cl, rel=1e-6)


def test_a_wingsuit_flies_on_a_table_polar_as_on_its_parabola():
    aura = GlidePolar(drag_min=0.1014, k=0.4021, lift_at_drag_min=0.0790, lift_range=(0.0007, 0.9501))
    table = TabulatedPolar.sampled(aura, (0.05, 0.25, 0.45, 0.65, 0.85))
    assert Jumper.flying(77.5, 2.0, table, 0.45) == Jumper.flying(77.5, 2.0, aura, 0.45)


@pytest.mark.parametrize(
    ("lift", "drag", "message"),
    [
        ((0.3,), (0.1,), "1 point(s); a polar table needs at least 2"),
        ((0.3, 0.3), (0.1, 0.2), "C_L[1] = 0.3 is not above the point before it (0.3)"),
        ((0.5, 0.3), (0.1, 0.2), "C_L[1] = 0.3 is not above the point before it (0.5)"),
        ((0.3, 0.6), (0.1, -0.2), "C_D[1] = -0.2 is outside the valid range (0, 5]"),
        ((0.3, 0.6), (0.1, math.nan), "C_D[1] = nan"),
        ((0.3, 0.6, 0.9), (0.1, 0.2), "3 lift and 2 drag coefficients"),
    ],
)
def test_bad_tables_are_refused(lift, drag, message):
    with pytest.raises(ParameterError, match=None) as error:
        TabulatedPolar(lift, drag)
    assert message in str(error.value)


def test_a_trim_lift_coefficient_outside_the_table_is_refused():
    polar = TabulatedPolar((0.3, 0.9), (0.1, 0.2), source="two.csv")
    with pytest.raises(
        ParameterError, match=r"lift coefficient \(polar two.csv\) = 1 is outside the valid range"
    ):
        _ram_air(polar, 1.0)


def _table(tmp_path, text, name="polar.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_polar_csv_is_read_and_flown_from_a_scenario_file(tmp_path, capsys):
    nodes = (0.3, 0.5, 0.7, 0.9, 1.1, 1.3)
    rows = "".join(f"{cl},{SPORT_RAM_AIR.drag(cl)!r}\n" for cl in nodes)
    path = _table(tmp_path, "# the sport polar, sampled\nCL,CD\n" + rows)
    polar = read_polar_table(path)
    assert polar.lift_coefficients == nodes and polar.drag(0.9) == SPORT_RAM_AIR.drag(0.9)
    spec = JumpSpec(canopy_kind="ram-air", canopy_polar=str(path), canopy_lift_coefficient=0.9)
    assert spec.to_scenario().canopy.drag_coefficient == (
        JumpSpec(canopy_kind="ram-air", canopy_lift_coefficient=0.9).to_scenario().canopy.drag_coefficient
    )
    scenario = _table(
        tmp_path,
        f'[jump]\nexit_altitude = 1500\n[canopy]\nkind = "ram-air"\npolar = "{path}"\n'
        "deploy_altitude = 1000\nlift_coefficient = 0.9\n",
        "jump.toml",
    )
    assert main(["simulate", str(scenario), "--json"]) == 0
    capsys.readouterr()
    assert main(["simulate", str(scenario), "--canopy-lift-coefficient", "1.4"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    expected = "canopy_lift_coefficient = 1.4 is outside the valid range [0.3, 1.3]: the trim C_L must lie"
    assert f"{expected} inside polar table" in line


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("cl\n0.3\n0.6\n", "no 'cd' column; a polar table has the columns cl and cd"),
        ("cl,cd [m]\n0.3,0.1\n0.6,0.2\n", "column 'cd [m]': a coefficient has no unit"),
        ("cl,cd\n0.3,0.1\n", "the polar table has 1 row(s); give at least 2 points"),
        ("cl,cd\n0.3,0.1\n0.6,x\n", "line 3: cd = 'x' is not a number"),
        (
            "cl,cd\n0.3,0.1\n0.2,0.2\n",
            "line 3: polar polar.csv C_L[1] = 0.2 is not above the point before it",
        ),
        ("cl,cd\n0.3,0.1\n0.6,-0.2\n", "line 3: polar polar.csv C_D[1] = -0.2 is outside the valid range"),
    ],
)
def test_a_bad_polar_file_is_one_line_naming_the_line(tmp_path, capsys, text, message):
    path = _table(tmp_path, text)
    assert main(["simulate", "--canopy-kind", "ram-air", "--canopy-polar", str(path)]) == 2
    out, err = capsys.readouterr()
    (line,) = err.strip().splitlines()
    assert message in line and "Traceback" not in err and out == ""


def test_a_polar_on_a_drag_canopy_has_no_effect(tmp_path, capsys):
    path = _table(tmp_path, "cl,cd\n0.3,0.1\n0.6,0.2\n")
    assert main(["simulate", "--canopy-polar", str(path)]) == 2
    assert "has no effect with canopy_kind = 'drag'" in capsys.readouterr().err
