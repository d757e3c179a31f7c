"""Tests of the atmosphere models against published tables, closed forms and physical invariants."""

from __future__ import annotations

import math
import re
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from skydyn.checks import ParameterError
from skydyn.io.soundings import read_sounding, write_sounding
from skydyn.models.atmosphere import (
    MODELS,
    US1976,
    ConstantDensity,
    NasaGlenn,
    TabulatedAtmosphere,
    geometric_altitude,
    geopotential_altitude,
    get_atmosphere,
)
from skydyn.models.atmosphere.standard import US1976_LAYER_BASES, US1976_TOP

# --- Published tables of the U.S. Standard Atmosphere 1976 -------------------------------------

# U.S. Standard Atmosphere 1976 every 2 km of geometric altitude Z [m], five significant
# figures: Z, T [K], p [Pa], rho [kg/m^3], a [m/s], mu [Pa s]. Source: Public Domain
# Aeronautical Software (PDAS), "Atmosphere to 86 km by 2 km (SI units)", tables of the
# U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562). T is the molecular-scale temperature.
PDAS_1976_ROWS = [
    (0, "2.8815e2", "1.0132e5", "1.2250e0", "3.4029e2", "1.7894e-5"),
    (2000, "2.7515e2", "7.9501e4", "1.0066e0", "3.3253e2", "1.7260e-5"),
    (4000, "2.6217e2", "6.1660e4", "8.1935e-1", "3.2459e2", "1.6612e-5"),
    (6000, "2.4919e2", "4.7218e4", "6.6011e-1", "3.1645e2", "1.5949e-5"),
    (8000, "2.3622e2", "3.5652e4", "5.2579e-1", "3.0811e2", "1.5271e-5"),
    (10000, "2.2325e2", "2.6500e4", "4.1351e-1", "2.9953e2", "1.4577e-5"),
    (12000, "2.1665e2", "1.9399e4", "3.1194e-1", "2.9507e2", "1.4216e-5"),
    (14000, "2.1665e2", "1.4170e4", "2.2786e-1", "2.9507e2", "1.4216e-5"),
    (16000, "2.1665e2", "1.0353e4", "1.6647e-1", "2.9507e2", "1.4216e-5"),
    (18000, "2.1665e2", "7.5652e3", "1.2165e-1", "2.9507e2", "1.4216e-5"),
    (20000, "2.1665e2", "5.5293e3", "8.8910e-2", "2.9507e2", "1.4216e-5"),
    (22000, "2.1857e2", "4.0475e3", "6.4510e-2", "2.9638e2", "1.4322e-5"),
    (24000, "2.2056e2", "2.9717e3", "4.6938e-2", "2.9772e2", "1.4430e-5"),
    (26000, "2.2254e2", "2.1884e3", "3.4257e-2", "2.9906e2", "1.4538e-5"),
    (28000, "2.2453e2", "1.6162e3", "2.5076e-2", "3.0039e2", "1.4646e-5"),
    (30000, "2.2651e2", "1.1970e3", "1.8410e-2", "3.0171e2", "1.4753e-5"),
    (32000, "2.2849e2", "8.8906e2", "1.3555e-2", "3.0302e2", "1.4859e-5"),
    (34000, "2.3374e2", "6.6341e2", "9.8874e-3", "3.0649e2", "1.5140e-5"),
    (36000, "2.3928e2", "4.9852e2", "7.2579e-3", "3.1010e2", "1.5433e-5"),
    (38000, "2.4482e2", "3.7714e2", "5.3666e-3", "3.1367e2", "1.5723e-5"),
    (40000, "2.5035e2", "2.8714e2", "3.9957e-3", "3.1719e2", "1.6009e-5"),
    (42000, "2.5588e2", "2.1997e2", "2.9948e-3", "3.2067e2", "1.6293e-5"),
    (44000, "2.6140e2", "1.6950e2", "2.2589e-3", "3.2412e2", "1.6573e-5"),
    (46000, "2.6692e2", "1.3134e2", "1.7141e-3", "3.2752e2", "1.6851e-5"),
    (48000, "2.7065e2", "1.0230e2", "1.3167e-3", "3.2980e2", "1.7037e-5"),
    (50000, "2.7065e2", "7.9779e1", "1.0269e-3", "3.2980e2", "1.7037e-5"),
    (52000, "2.6903e2", "6.2215e1", "8.0562e-4", "3.2881e2", "1.6956e-5"),
    (54000, "2.6352e2", "4.8338e1", "6.3900e-4", "3.2543e2", "1.6680e-5"),
    (56000, "2.5802e2", "3.7362e1", "5.0445e-4", "3.2201e2", "1.6402e-5"),
    (58000, "2.5252e2", "2.8724e1", "3.9626e-4", "3.1856e2", "1.6121e-5"),
    (60000, "2.4702e2", "2.1959e1", "3.0968e-4", "3.1507e2", "1.5837e-5"),
    (62000, "2.4153e2", "1.6689e1", "2.4071e-4", "3.1155e2", "1.5551e-5"),
    (64000, "2.3604e2", "1.2606e1", "1.8605e-4", "3.0799e2", "1.5262e-5"),
    (66000, "2.3055e2", "9.4609e0", "1.4296e-4", "3.0439e2", "1.4970e-5"),
    (68000, "2.2507e2", "7.0529e0", "1.0917e-4", "3.0075e2", "1.4675e-5"),
    (70000, "2.1958e2", "5.2209e0", "8.2829e-5", "2.9706e2", "1.4377e-5"),
    (72000, "2.1426e2", "3.8363e0", "6.2373e-5", "2.9344e2", "1.4085e-5"),
    (74000, "2.1035e2", "2.8009e0", "4.6385e-5", "2.9075e2", "1.3868e-5"),
    (76000, "2.0645e2", "2.0333e0", "3.4311e-5", "2.8804e2", "1.3650e-5"),
    (78000, "2.0254e2", "1.4674e0", "2.5239e-5", "2.8530e2", "1.3430e-5"),
    (80000, "1.9864e2", "1.0525e0", "1.8458e-5", "2.8254e2", "1.3208e-5"),
    (82000, "1.9474e2", "7.5009e-1", "1.3418e-5", "2.7975e2", "1.2985e-5"),
    (84000, "1.9084e2", "5.3104e-1", "9.6939e-6", "2.7694e2", "1.2760e-5"),
    (86000, "1.8695e2", "3.7338e-1", "6.9578e-6", "2.7410e2", "1.2533e-5"),
]

