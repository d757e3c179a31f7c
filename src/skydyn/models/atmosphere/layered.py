"""Layered atmospheres: a table of layers, each with a linear temperature profile.

The altitude range is split into layers, and the pressure of each layer is

    p = P_i * (T / T_ref,i) ** n_i * exp(a_i - b_i * x)

where ``x`` is the layer coordinate (geometric or geopotential altitude). A
power law (``n_i != 0``, ``a_i = b_i = 0``) is the hydrostatic solution of a
layer with a lapse rate; an exponential (``n_i = 0``) is an isothermal layer.
One code path, driven by a table of numbers, serves every layered model, and
the same table is handed to the core.

Every layered model also takes a ``temperature_offset`` ΔT [K] for a hot or
cold day (the ISA+ΔT convention of aircraft performance work): the temperature
is the model's plus ΔT at every altitude, the pressure stays the model's at
that altitude, and the density follows from the gas law.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ...checks import check_range
from ...core import layout as L
from .geopotential import geopotential_altitude
from .interface import AirModel, Atmosphere, FloatArray

__all__ = ["MAX_TEMPERATURE_OFFSET", "Layer", "LayeredAtmosphere"]

#: Largest hot- or cold-day temperature offset accepted [K]; beyond it the
#: offset no longer describes a day on Earth.
MAX_TEMPERATURE_OFFSET = 100.0


@dataclass(frozen=True)
class Layer:
    """One layer of a :class:`LayeredAtmosphere` (see the module docstring).

    Parameters
    ----------
    base : float
        Layer coordinate at the bottom of the layer [m].
    base_temperature : float
        Temperature at ``base`` [K].
    lapse_rate : float
        dT/dx inside the layer [K/m] (negative when it cools with height).
    pressure_scale : float
        ``P_i`` [Pa].
    reference_temperature : float
        ``T_ref,i`` [K].
    exponent : float
        ``n_i`` [-].
    a : float
        ``a_i`` [-].
    b : float
        ``b_i`` [1/m].
    """

    base: float
    base_temperature: float
    lapse_rate: float
    pressure_scale: float
    reference_temperature: float = 1.0
    exponent: float = 0.0
    a: float = 0.0
    b: float = 0.0

    @property
    def row(self) -> tuple[float, ...]:
        """The layer's eight numbers in field order, as the fast paths and the engine index them."""
        return (
            self.base,
            self.base_temperature,
            self.lapse_rate,
            self.pressure_scale,
            self.reference_temperature,
            self.exponent,
            self.a,
            self.b,
        )


