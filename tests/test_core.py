"""The core's pieces on problems with known answers: its RK4 step, its Brent root finder and
bounded maximiser against scipy, the interpreted core against the compiled one, and its failures.

These tests also run with numba's JIT disabled (``NUMBA_DISABLE_JIT=1``), for coverage of the
core's source.
"""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq, minimize_scalar

from skydyn import (
    HUMAN_FREEFALL,
    Canopy,
    ConstantDensity,
    IntegrationError,
    Jumper,
    Scenario,
    simulate,
)
from skydyn.core import layout as L
from skydyn.core.interpreted import interpreted_drivers
from skydyn.core.jit import COMPILED
from skydyn.core.maxima import DECELERATION, N_TRACKER
from skydyn.core.pack import compile_scenarios
from skydyn.core.run import open_jump
from skydyn.engine import simulate_summary
from skydyn.models.gravity import GravityModel, Wgs84Gravity
from skydyn.studies.paper import paper_cases, paper_scenario


def examples(count):
    """Hypothesis examples: fewer when the core runs interpreted (``NUMBA_DISABLE_JIT=1``)."""
    return count if COMPILED else max(2, count // 20)


G, MASS, DRAG_AREA, RHO = 9.81, 80.0, 0.7, 1.225
V_T = math.sqrt(2 * MASS * G / (RHO * DRAG_AREA))
FREE_FALL = Scenario(canopies=(), exit_altitude=10000.0, atmosphere=ConstantDensity(RHO))
EPS = 2.220446049250313e-16


def _exact(t, h0=10000.0):
    """The closed-form fall from rest at constant density: (altitude, speed) at t."""
    return h0 - V_T**2 / G * math.log(math.cosh(G * t / V_T)), V_T * math.tanh(G * t / V_T)


def _state(h, v):
    """A state vector at altitude h [m] falling at v [m/s], with no horizontal motion."""
    y = np.zeros(L.N_STATE)
    y[L.ALTITUDE], y[L.DOWNWARD_SPEED] = h, v
    return y


def _step(jump, t, y, dt):
    out = np.asarray(y, dtype=float).copy() if len(y) == L.N_STATE else _state(*y)
    start = out.copy()
    jump.core.rk4_step(t, start, dt, out, np.zeros((6, L.N_STATE)), jump.m)
    return out


def _segment(jump, t=0.0):
    """Deploy what is due at t and fix the segment's piece, as the phase loop does."""
    work = jump.work
    jump.core.deploy_due(
        t, jump.y, jump.acc, jump.book, work[3], work[5], jump.m, np.zeros((4, L.N_H)), np.zeros((4, L.N_D))
    )
    jump.core.fix_piece(jump.y[L.ALTITUDE], jump.m[0][L.Q_GROUND], jump.breakpoints, -1, jump.pieces, jump.m)


def test_one_rk4_step_has_a_fifth_order_local_error():
    jump = open_jump(FREE_FALL)
    _segment(jump)
    start = _exact(2.0)
    errors = []
    for dt in (0.4, 0.2, 0.1, 0.05):
        h, v = _step(jump, 2.0, start, dt)[:2]
        exact = _exact(2.0 + dt)
        errors.append(abs(h - exact[0]) + abs(v - exact[1]))
    orders = [math.log2(a / b) for a, b in itertools.pairwise(errors)]
    assert all(4.8 < order < 5.2 for order in orders), orders


@settings(max_examples=examples(200), deadline=None)
@given(st.floats(300.0, 4000.0), st.floats(0.0, 80.0), st.floats(0.01, 1.0), st.floats(0.05, 0.95))
def test_event_location_is_scipys_brentq_to_the_bit(h0, v0, step, fraction):
    # A level crossed within one step: the core's Brent on the step length against scipy's.
    jump = open_jump(Scenario(canopies=(), exit_altitude=5000.0, atmosphere="us1976"))
    _segment(jump)
    y = _state(h0, v0)
    end = _step(jump, 0.0, y, step)
    level = h0 + fraction * (end[L.ALTITUDE] - h0)
    scratch, hit = np.zeros((6, L.N_STATE)), np.empty(L.N_STATE)

    def value(delta):
        return jump.core.event_value(L.EV_LAYER, 0, level, delta, _step(jump, 0.0, y, delta), scratch, jump.m)

    fa, fb = value(0.0), value(step)
    ours, outcome = jump.core.locate(L.EV_LAYER, 0, level, 0.0, y, step, fa, fb, hit, scratch, jump.m)
    theirs = brentq(value, 0.0, step, xtol=1e-14, rtol=4 * EPS, maxiter=200)
    assert outcome == L.ROOT_OK and ours == theirs
    assert abs(value(ours)) < 1e-9  # the event residual [m]


def _stepping_jumps():
    """Jumps whose canopy opens at exit and is inflating: the paper's law, a logistic one, Mach
    drag with inverse-square gravity, a drag schedule, and one with wind (the full state)."""
    from skydyn import LogisticInflation
    from skydyn.models.gravity import InverseSquareGravity
    from skydyn.models.schedule import DragSchedule
    from skydyn.models.wind import WindProfile

    def opening(**kwargs):
        return Canopy(deploy_altitude=4000.0, line_stretch_time=0.0, **kwargs)

    mach_jumper = Jumper(mass=90.0, drag_coefficient=HUMAN_FREEFALL, area=0.7)
    return [
        Scenario(canopies=(opening(),), exit_altitude=4000.0, atmosphere="nasa-glenn"),
        Scenario(canopies=(opening(inflation=LogisticInflation(1.0, 4.0)),), exit_altitude=4000.0),
        Scenario(
            jumper=mach_jumper, canopies=(opening(),), exit_altitude=4000.0, gravity=InverseSquareGravity()
        ),
        Scenario(
            jumper=Jumper(mass=80.0, drag_schedule=DragSchedule("height", ((4000.0, 0.7), (400.0, 0.4)))),
            canopies=(opening(),),
            exit_altitude=4000.0,
        ),
        Scenario(canopies=(opening(),), exit_altitude=4000.0, wind=WindProfile.constant(8.0, 250.0)),
    ]


@settings(max_examples=examples(200), deadline=None)
@given(
    st.integers(0, 4),
    st.floats(500.0, 3900.0),
    st.floats(0.0, 80.0),
    st.floats(0.0, 6.0),
    st.sampled_from([0.01, 0.05, 0.2]),
    st.floats(0.0, 1.0),
)
def test_the_stepping_loops_step_is_the_plain_step_to_the_bit(which, h, v, t, dt, short):
    """The stepping loop's RK4 (the vertical state's stages on local variables, the full state's
    through the arrays) and the plain step used by event location and the dense output are the same
    operations: the same state to the bit, and k1 of the next step is the derivative there."""
    jump = open_jump(_stepping_jumps()[which])
    _segment(jump)
    m, core = jump.m, jump.core
    y = jump.y.copy()
    y[L.ALTITUDE], y[L.DOWNWARD_SPEED] = h, v
    # The segment's wind and heading, and its piece of the drag schedule, as the phase loop fixes them.
    core.fix_flight(y, jump.jf, jump.ji, jump.winds, m)
    core.fix_schedule(t, y, True, jump.ji, jump.schedule, m[0], m[1])
    assert which != 3 or (m[1][L.QI_SCHEDULE] != L.SCHEDULE_NONE and m[0][L.Q_SCHEDULE_SLOPE] != 0.0)
    assert which != 4 or m[1][L.QI_STATE] == L.N_STATE
    k, stage, y_new = np.zeros((5, L.N_STATE)), np.zeros(L.N_STATE), np.zeros(L.N_STATE)
    core.derivative_at(t, y, k, 0, m)
    # A whole step, or a segment's last one, to its end time (which t + step may miss by an ulp).
    t_new = t + dt if short < 0.5 else t + dt * short
    step = dt if short < 0.5 else t_new - t
    area_end = core.canopy_area_at(t + step, m[1], m[5], m[6], m[7], m[8])
    rho, _, area_new = core.rk4_stages(t, y, step, k, area_end, t_new, y_new, stage, m)
    assert np.array_equal(y_new, _step(jump, t, y, step))
    end = np.zeros((1, L.N_STATE))
    core.derivative_at(t_new, y_new, end, 0, m)
    assert np.array_equal(k[4], end[0])
    assert area_new == core.canopy_area_at(t_new, m[1], m[5], m[6], m[7], m[8]) and rho > 0.0


def test_a_bracket_without_a_sign_change_is_reported():
    jump = open_jump(FREE_FALL)
    _segment(jump)
    y = _state(5000.0, 10.0)
    scratch, hit = np.zeros((6, L.N_STATE)), np.empty(L.N_STATE)
    delta, outcome = jump.core.locate(L.EV_LAYER, 0, 100.0, 0.0, y, 0.1, 1.0, 2.0, hit, scratch, jump.m)
    assert math.isnan(delta) and outcome == L.ROOT_SIGN


@settings(max_examples=examples(40), deadline=None)
@given(st.floats(20.0, 70.0), st.floats(0.3, 2.0), st.sampled_from([0.02, 0.05, 0.1]))
def test_peak_refinement_is_scipys_bounded_minimiser_to_the_bit(speed, tau, dt):
    # A canopy open at exit inflating with time constant tau: its deceleration peaks between
    # output points; the core refines the peak as scipy's bounded Brent does.
    from skydyn import ExponentialInflation

    canopy = Canopy(deploy_altitude=3000.0, line_stretch_time=0.0, inflation=ExponentialInflation(tau))
    jump = open_jump(Scenario(canopies=(canopy,), exit_altitude=3000.0, exit_speed=speed))
    _segment(jump)
    tracker = np.zeros(N_TRACKER)
    scratch, window, dydt = np.zeros((6, L.N_STATE)), np.empty(L.N_STATE), np.empty((1, L.N_STATE))
    t, y = 0.0, jump.y.copy()
    for k in range(int(4 * tau / dt)):
        jump.core.derivative_at(t, y, dydt, 0, jump.m)
        jump.core.track(tracker, k == 0, t, y, -dydt[0, L.DOWNWARD_SPEED], L.N_STATE)
        y, t = _step(jump, t, y, dt), t + dt
    ours = jump.core.refine(DECELERATION, tracker, window, scratch, jump.m)

    def deceleration(tau_):
        return jump.core.window_value(DECELERATION, tau_, tracker, window, scratch, jump.m)

    lo, hi = tracker[2 + 1 + L.N_STATE], tracker[2 + 3 * (1 + L.N_STATE)]
    found = minimize_scalar(
        lambda x: -deceleration(x), bounds=(lo, hi), method="bounded", options={"xatol": 1e-10 * max(1.0, hi)}
    )
    expected = max(
        ((float(found.x), -float(found.fun)), (lo, deceleration(lo)), (hi, deceleration(hi))),
        key=lambda c: c[1],
    )
    assert ours == expected
    assert lo < ours[0] < hi  # inflation peaks inside the window, not at an output point


@pytest.mark.parametrize("case", paper_cases(), ids=lambda c: f"{c[1]:g}m2-{c[0]:g}m")
def test_the_interpreted_core_gives_the_compiled_numbers(case):
    scenario = paper_scenario(case[1], case[0])
    batch = compile_scenarios([scenario], 0.05, 3000.0)
    out = np.empty((2, 1, L.N_OUT))
    status = np.empty((2, 1), dtype=np.int64)
    interpreted_drivers().simulate_jumps(*batch.arrays(), out[0], status[0])
    from skydyn.core import drivers

    drivers.simulate_jumps(*batch.arrays(), out[1], status[1])
    assert np.array_equal(out[0], out[1], equal_nan=True) and status[0, 0] == status[1, 0] == L.STATUS_LANDED


def test_a_series_run_and_a_summary_run_agree_to_the_bit():
    for case in paper_cases():
        scenario = paper_scenario(case[1], case[0])
        assert simulate(scenario).summary == simulate_summary(scenario)


class _Hole(GravityModel):
    """Gravity that is not a number below 1 000 m: the core must stop, not return NaNs."""

    def __call__(self, z):
        return 9.81 if z > 1000.0 else math.nan


def test_a_non_finite_state_is_reported_with_its_time():
    with pytest.raises(IntegrationError, match=r"non-finite at t = \d"):
        simulate(Scenario(gravity=_Hole(), canopies=(), exit_altitude=3000.0))


def test_an_unstable_step_is_refused_with_the_step_needed():
    with pytest.raises(
        IntegrationError, match=r"dt = 0.5 s is too large to be stable .* RK4 needs dt <= 0\.\d+ s"
    ):
        simulate(paper_scenario(), dt=0.5)


@pytest.mark.skipif(not COMPILED, reason="2e6 interpreted steps take minutes")
def test_a_runaway_step_count_is_refused():
    # 2e6 steps of 5e-5 s end 100 s into a 10 km freefall that lasts about 190 s.
    with pytest.raises(IntegrationError, match=r"more than 2e\+06 steps of dt = 5e-05 s by t = 100 s"):
        simulate_summary(Scenario(canopies=(), exit_altitude=10000.0), dt=5e-5)


def _supersonic(drag_area):
    jumper = Jumper(mass=117.9, drag_coefficient=HUMAN_FREEFALL.scaled(drag_area / (0.6 * 0.7)), area=0.7)
    return Scenario(
        jumper=jumper,
        canopies=(Canopy(area=25.1, deploy_altitude=3666.8),),
        exit_altitude=38969.4,
        ground_altitude=1100.0,
        gravity=Wgs84Gravity(33.4),
    )


def test_a_mach_1_crossing_on_a_mach_table_node_is_one_crossing():
    # HUMAN_FREEFALL has a node at Mach 1: the crossing ends a segment there and must not fire
    # again from the new segment's start (supersonic_time once came out as 7e-15 s).
    result = simulate(_supersonic(0.4830508474576271))
    crossings = [e.time for e in result.events if e.name == "mach1"]
    assert len(crossings) == 2 and crossings[1] - crossings[0] > 30.0
    assert result.summary.supersonic_time == pytest.approx(crossings[1] - crossings[0], abs=1e-12)


@settings(max_examples=examples(25), deadline=None)
@given(st.floats(0.42, 0.56), st.sampled_from(["us1976", "nasa-glenn"]))
def test_supersonic_time_is_the_time_between_the_two_mach_1_crossings(drag_area, atmosphere):
    scenario = _supersonic(drag_area)
    scenario = Scenario(**{**scenario.__dict__, "atmosphere": atmosphere})
    summary = simulate_summary(scenario)
    result = simulate(scenario)
    crossings = [e.time for e in result.events if e.name == "mach1"]
    assert summary.max_mach > 1.05 and len(crossings) == 2
    assert summary.supersonic_time == pytest.approx(crossings[1] - crossings[0], abs=1e-9)
    assert summary.supersonic_time > 10.0


def test_the_first_compilation_on_a_machine_is_announced(caplog, monkeypatch):
    from skydyn.core import run

    monkeypatch.setattr(run, "_cached", lambda driver: False)
    monkeypatch.setattr(run, "_READY", set())
    with caplog.at_level("WARNING", logger="skydyn"):
        simulate(paper_scenario())
    messages = [record.getMessage() for record in caplog.records]
    assert any("compiling the core" in m for m in messages) and any("compiled in" in m for m in messages)
    caplog.clear()
    with caplog.at_level("WARNING", logger="skydyn"):
        simulate(paper_scenario())  # said once per process
    assert not caplog.records


def test_a_first_jump_too_long_for_the_quick_try_is_run_compiled(monkeypatch):
    from skydyn.core import run

    compiled = simulate(paper_scenario())
    monkeypatch.setattr(run, "_QUICK", [True])
    monkeypatch.setattr(run, "_compiled_already", lambda: False)
    monkeypatch.setattr(run, "QUICK_STEPS", 100)
    quick = simulate(paper_scenario())
    assert quick.summary == compiled.summary and np.array_equal(quick.speed, compiled.speed)
    assert run._QUICK == []  # tried once per process


class _Blowup(GravityModel):
    """Gravity that overflows a Python float below 1 000 m (compiled code would get inf)."""

    def __call__(self, z):
        return 9.81 if z > 1000.0 else math.exp(1000.0)


def test_python_arithmetic_errors_in_the_interpreted_core_are_integration_errors():
    with pytest.raises(IntegrationError, match="non-finite"):
        simulate(Scenario(gravity=_Blowup(), canopies=(), exit_altitude=3000.0))