# ICAO Standard Atmosphere (identical to the U.S. Standard Atmosphere 1976 below 80 km), six
# significant figures: the exact altitude ("Z" geometric [m] or "H" geopotential [m']), T [K],
# p [Pa], rho [kg/m^3], a [m/s], mu [Pa s]. Source: ICAO, "Manual of the ICAO Standard
# Atmosphere (extended to 80 kilometres)", Doc 7488/3, 3rd edition (1993), Tables 1 and 2.
ICAO_ROWS = [
    ("Z", 0, "288.150", "1.01325e5", "1.22500", "340.294", "1.7894e-5"),
    ("Z", 1000, "281.651", "8.98763e4", "1.11166", "336.435", "1.7579e-5"),
    ("Z", 2000, "275.154", "7.95014e4", "1.00655", "332.532", "1.7260e-5"),
    ("Z", 11000, "216.774", "2.26999e4", "3.64801e-1", "295.154", "1.4223e-5"),
    ("H", 11000, "216.650", "2.26320e4", "3.63918e-1", "295.069", "1.4216e-5"),
    ("Z", 15000, "216.650", "1.21118e4", "1.94755e-1", "295.069", "1.4216e-5"),
    ("Z", 20000, "216.650", "5.52929e3", "8.89097e-2", "295.069", "1.4216e-5"),
    ("H", 20000, "216.650", "5.47487e3", "8.80345e-2", "295.069", "1.4216e-5"),
    ("Z", 25000, "221.552", "2.54921e3", "4.00837e-2", "298.389", "1.4484e-5"),
    ("H", 32000, "228.650", "8.68014e2", "1.32249e-2", "303.131", "1.4868e-5"),
    ("H", 41000, "253.850", "2.42394e2", "3.32646e-3", "319.399", "1.6189e-5"),
    ("H", 47000, "270.650", "1.10906e2", "1.42752e-3", "329.799", "1.7037e-5"),
    ("H", 50000, "270.650", "7.59443e1", "9.77519e-4", "329.799", "1.7037e-5"),
    ("H", 51000, "270.650", "6.69384e1", "8.61600e-4", "329.799", "1.7037e-5"),
    ("H", 61000, "242.650", "1.76605e1", "2.53548e-4", "312.274", "1.5610e-5"),
    ("H", 71000, "214.650", "3.95639e0", "6.42105e-5", "293.704", "1.4106e-5"),
    ("H", 75000, "206.650", "2.06790e0", "3.48604e-5", "288.179", "1.3661e-5"),
    ("H", 80000, "196.650", "8.86272e-1", "1.57004e-5", "281.120", "1.3095e-5"),
]

