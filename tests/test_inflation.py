"""Inflation laws: the paper's Eq. 5, the instant limit, and a true logistic curve."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from skydyn.checks import ParameterError
from skydyn.models.inflation import ExponentialInflation, InstantInflation, LogisticInflation, get_inflation

times = st.floats(min_value=-10.0, max_value=100.0, allow_nan=False)


@given(times)
def test_exponential_is_eq5(s):
    law = ExponentialInflation(tau=0.8)
    expected = 1.0 - math.exp(-s / 0.8) if s > 0 else 0.0
    assert law.fraction(s) == pytest.approx(expected, rel=1e-14, abs=1e-16)


def test_exponential_reaches_63_percent_at_tau():
    assert ExponentialInflation(0.8).fraction(0.8) == pytest.approx(1 - math.exp(-1), rel=1e-15)


@given(times, times)
def test_laws_are_monotone_and_bounded(a, b):
    lo, hi = min(a, b), max(a, b)
    for law in (ExponentialInflation(), InstantInflation(), LogisticInflation()):
        assert 0.0 <= law.fraction(lo) <= law.fraction(hi) <= 1.0


def test_logistic_starts_at_zero_and_saturates():
    law = LogisticInflation(midpoint=1.0, rate=5.0)
    assert law.fraction(0.0) == 0.0
    assert law.fraction(1e-9) == pytest.approx(0.0, abs=1e-8)  # continuous at line stretch
    assert law.fraction(20.0) == pytest.approx(1.0, abs=1e-12)
    # Fastest rise at the midpoint: the finite-difference slope peaks there.
    slopes = {s: (law.fraction(s + 1e-4) - law.fraction(s - 1e-4)) / 2e-4 for s in (0.5, 1.0, 1.5)}
    assert slopes[1.0] > slopes[0.5] and slopes[1.0] > slopes[1.5]
    # Slope at the midpoint of a rescaled sigmoid: rate / 4 / (1 - L(0)).
    start = 1.0 / (1.0 + math.exp(5.0))
    assert slopes[1.0] == pytest.approx(5.0 / 4.0 / (1.0 - start), rel=1e-6)


def test_instant_is_a_step_at_line_stretch():
    law = InstantInflation()
    assert law.fraction(-1e-12) == 0.0
    assert law.fraction(0.0) == 1.0


def test_registry_and_errors():
    assert get_inflation("exponential", tau=0.3) == ExponentialInflation(0.3)
    with pytest.raises(ValueError, match="inflation = 'logistc' is not a known model"):
        get_inflation("logistc")
    with pytest.raises(ParameterError, match=r"tau = -1 s is outside the valid range \(0, 600\] s"):
        ExponentialInflation(-1.0)


@pytest.mark.parametrize(
    "law", [ExponentialInflation(0.3), ExponentialInflation(2.5), LogisticInflation(1.0, 5.0)]
)
def test_past_saturation_the_core_returns_what_the_formula_would(law):
    """The core returns 1.0 without evaluating a law once its exponent passes ``SATURATED`` (40:
    e^-40 is below half an ulp of 1); the law's own formula gives exactly 1.0 there too, and on
    either side of the threshold the two agree to the bit."""
    import numpy as np

    from skydyn.core.drag import SATURATED, inflated_fraction

    kind, a, b, start = law.core_model()
    scale = a if b == 0.0 else 1.0 / b  # the exponent is s / tau, or rate (s - midpoint)
    offset = 0.0 if b == 0.0 else a
    for x in np.concatenate([np.linspace(SATURATED - 5.0, SATURATED + 5.0, 2001), [1e3, 1e9]]):
        s = offset + x * scale
        assert inflated_fraction.py_func(kind, a, b, start, 0, s) == law.fraction(s)
        if x >= SATURATED:
            assert law.fraction(s) == 1.0
