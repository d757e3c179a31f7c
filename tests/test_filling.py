"""Filling-time inflation laws: the core against the closed forms, scaling, reefing, the presets."""

import dataclasses
import itertools
import math

import numpy as np
import pytest

from skydyn import Canopy, ConstantDensity, Jumper, Scenario, TimeTrigger, simulate
from skydyn.checks import ParameterError
from skydyn.models.filling import (
    StagedInflation,
    filling_inflation,
    nominal_diameter,
    reefed_inflation,
    slider_inflation,
    staged_fraction,
)
from skydyn.models.filling_types import CANOPY_TYPES
from skydyn.presets import CANOPIES, JUMPERS, JUMPS
from skydyn.spec import JumpSpec

FT2 = 0.3048**2


def _opened(law, area=20.0, cd=1.2, density=1.1, speed=50.0, mass=90.0, t_max=40.0):
    """A jumper at ``speed`` [m/s] whose canopy stretches at exit (no delay), in constant air."""
    canopy = Canopy(
        area=area, drag_coefficient=cd, trigger=TimeTrigger(0.0), line_stretch_time=0.0, inflation=law
    )
    jumper = Jumper.from_drag_area(mass, 2 * mass * 9.81 / (density * speed**2))
    scenario = Scenario(
        jumper=jumper,
        canopies=(canopy,),
        exit_altitude=3000.0,
        exit_speed=speed,
        atmosphere=ConstantDensity(density),
    )
    return simulate(scenario, t_max=t_max)


def test_the_core_fills_in_n_d0_over_the_speed_at_line_stretch():
    law = filling_inflation("extended-skirt", 20.0)
    result = _opened(law)
    (opening,) = result.openings()
    t_fill = 12.0 * nominal_diameter(20.0) / 50.0
    assert opening.line_stretch_speed == 50.0
    assert opening.filling_time == pytest.approx(t_fill, rel=1e-15)
    # The series has a point at the kink (a segment ends there): full exactly from t_f on.
    full = result.time[np.flatnonzero(result.inflation >= 1.0)[0]]
    assert full == pytest.approx(t_fill, abs=1e-12)
    # Before it, the drag area grows as (t / t_f)^2.
    early = (result.time > 0) & (result.time < t_fill)
    assert result.inflation[early] == pytest.approx((result.time[early] / t_fill) ** 2, rel=1e-12)


def test_the_core_and_the_python_law_agree_on_a_slider_reefed_opening():
    law = slider_inflation(17.65)
    result = _opened(law, area=17.65, cd=1.5)
    speed_at = lambda t: float(np.interp(t, result.time, result.speed))  # noqa: E731
    t1, disreef, _ = law.stage_times(50.0, 1.1)
    times = law.stage_times(50.0, 1.1, speed_at(disreef), 1.1)
    expected = [staged_fraction(law, t, *times) for t in result.time]
    assert result.inflation == pytest.approx(expected, rel=1e-12, abs=1e-15)
    # The reefed stage holds 4 % of the drag area from t1 to the disreef.
    held = (result.time >= t1) & (result.time <= disreef)
    assert held.sum() > 3 and np.all(result.inflation[held] == law.reefed_fraction)


def test_the_dop853_reference_fills_the_same_way():
    law = slider_inflation(17.65)
    canopy = Canopy(area=17.65, drag_coefficient=1.5, deploy_altitude=900.0, inflation=law)
    scenario = Scenario(
        jumper=Jumper.from_terminal_speed(86.0, 53.6), canopies=(canopy,), exit_altitude=2000.0
    )
    rk4 = simulate(scenario, dt=0.01).openings()[0]
    reference = simulate(scenario, method="dop853").openings()[0]
    assert rk4.filling_time == pytest.approx(reference.filling_time, rel=1e-6)
    assert rk4.peak_load_factor == pytest.approx(reference.peak_load_factor, rel=1e-4)


def test_density_factor_lengthens_the_filling_in_thin_air():
    # Field-test fits multiply t_f by 1.225 / rho: at rho 0.6125 a canopy fills twice as long.
    law = dataclasses.replace(filling_inflation("ribbon", 20.0), density_exponent=1.0)
    for density in (1.225, 0.6125):
        (opening,) = _opened(law, density=density).openings()
        assert opening.filling_time * 50.0 == pytest.approx(
            14.0 * nominal_diameter(20.0) * 1.225 / density, rel=1e-14
        )