QUANTITIES = ("temperature", "pressure", "density", "speed_of_sound", "dynamic_viscosity")


def last_digit(printed: str) -> float:
    """One unit in the last printed digit of a table entry."""
    return 10.0 ** Decimal(printed).as_tuple().exponent


def us1976_values(z: float) -> dict[str, float]:
    air = US1976()
    state = air.state(z)
    return {**state._asdict(), "dynamic_viscosity": air.dynamic_viscosity(z)}


@pytest.mark.parametrize("row", PDAS_1976_ROWS, ids=lambda row: f"Z={row[0]}")
def test_us1976_reproduces_the_1976_tables_to_their_last_digit(row):
    # The tables print five figures; their own rounding leaves the model within one unit
    # of the last one (measured: at most 0.52 of a unit, for p at 68 km).
    z, *printed = row
    model = us1976_values(float(z))
    for quantity, entry in zip(QUANTITIES, printed, strict=True):
        assert abs(model[quantity] - float(entry)) <= last_digit(entry), (quantity, entry, model[quantity])


@pytest.mark.parametrize("row", ICAO_ROWS, ids=lambda row: f"{row[0]}={row[1]}")
def test_us1976_reproduces_the_icao_tables(row):
    kind, altitude, *printed = row
    z = float(altitude) if kind == "Z" else geometric_altitude(float(altitude))
    model = us1976_values(z)
    # ICAO takes M0 = 28.964420 kg/kmol where the 1976 standard takes 28.9644, so its
    # pressures and densities drift from the standard's by up to 9e-6 at 80 km, and its
    # speeds of sound by 4e-7 (one unit of the sixth figure at worst).
    tolerance = {
        "temperature": lambda entry: 0.5 * last_digit(entry),
        "pressure": lambda entry: 2e-5 * float(entry),
        "density": lambda entry: 2e-5 * float(entry),
        "speed_of_sound": last_digit,
        "dynamic_viscosity": last_digit,
    }
    for quantity, entry in zip(QUANTITIES, printed, strict=True):
        assert abs(model[quantity] - float(entry)) <= tolerance[quantity](entry), (quantity, entry)


def test_us1976_base_pressures_match_the_published_ones():
    # NOAA-S/T 76-1562: pressures at the bases 11, 20, 32, 47, 51 and 71 km', as printed.
    published = ["22632.1", "5474.89", "868.02", "110.91", "66.94", "3.96"]
    for layer, entry in zip(US1976.layers[1:], published, strict=True):
        assert abs(layer.pressure_scale - float(entry)) <= 0.5 * last_digit(entry)
    air = US1976()
    for base, entry in zip(US1976_LAYER_BASES[1:], published, strict=True):
        assert abs(air.pressure(geometric_altitude(base)) - float(entry)) <= 0.5 * last_digit(entry)


def test_us1976_layers_join_continuously():
    # Each base pressure is the layer below integrated to its top: T and p are continuous.
    air = US1976()
    for base in (*US1976_LAYER_BASES[1:], US1976_TOP):
        z = geometric_altitude(base)
        below, above = air.state(z * (1 - 1e-12)), air.state(z * (1 + 1e-12))
        assert below.temperature == pytest.approx(above.temperature, rel=1e-9)
        assert below.pressure == pytest.approx(above.pressure, rel=1e-9)


def test_us1976_is_hydrostatic():
    # dp/dH = -g0 p M0 / (R* T) in geopotential altitude, at points inside every layer.
    air = US1976()
    g0 = 9.80665
    for h in (-900.0, 5000.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0, 80000.0):
        step = 1.0
        p_up, p_down = air.pressure(geometric_altitude(np.array([h + step, h - step])))
        slope = (p_up - p_down) / (2 * step)
        state = air.state(geometric_altitude(h))
        expected = -g0 * state.pressure / (air.gas_constant * state.temperature)
        assert slope == pytest.approx(expected, rel=1e-7)