class LayeredAtmosphere(Atmosphere):
    """An atmosphere defined by a table of :class:`Layer` rows, lowest first.

    Subclasses may override :meth:`layer_coordinate` to map geometric altitude
    to the table's coordinate (for example geopotential altitude).

    Parameters
    ----------
    temperature_offset : float
        Hot-day (positive) or cold-day (negative) temperature offset ΔT [K],
        in [-100, 100]. The temperature is the table's plus ΔT at every
        altitude; the pressure stays the table's; the density follows from the
        gas law, so a hot day has thinner air at the same altitude. Default 0.

    Raises
    ------
    skydyn.checks.ParameterError
        If ``temperature_offset`` is outside [-100, 100] K or not finite.
    """

    layers: tuple[Layer, ...] = ()

    def __init__(self, temperature_offset: float = 0.0) -> None:
        if not self.layers:
            raise TypeError(f"{type(self).__name__} defines no layers")
        self._offset = check_range(
            "temperature_offset", temperature_offset, -MAX_TEMPERATURE_OFFSET, MAX_TEMPERATURE_OFFSET, "K"
        )
        columns = np.array([layer.row for layer in self.layers]).T
        (
            self._base,
            self._base_temperature,
            self._lapse,
            self._scale,
            self._tref,
            self._exponent,
            self._a,
            self._b,
        ) = columns

    @property
    def temperature_offset(self) -> float:
        """Hot- or cold-day temperature offset ΔT [K] (0 for the standard day)."""
        return self._offset

    def layer_coordinate(self, z: Any) -> Any:
        """The table's coordinate at geometric altitude ``z`` [m] (identity here)."""
        return z

    def core_model(self) -> AirModel:
        """The layer table for the core: geometric or geopotential (1976) coordinate.

        A subclass that changes the formulas themselves, or maps altitude to another
        coordinate, is evaluated from Python (``PYTHON_MODEL``).
        """
        kind = type(self)
        own_formulas = (
            kind.density_function is not LayeredAtmosphere.density_function
            or kind.temperature_function is not LayeredAtmosphere.temperature_function
            or kind.speed_of_sound_function is not Atmosphere.speed_of_sound_function
        )
        code = L.PYTHON_MODEL
        if kind.layer_coordinate is LayeredAtmosphere.layer_coordinate:
            code = L.AIR_LAYERED
        elif self.layer_coordinate is geopotential_altitude:
            code = L.AIR_GEOPOTENTIAL
        if own_formulas or code == L.PYTHON_MODEL:
            return super().core_model()
        model = self._air_model(code, tuple(layer.row for layer in self.layers))
        return model._replace(temperature_offset=self._offset)

    def altitude_of_coordinate(self, x: Any, /) -> Any:
        """The geometric altitude [m] at table coordinate ``x`` (the inverse of :meth:`layer_coordinate`)."""
        return x

    @property
    def breakpoints(self) -> tuple[float, ...]:
        altitudes = (float(self.altitude_of_coordinate(layer.base)) for layer in self.layers[1:])
        return tuple(z for z in altitudes if self.min_altitude < z < self.max_altitude)

    def temperature_function(self) -> Callable[[float], float]:
        bases = [layer.base for layer in self.layers]
        rows = [(layer.base, layer.base_temperature, layer.lapse_rate) for layer in self.layers]
        rows.insert(0, rows[0])  # the same layer choice as density_function
        find = bisect.bisect_right
        lowest, highest = self.min_altitude, self.max_altitude
        coordinate = self.layer_coordinate
        offset = self._offset
        out_of_range = self._out_of_range

        def temperature(z: float) -> float:
            if not lowest <= z <= highest:
                raise out_of_range(z)
            x = coordinate(z)
            base, t0, lapse = rows[find(bases, x)]
            return t0 + lapse * (x - base) + offset

        return temperature

    def _temperature_pressure(self, z: FloatArray) -> tuple[FloatArray, FloatArray]:
        x = self.layer_coordinate(z)
        i = np.clip(np.searchsorted(self._base, x, side="right") - 1, 0, None)
        temperature = self._base_temperature[i] + self._lapse[i] * (x - self._base[i])
        pressure = (
            self._scale[i]
            * (temperature / self._tref[i]) ** self._exponent[i]
            * np.exp(self._a[i] - self._b[i] * x)
        )
        # The pressure is the standard day's: the offset enters only the temperature.
        return temperature + self._offset, pressure

    def density_function(self) -> Callable[[float], float]:
        bases = [layer.base for layer in self.layers]
        rows = [layer.row for layer in self.layers]
        # rows[k] serves bisect_right(bases, x) == k: the layer whose base is the highest at or
        # below x, and below the lowest base the lowest layer, extended downwards (the same
        # choice as the vectorised search).
        rows.insert(0, rows[0])
        find = bisect.bisect_right
        lowest, highest = self.min_altitude, self.max_altitude
        coordinate = self.layer_coordinate
        gas_constant = self.gas_constant
        offset = self._offset
        out_of_range = self._out_of_range

        def density(z: float) -> float:
            if not lowest <= z <= highest:
                raise out_of_range(z)
            x = coordinate(z)
            base, t0, lapse, scale, tref, n, a, b = rows[find(bases, x)]
            t = t0 + lapse * (x - base)
            # The core's operations (skydyn.core.air.layer_density), so that its numbers are these:
            # the power as exp(n ln(T / T_ref)), a few ulps from ``**``; a factor that is exactly 1
            # (n = 0, or a = b = 0) is skipped.
            rho = scale / (gas_constant * (t + offset))
            if n != 0.0:
                rho = rho * math.exp(n * math.log(t / tref))
            if a != 0.0 or b != 0.0:
                rho = rho * math.exp(a - b * x)
            return rho

        return density

    def __repr__(self) -> str:
        if self._offset == 0.0:
            return f"{type(self).__name__}()"
        return f"{type(self).__name__}(temperature_offset={self._offset!r})"