def test_at_the_same_speed_a_bigger_canopy_of_the_same_type_fills_longer():
    for kind in CANOPY_TYPES:
        times = [filling_inflation(kind, area).total_time(50.0) for area in (10.0, 20.0, 40.0)]
        assert times[0] < times[1] < times[2], kind
    # Unreefed: t_f = n D0 / v grows as the square root of the area.
    assert filling_inflation("ringslot", 40.0).total_time(50.0) == pytest.approx(
        math.sqrt(2) * filling_inflation("ringslot", 20.0).total_time(50.0), rel=1e-14
    )
    # And in a simulated jump: 120, 190 and 260 ft^2 mains opened at the same speed.
    times = [
        _opened(slider_inflation(s * FT2), area=s * FT2, cd=1.5).openings()[0].filling_time
        for s in (120, 190, 260)
    ]
    assert times[0] < times[1] < times[2]


def test_the_peak_load_falls_with_the_filling_time_at_fixed_drag_area():
    loads = []
    for factor in (0.5, 1.0, 2.0, 4.0):
        law = filling_inflation("flat-circular", 20.0, fill_factor=factor)
        loads.append(_opened(law).openings()[0].peak_force)
    assert loads[0] > loads[1] > loads[2] > loads[3]


def test_a_reefed_round_canopy_opens_in_two_peaks_at_its_disreef_time():
    law = reefed_inflation("extended-skirt", 89.4, reefed_fraction=0.1, disreef_time=3.0)
    result = _opened(law, area=89.4, cd=0.5, mass=136.0)
    t = result.time
    t1 = 12.0 * nominal_diameter(89.4) * math.sqrt(0.1) / 50.0
    assert t1 < 3.0
    reefed = (t >= t1) & (t <= 3.0)
    assert np.all(result.inflation[reefed] == 0.1)
    assert np.all(result.inflation[t > 3.0] > 0.1)
    load = result.drag_area * 0.5 * 1.1 * result.speed**2
    first, second = load[t <= 3.0].max(), load[t > 3.0].max()
    dip = load[(t > t1) & (t <= 3.0)].min()
    assert dip < 0.8 * min(first, second)  # two peaks with a trough between


def test_bad_filling_parameters_are_refused():
    with pytest.raises(ParameterError, match="canopy_type = 'parasail'"):
        filling_inflation("parasail", 20.0)
    with pytest.raises(ParameterError, match=r"reefed_fraction = 1\.5"):
        StagedInflation(10.0, reefed_fraction=1.5)
    with pytest.raises(ParameterError, match=r"fill_factor = 0"):
        JumpSpec(inflation="filling", fill_factor=0.0).to_scenario()


def _fun_jump(canopy: str, law: str | None = None):
    """The fun jump on a canopy preset; with ``law`` given, as the paper models canopies: pure drag
    (C_D 1.5) opening by that law."""
    values = {**JUMPERS["belly"].values, **CANOPIES[canopy].values}
    if law is not None:
        values.update(inflation=law, canopy_kind="drag", canopy_cd=1.5)
    spec = JumpSpec(
        **values, exit_altitude=4115.0, deploy_altitude=914.4, atmosphere="us1976", gravity="9.80665"
    )
    return spec.simulate().openings()[0]


def test_a_student_canopy_opens_softer_than_a_small_one():
    # With the paper's exponential law (tau 0.8 s whatever the size) the bigger canopy pulled harder:
    # 260 ft^2 10.7 g against 120 ft^2 7.2 g (drag over weight). Filling over n D0 it is the other way.
    assert (
        _fun_jump("student-260", "exponential").peak_load_factor
        > 1.4 * _fun_jump("sport-120", "exponential").peak_load_factor
    )
    student, small = _fun_jump("student-260"), _fun_jump("sport-120")  # gliding, filling over n D0
    assert student.peak_load_factor < small.peak_load_factor
    assert student.filling_time > 1.5 * small.filling_time


def test_sport_openings_come_out_at_3_to_5_g_where_the_paper_law_gives_8_to_11():
    # Typical sport openings are 3-5 g (FLIGHT-REFERENCE.md section 3): the fun jump's 190 ft^2 main
    # at 1.0 lb/ft^2; smaller, more loaded mains open harder, bigger ones softer, every size in turn.
    assert 3.0 <= _fun_jump("sport-190").peak_load_factor <= 5.0
    sizes = ("sport-120", "sport-150", "sport-170", "sport-190", "sport-230", "student-260")
    loads = [_fun_jump(canopy).peak_load_factor for canopy in sizes]
    assert all(a > b for a, b in itertools.pairwise(loads)), loads
    for canopy in ("sport-120", "sport-190", "student-260"):
        assert 7.0 <= _fun_jump(canopy, "exponential").peak_load_factor <= 11.0, canopy


def test_every_preset_with_a_filling_law_opens_each_canopy_it_deploys():
    for name in ("sport-jump", "tandem"):
        for opening in JumpSpec(**JUMPS[name].values).simulate().openings():
            assert 1.0 <= opening.peak_load_factor <= 5.0, (name, opening.canopy)
            assert 0.0 < opening.filling_time < 10.0
            assert opening.snatch_force > 0.0 and opening.pflanz_force > 0.0