def test_us1976_constants_and_range():
    air = get_atmosphere("us1976")
    assert isinstance(air, US1976)
    assert air.gas_constant == 8314.32 / 28.9644
    assert (air.min_altitude, air.max_altitude) == (-1000.0, 86000.0)
    # 86 km geometric is the standard's 84.8520 km' geopotential.
    assert geopotential_altitude(86000.0) == pytest.approx(84852.0, abs=0.05)
    z = np.linspace(-1000.0, 86000.0, 101)
    np.testing.assert_allclose(geometric_altitude(geopotential_altitude(z)), z, rtol=0, atol=1e-8)


def test_dynamic_viscosity_follows_sutherland_in_every_model():
    # 1.7894e-5 Pa s at 288.15 K (NOAA-S/T 76-1562); Sutherland with beta, S at any temperature.
    assert ConstantDensity().dynamic_viscosity(3000.0) == pytest.approx(1.7894e-5, abs=0.5e-9)
    for air in (US1976(), NasaGlenn(), US1976(temperature_offset=20.0)):
        z = np.linspace(0.0, 40000.0, 9)
        t = air.temperature(z)
        np.testing.assert_allclose(air.dynamic_viscosity(z), 1.458e-6 * t**1.5 / (t + 110.4), rtol=1e-14)
    # Viscosity of a gas rises with temperature, so a hot day's air is more viscous.
    assert US1976(temperature_offset=20.0).dynamic_viscosity(0.0) > US1976().dynamic_viscosity(0.0)


# --- Scalars, arrays and the valid range -------------------------------------------------------


def table_model() -> TabulatedAtmosphere:
    air = US1976()
    z = np.linspace(-500.0, 30000.0, 62)
    return TabulatedAtmosphere(z, air.pressure(z), temperature=air.temperature(z))


def density_table_model() -> TabulatedAtmosphere:
    air = US1976()
    z = np.linspace(0.0, 45000.0, 46)
    return TabulatedAtmosphere(z, air.pressure(z), density=air.density(z))


MODEL_FACTORIES = {
    "us1976": US1976,
    "us1976-hot": lambda: US1976(temperature_offset=25.0),
    "nasa-glenn": NasaGlenn,
    "nasa-glenn-cold": lambda: NasaGlenn(temperature_offset=-30.0),
    "constant": ConstantDensity,
    "table-temperature": table_model,
    "table-density": density_table_model,
}
METHODS = ("temperature", "pressure", "density", "speed_of_sound", "dynamic_viscosity")


@pytest.mark.parametrize("model", MODEL_FACTORIES)
def test_scalars_give_floats_and_arrays_keep_their_shape(model):
    air = MODEL_FACTORIES[model]()
    inside = 0.5 * (air.min_altitude + min(air.max_altitude, 30000.0))
    for method in METHODS:
        for scalar in (inside, int(inside), np.float64(inside), np.array(inside)):
            assert type(getattr(air, method)(scalar)) is float
        for shape in ((0,), (3,), (2, 3), (2, 1, 4)):
            z = np.full(shape, inside)
            values = getattr(air, method)(z)
            assert isinstance(values, np.ndarray)
            assert values.shape == shape
            if values.size:
                assert np.all(values == getattr(air, method)(inside))
    assert all(type(q) is float for q in air.state(inside))
    assert all(q.shape == (2, 2) for q in air.state(np.full((2, 2), inside)))
    assert air.density([inside, inside]).shape == (2,)


@pytest.mark.parametrize("model", MODEL_FACTORIES)
def test_out_of_range_and_nan_altitudes_raise_naming_the_limits(model):
    air = MODEL_FACTORIES[model]()
    limits = f"[{air.min_altitude:g}, {air.max_altitude:g}] m"
    fast = air.density_function()
    for bad in (air.min_altitude - 1.0, air.max_altitude + 1.0, math.nan, math.inf, -math.inf):
        for method in METHODS:
            with pytest.raises(ValueError, match=re.escape(limits)):
                getattr(air, method)(bad)
        with pytest.raises(ValueError, match=re.escape(limits)):
            air.density(np.array([[air.min_altitude, bad]]))
        with pytest.raises(ValueError, match=re.escape(limits)):
            fast(bad)
    # The limits themselves are valid.
    for edge in (air.min_altitude, air.max_altitude):
        assert fast(edge) == pytest.approx(air.density(edge), rel=1e-14)


def test_us1976_limits_are_the_documented_ones():
    air = US1976()
    with pytest.raises(ValueError, match=r"altitude = 86001 m is outside the us1976 .*\[-1000, 86000\] m"):
        air.density(86001.0)
    with pytest.raises(ValueError, match=r"altitude = nan m .*\[-1000, 86000\] m"):
        air.density_function()(math.nan)


@settings(max_examples=300, deadline=None)
@given(
    model=st.sampled_from(sorted(MODEL_FACTORIES)),
    fraction=st.floats(min_value=0.0, max_value=1.0),
)
def test_fast_density_function_equals_the_vectorised_density(model, fraction):
    air = MODEL_FACTORIES[model]()
    z = air.min_altitude + fraction * (min(air.max_altitude, 86000.0) - air.min_altitude)
    z = min(max(z, air.min_altitude), air.max_altitude)
    assert air.density_function()(z) == pytest.approx(air.density(z), rel=1e-14, abs=0)


@settings(max_examples=50, deadline=None)
@given(
    model=st.sampled_from(sorted(MODEL_FACTORIES)),
    fractions=st.lists(st.floats(min_value=0.0, max_value=1.0), min_size=1, max_size=40),
)
def test_vectorised_density_equals_the_fast_one_elementwise(model, fractions):
    air = MODEL_FACTORIES[model]()
    span = air.max_altitude - air.min_altitude
    z = np.clip(air.min_altitude + np.array(fractions) * span, air.min_altitude, air.max_altitude)
    fast = air.density_function()
    np.testing.assert_allclose(air.density(z), [fast(float(x)) for x in z], rtol=1e-14, atol=0)


@pytest.mark.parametrize(
    ("name", "offset"),
    [("us1976", 0.0), ("us1976", -30.0), ("us1976", 25.0), ("nasa-glenn", 0.0), ("nasa-glenn", -15.0)],
)
def test_the_layer_power_as_exp_of_a_log_is_within_2e15_of_the_power(name, offset):
    """The scalar density (the core's operations) takes (T/T_ref)^n as exp(n ln(T/T_ref)); the
    vectorised one takes numpy's power. Each rounds a few times (ln, the product n ln, exp, the
    quotient; |n ln(T/T_ref)| is at most 3.02 on these layers, so the product's rounding is at
    most 4.5e-16 of the result): together within 2e-15. Measured: 7.8e-16 at most."""
    air = get_atmosphere(name, temperature_offset=offset)
    z = np.linspace(air.min_altitude, air.max_altitude, 20_001)
    fast = air.density_function()
    error = np.abs(np.array([fast(float(x)) for x in z]) / air.density(z) - 1.0)
    assert error.max() <= 2e-15


# --- Hot and cold days -------------------------------------------------------------------------


@pytest.mark.parametrize("factory", [US1976, NasaGlenn])
@pytest.mark.parametrize("offset", [-100.0, -15.0, 10.0, 100.0])
def test_temperature_offset_shifts_temperature_and_keeps_pressure(factory, offset):
    standard, day = factory(), factory(temperature_offset=offset)
    z = np.linspace(-1000.0, 47000.0, 97)
    np.testing.assert_allclose(day.temperature(z), standard.temperature(z) + offset, rtol=1e-15, atol=1e-12)
    np.testing.assert_array_equal(day.pressure(z), standard.pressure(z))
    # Same pressure, different temperature: the gas law scales the density by T_std / T.
    t = standard.temperature(z)
    np.testing.assert_allclose(day.density(z), standard.density(z) * t / (t + offset), rtol=1e-14)
    np.testing.assert_allclose(
        day.speed_of_sound(z), np.sqrt(1.4 * day.gas_constant * (t + offset)), rtol=1e-14
    )
    fast = day.density_function()
    np.testing.assert_allclose([fast(x) for x in z], day.density(z), rtol=1e-14)
    assert day.temperature_offset == offset


def test_hot_day_air_is_thinner_and_cold_day_air_denser():
    hot, cold, standard = (get_atmosphere("us1976", temperature_offset=dt) for dt in (20.0, -15.0, 0.0))
    for z in (0.0, 3000.0, 12000.0, 39000.0):
        assert hot.density(z) < standard.density(z) < cold.density(z)
    # ISA+20 at sea level: 1.225 * 288.15 / 308.15 = 1.1455 kg/m^3.
    assert hot.density(0.0) == pytest.approx(1.225 * 288.15 / 308.15, rel=1e-5)
    assert NasaGlenn(temperature_offset=10).temperature(0.0) == pytest.approx(298.14, abs=1e-12)


@pytest.mark.parametrize("offset", [-100.5, 100.5, math.nan, math.inf, "warm"])
def test_temperature_offset_out_of_range_is_rejected(offset):
    for factory in (US1976, NasaGlenn):
        with pytest.raises(ParameterError, match=r"temperature_offset = .* valid range \[-100, 100\] K"):
            factory(temperature_offset=offset)
    with pytest.raises(ParameterError, match="temperature_offset"):
        get_atmosphere("us1976", temperature_offset=offset)


def test_temperature_offset_appears_in_repr():
    assert repr(US1976()) == "US1976()"
    assert repr(NasaGlenn(temperature_offset=-15)) == "NasaGlenn(temperature_offset=-15.0)"


# --- Measured profiles -------------------------------------------------------------------------


def us1976_grid(top: float = 40000.0) -> np.ndarray:
    """Every 100 m from 0 to ``top``, plus the layer bases, where the temperature has a kink."""
    bases = geometric_altitude(np.array([b for b in US1976_LAYER_BASES if 0.0 < b < top]))
    return np.union1d(np.arange(0.0, top + 1.0, 100.0), bases)


@pytest.mark.parametrize("given_as", ["temperature", "density"])
def test_tabulated_us1976_reproduces_us1976_between_nodes(given_as):
    air = US1976()
    z = us1976_grid()
    table = TabulatedAtmosphere(z, air.pressure(z), **{given_as: getattr(air, given_as)(z)})
    assert (table.min_altitude, table.max_altitude) == (0.0, 40000.0)
    # Exact at the nodes, but for the gas constants: the table's 287.05287 J/(kg K) (dry air, ICAO)
    # is 7e-7 below the 1976 standard's R*/M0, so the quantity it derives differs by that ratio.
    ratio = air.gas_constant / 287.05287
    np.testing.assert_allclose(table.pressure(z), air.pressure(z), rtol=1e-13)
    if given_as == "temperature":
        np.testing.assert_allclose(table.temperature(z), air.temperature(z), rtol=1e-13)
        np.testing.assert_allclose(table.density(z), air.density(z) * ratio, rtol=1e-13)
    else:
        np.testing.assert_allclose(table.density(z), air.density(z), rtol=1e-13)
        np.testing.assert_allclose(table.temperature(z), air.temperature(z) * ratio, rtol=1e-13)
    # Midway between nodes, the worst place for linear interpolation: measured 5.1e-6 from the
    # temperature table, 4.7e-6 from the density table (the curvature of ln p over 100 m).
    middle = 0.5 * (z[1:] + z[:-1])
    error = np.abs(table.density(middle) / air.density(middle) - 1.0)
    assert error.max() < 1e-5
    np.testing.assert_allclose(table.pressure(middle), air.pressure(middle), rtol=1e-5)
    np.testing.assert_allclose(table.temperature(middle), air.temperature(middle), rtol=1e-5)
    fast = table.density_function()
    np.testing.assert_allclose([fast(x) for x in middle], table.density(middle), rtol=1e-14)


def test_tabulated_interpolates_ln_p_and_t_linearly():
    # Two rows: ln p and T are straight lines between them, rho from the gas law with R = 287.05287.
    table = get_atmosphere(
        "table", altitude=[1000.0, 2000.0], pressure=[90000.0, 80000.0], temperature=[280.0, 270.0]
    )
    assert table.name == "table"
    assert table.pressure(1500.0) == pytest.approx(math.sqrt(90000.0 * 80000.0), rel=1e-14)
    assert table.temperature(1250.0) == pytest.approx(277.5, rel=1e-14)
    assert table.density(1500.0) == pytest.approx(math.sqrt(9e4 * 8e4) / (287.05287 * 275.0), rel=1e-14)
    with pytest.raises(ValueError, match=r"\[1000, 2000\] m"):
        table.density(999.0)
    by_density = TabulatedAtmosphere([0.0, 1000.0], [1e5, 9e4], density=[1.2, 1.1])
    assert by_density.density(500.0) == pytest.approx(math.sqrt(1.2 * 1.1), rel=1e-14)
    assert by_density.temperature(0.0) == pytest.approx(1e5 / (287.05287 * 1.2), rel=1e-14)


@pytest.mark.parametrize("given_as", ["temperature", "density"])
def test_csv_round_trip(tmp_path, given_as):
    air = US1976()
    z = np.linspace(0.0, 39000.0, 40) + 0.1
    table = TabulatedAtmosphere(z, air.pressure(z), **{given_as: getattr(air, given_as)(z)})
    path = write_sounding(table, tmp_path / "sounding.csv")
    assert path.read_text().splitlines()[0] == (
        f"altitude [m],pressure [Pa],{given_as} [{'K' if given_as == 'temperature' else 'kg/m^3'}]"
    )
    again = read_sounding(path)
    probe = np.linspace(z[0], z[-1], 333)
    for quantity in ("temperature", "pressure", "density"):
        np.testing.assert_allclose(
            getattr(again, quantity)(probe), getattr(table, quantity)(probe), rtol=1e-15
        )
    assert (again.min_altitude, again.max_altitude) == (table.min_altitude, table.max_altitude)


def test_csv_header_variants_are_read(tmp_path):
    # A sounding as a weather-balloon file might give it: comments, blank lines, other columns,
    # any order and case, units optional.
    path = tmp_path / "balloon.csv"
    path.write_text(
        "# Sounding, launch 06:00 UTC\n"
        "\n"
        "Temperature [K], relative humidity [%], PRESSURE, Altitude [m]\n"
        "290.0, 40, 95000, 500\n"
        "# cloud base\n"
        "283.5, 80, 88000, 1200\n"
        "\n"
        "277.0, 20, 81000, 1900\n"
    )
    table = read_sounding(str(path))
    assert (table.min_altitude, table.max_altitude) == (500.0, 1900.0)
    assert table.temperature(1200.0) == pytest.approx(283.5)
    assert table.pressure(1900.0) == pytest.approx(81000.0)
    path.write_text("altitude [m],density [kg/m3],pressure [pa]\n0,1.2,100000\n100,1.19,98800\n")
    assert read_sounding(path).density(100.0) == pytest.approx(1.19)
    # Spreadsheets often begin a UTF-8 file with a byte-order mark.
    path.write_bytes(b"\xef\xbb\xbfaltitude,pressure,temperature\r\n0,1e5,288\r\n100,9.9e4,287\r\n")
    assert read_sounding(path).temperature(50.0) == pytest.approx(287.5)


HEADER = "altitude [m],pressure [Pa],temperature [K]\n"
CSV_REJECTIONS = {
    "no rows": (HEADER, r"at least 2 rows, got 0"),
    "one row": (HEADER + "0,101325,288.15\n", r"at least 2 rows, got 1"),
    "empty file": ("# nothing\n\n", r"no header row"),
    "repeated altitude": (HEADER + "0,101325,288\n0,100000,287\n", r"altitude must increase strictly"),
    "falling altitude": (HEADER + "100,101325,288\n0,100000,287\n", r"altitude must increase strictly"),
    "no pressure column": ("altitude [m],temperature [K]\n0,288\n100,287\n", r"no 'pressure' column"),
    "no altitude column": ("height [m],pressure [Pa],temperature [K]\n0,1e5,288\n", r"no 'altitude' column"),
    "no temperature or density": ("altitude,pressure\n0,1e5\n100,9.9e4\n", r"exactly one of .* got neither"),
    "both temperature and density": (
        "altitude,pressure,temperature,density\n0,1e5,288,1.2\n100,9.9e4,287,1.19\n",
        r"exactly one of .* got both",
    ),
    "column twice": ("altitude,pressure,pressure,temperature\n0,1,1,288\n", r"'pressure' appears twice"),
    "feet": ("altitude [ft],pressure [Pa],temperature [K]\n0,1e5,288\n", r"'altitude \[ft\]' is not in SI"),
    "hectopascal": ("altitude,pressure [hPa],temperature\n0,1000,288\n", r"give pressure in \[Pa\]"),
    "celsius": ("altitude,pressure,temperature [degC]\n0,1e5,15\n", r"give temperature in \[K\]"),
    "text cell": (HEADER + "0,101325,288\n100,high,287\n", r"line 3: pressure = 'high' is not a number"),
    "empty cell": (HEADER + "0,101325,288\n100,100000\n", r"line 3: temperature = '' is not a number"),
    "nan pressure": (HEADER + "0,nan,288\n100,100000,287\n", r"pressure = nan Pa in row 1 must be finite"),
    "zero pressure": (
        HEADER + "0,101325,288\n100,0,287\n",
        r"pressure = 0 Pa in row 2 must be finite and pos",
    ),
    "negative temperature": (HEADER + "0,101325,-1\n100,100000,287\n", r"temperature = -1 K in row 1"),
    "infinite altitude": (
        HEADER + "0,101325,288\ninf,100000,287\n",
        r"altitude = inf m in row 2 must be finite",
    ),
    "negative density": (
        "altitude,pressure,density\n0,101325,1.2\n100,100000,-1.1\n",
        r"density = -1.1 kg/m\^3 in row 2",
    ),
    "rising pressure": (
        HEADER + "0,101325,288\n100,100000,287\n200,100500,286\n",
        r"pressure must decrease with altitude: pressure = 100500 Pa at 200 m \(row 3\)",
    ),
    "constant pressure": (HEADER + "0,101325,288\n100,101325,287\n", r"pressure must decrease"),
}


@pytest.mark.parametrize("case", CSV_REJECTIONS)
def test_bad_csv_files_are_rejected_with_one_line(tmp_path, case):
    content, message = CSV_REJECTIONS[case]
    path = tmp_path / "profile.csv"
    path.write_text(content)
    with pytest.raises(ParameterError, match=message) as raised:
        read_sounding(path)
    text = str(raised.value)
    assert "\n" not in text
    assert str(path) in text


def test_bad_arrays_are_rejected():
    with pytest.raises(ParameterError, match="exactly one of"):
        TabulatedAtmosphere([0.0, 1.0], [2.0, 1.0])
    with pytest.raises(ParameterError, match="differ in length: altitude has 2 rows, temperature has 3"):
        TabulatedAtmosphere([0.0, 1.0], [2.0, 1.0], temperature=[280.0, 279.0, 278.0])
    with pytest.raises(ParameterError, match=r"one-dimensional, got an array of shape \(2, 2\)"):
        TabulatedAtmosphere([[0.0, 1.0], [2.0, 3.0]], [2.0, 1.0], temperature=[280.0, 279.0])
    with pytest.raises(ParameterError, match="sequence of numbers"):
        TabulatedAtmosphere(["ground", "top"], [2.0, 1.0], temperature=[280.0, 279.0])


def test_missing_file_raises_oserror(tmp_path):
    with pytest.raises(OSError):
        read_sounding(tmp_path / "absent.csv")


# --- NASA Glenn and constant density -----------------------------------------------------------


def nasa_glenn_density(h: float) -> float:
    """NASA Glenn "Earth Atmosphere Model - Metric Units", written out (h [m], rho [kg/m^3])."""
    if h < 11000.0:
        t = 15.04 - 0.00649 * h
        p = 101.29 * ((t + 273.1) / 288.08) ** 5.256
    elif h < 25000.0:
        t = -56.46
        p = 22.65 * math.exp(1.73 - 0.000157 * h)
    else:
        t = -131.21 + 0.00299 * h
        p = 2.488 * ((t + 273.1) / 216.6) ** -11.388
    return p / (0.2869 * (t + 273.1))


@pytest.mark.parametrize("h", [0.0, 5000.0, 11000.0, 20000.0, 30000.0])
def test_nasa_glenn_matches_its_published_formulas(h):
    air = get_atmosphere("nasa-glenn")
    assert air.density(h) == pytest.approx(nasa_glenn_density(h), rel=1e-12)
    assert air.density_function()(h) == pytest.approx(nasa_glenn_density(h), rel=1e-12)
    assert (air.min_altitude, air.max_altitude) == (-1000.0, 47000.0)


def test_constant_density_is_constant():
    air = get_atmosphere("constant", density=0.9)
    z = np.linspace(-1000.0, 100000.0, 12)
    np.testing.assert_array_equal(air.density(z), 0.9)
    np.testing.assert_array_equal(air.temperature(z), 288.15)
    np.testing.assert_array_equal(air.pressure(z), 101325.0)
    assert air.speed_of_sound(0.0) == pytest.approx(340.294, abs=5e-4)
    assert air.density_function()(54321.0) == 0.9
    assert repr(air) == "ConstantDensity(density=0.9)"
    for bad in (0.0, -1.0, 101.0, math.nan):
        with pytest.raises(ValueError, match=r"\(0, 100\] kg/m\^3"):
            ConstantDensity(bad)


def test_registry_and_factory():
    assert {"nasa-glenn", "us1976", "constant", "table"} <= set(MODELS)
    air = US1976()
    assert get_atmosphere(air) is air
    with pytest.raises(ValueError, match="choose one of: constant, nasa-glenn, table, us1976"):
        get_atmosphere("isa")
