"""The load of each opening: a canopy's own drag force and the jumper's load factor as it inflates.

"Peak deceleration" in the summary is kinematic (−dv/dt in g). Engineers read opening shock as a
force and as a load factor, the drag over the weight: ``n = D / (m g0)``, which is what the
jumper's body and the harness carry (gravity is not felt). For every canopy that opens, reserve
included, :func:`openings` reports

* the speed and dynamic pressure ``q = rho v^2 / 2`` at line stretch;
* the peak of the canopy's own drag force ``q(t) CdA f(t - t_ls)`` [N] while it is open, with
  ``f`` its inflation law and ``t_ls`` its line stretch;
* the peak load factor of the whole system (jumper and every open canopy) from its line stretch
  to the next deployment or the landing;
* the filling time (line stretch to full; to 95 % for the laws that only approach it), the
  opening-shock factor (the peak force while it fills over the full canopy's drag at the
  line-stretch dynamic pressure, Knacke's C_x X1), Knacke/Pflanz's estimate of the peak force
  (:mod:`skydyn.models.opening_force`) and the snatch at line stretch
  (:mod:`skydyn.models.snatch`).

A staged law's times come from the speed and density at line stretch and at disreef, read off the
time series, as the core computes them (:func:`skydyn.core.drag.start_stages`). With
``added_mass=True`` the canopy's force also carries the rate of change of its added mass's
momentum, ``d(m_a v)/dt`` with RocketPy's ellipsoid ``m_a = k_a rho (4/3) pi R^3``,
``k_a = 1.068 (1 - 1.465 p - 0.25975 p^2 + 1.2626 p^3)`` (porosity p), ``R = sqrt(C_D S f / (pi C_D))``
(RocketPy, ``Parachute``); it is computed along the trajectory, which it does not change.

The time series holds every RK4 output point (dt apart, and every event); a peak is refined on
the cubic through the four points around the largest, within the neighbouring points. On the
paper's opening its load factor agrees with the summary's peak deceleration (refined on the RK4
solution itself) to 3e-5 relative at dt = 0.05 s and 1e-7 at dt = 0.01 s (a test checks it).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from .constants import STANDARD_GRAVITY
from .models.filling import StagedInflation, nominal_diameter, staged_fraction
from .models.opening_force import PFLANZ_EXPONENTS, pflanz_opening
from .models.snatch import snatch_force, snatch_model_for

if TYPE_CHECKING:
    from .results import JumpResult

__all__ = ["Opening", "openings"]


@dataclass(frozen=True)
class Opening:
    """One canopy's opening, in SI units."""

    canopy: str
    """The canopy's name."""
    line_stretch_time: float
    """Time of line stretch [s after exit]."""
    line_stretch_speed: float
    """Downward speed at line stretch [m/s]."""
    line_stretch_dynamic_pressure: float
    """Dynamic pressure rho v^2 / 2 at line stretch [Pa]."""
    peak_force: float
    """Peak of the canopy's own drag force [N]."""
    peak_force_time: float
    """Its time [s after exit]."""
    peak_load_factor: float
    """Peak of the total drag over the weight m g0 [-], from line stretch to the next deployment
    or the landing."""
    peak_load_factor_time: float
    """Its time [s after exit]."""
    filling_time: float = math.nan
    """Line stretch to full inflation [s] (to 95 % for the exponential and logistic laws)."""
    opening_shock_factor: float = math.nan
    """The peak force while the canopy fills (line stretch to the filling time) over the full
    canopy's drag at the line-stretch dynamic pressure [-] (Knacke's C_x X1)."""
    pflanz_force: float = math.nan
    """Knacke/Pflanz's peak opening force C_x X1 q C_D S0 for this filling time [N]."""
    snatch_force: float = math.nan
    """Peak line tension at line stretch [N] (:mod:`skydyn.models.snatch`)."""

    def to_dict(self) -> dict[str, Any]:
        """The opening as a plain dict (JSON-ready)."""
        return asdict(self)


def _peak(time: NDArray[np.float64], value: NDArray[np.float64]) -> tuple[float, float]:
    """(time, value) of the largest value, refined on the cubic through four points around it."""
    k = int(np.argmax(value))
    n = len(value)
    if not 0 < k < n - 1 or n < 4:
        return float(time[k]), float(value[k])
    # The four points: the largest, both neighbours, and the larger of the next ones out.
    left = k - 2 >= 0 and (k + 2 >= n or value[k - 2] >= value[k + 2])
    stencil = slice(k - 2, k + 2) if left else slice(k - 1, k + 3)
    x = time[stencil] - time[k]
    cubic = np.polyfit(x, value[stencil], 3)
    best_x, best = 0.0, float(value[k])
    for root in np.roots(np.polyder(cubic)):
        if (
            abs(root.imag) < 1e-12
            and x[0] < root.real < x[-1]
            and time[k - 1] - time[k] < root.real < time[k + 1] - time[k]
        ):
            height = float(np.polyval(cubic, root.real))
            if height > best:
                best_x, best = float(root.real), height
    return float(time[k] + best_x), best


def air_speed(result: JumpResult) -> NDArray[np.float64]:
    """The speed through the air [m/s] along the jump: the one a canopy fills at (with the
    aircraft's throw and the wind, not the downward speed alone)."""
    return result.airspeed


def _at(result: JumpResult, values: NDArray[np.float64], t: float) -> float:
    return float(np.interp(t, result.time, values))


def _stage_times(result: JumpResult, law: StagedInflation, stretch: float) -> tuple[float, float, float]:
    """A staged law's (t1, disreef, t2) [s] from the speed and density at line stretch and disreef."""
    speed = air_speed(result)
    v, rho = _at(result, speed, stretch), _at(result, result.density, stretch)
    t1, disreef, _ = law.stage_times(v, rho)
    if not law.reefed:
        return t1, disreef, math.inf
    when = stretch + disreef
    return law.stage_times(v, rho, _at(result, speed, when), _at(result, result.density, when))


def _fractions(
    law: Any, s: NDArray[np.float64], times: tuple[float, float, float] | None
) -> NDArray[np.float64]:
    if times is not None:
        return np.array([staged_fraction(law, x, *times) for x in s])
    return np.array([law.fraction(x) for x in s])


def _filling_time(law: Any, times: tuple[float, float, float] | None) -> float:
    """Line stretch to full [s], or to 95 % for laws that approach it (searched on a grid)."""
    if times is not None:
        t1, disreef, t2 = times
        return t1 if not law.reefed else disreef + t2
    tau = getattr(law, "tau", None)
    if tau is not None:
        return -math.log(0.05) * tau
    high = 1e-3
    while law.fraction(high) < 0.95:
        high *= 2.0
        if high > 1e4:
            return math.nan
    low = 0.0
    for _ in range(60):  # bisection on a law that rises monotonically
        middle = 0.5 * (low + high)
        low, high = (middle, high) if law.fraction(middle) < 0.95 else (low, middle)
    return high


def _added_mass_force(
    result: JumpResult, window: slice, drag_area: float, fraction: NDArray[np.float64], porosity: float
) -> NDArray[np.float64]:
    """d(m_a v)/dt [N] of the canopy's added mass along ``window`` (RocketPy's ellipsoid)."""
    k_a = 1.068 * (1.0 - 1.465 * porosity - 0.25975 * porosity**2 + 1.2626 * porosity**3)
    radius = np.sqrt(drag_area * fraction / math.pi)  # sqrt(C_D S f / (pi C_D)) on C_D S
    momentum = k_a * result.density[window] * 4.0 / 3.0 * math.pi * radius**3 * air_speed(result)[window]
    time = result.time[window]
    if len(time) < 2:
        return np.zeros_like(time)
    return np.gradient(momentum, time)


def _pflanz(result: JumpResult, canopy: Any, stretch: float, t_fill: float) -> float:
    """Knacke/Pflanz's peak force for the canopy opened at ``stretch`` filling in ``t_fill`` [s]."""
    law = canopy.inflation
    v, rho = _at(result, air_speed(result), stretch), _at(result, result.density, stretch)
    if not (t_fill > 0.0 and v > 0.0):
        return math.nan
    exponent = getattr(law, "exponent", 1.0)
    curve = min(PFLANZ_EXPONENTS, key=lambda e: abs(math.log(e / exponent)))
    return pflanz_opening(
        result.scenario.jumper.mass,
        canopy.drag_area,
        rho,
        v,
        t_fill * v / nominal_diameter(canopy.area),
        nominal_diameter(canopy.area),
        getattr(law, "shock_coefficient", 1.7),
        curve,
        t_fill=t_fill,
    ).force


def openings(result: JumpResult, *, added_mass: bool = False, porosity: float = 0.0) -> list[Opening]:
    """The opening of every canopy deployed in ``result``, in the order they deployed.

    ``added_mass`` adds the canopy's added-mass momentum rate to its force (porosity ``porosity``
    [-], 0 for a ram-air canopy's zero-porosity fabric); see the module's notes.
    """
    scenario = result.scenario
    time = result.time
    pressure = 0.5 * result.density * air_speed(result) ** 2
    # The aerodynamic force over the weight: drag and, on a gliding canopy, lift (the core's).
    load = result.load_factor
    deployments = result.deployments
    found = []
    for index, deployment in enumerate(deployments):
        canopy = deployment.canopy
        law = canopy.inflation
        stretch = deployment.line_stretch_time
        released = next((d.time for d in deployments if d.canopy.releases == canopy.name), np.inf)
        following = deployments[index + 1].time if index + 1 < len(deployments) else np.inf
        start = int(np.searchsorted(time, stretch))
        if start >= len(time):
            continue  # landed (or the run ended) before line stretch: nothing opened
        open_until = int(np.searchsorted(time, min(released, time[-1]), side="right"))
        window = slice(start, max(open_until, start + 1))
        times = _stage_times(result, law, stretch) if isinstance(law, StagedInflation) else None
        fraction = _fractions(law, time[window] - stretch, times)
        force = pressure[window] * canopy.drag_area * fraction
        if canopy.lift_area > 0.0:
            # A gliding wing carries the system's drag and lift, less the jumper's fading drag.
            weight = scenario.jumper.mass * STANDARD_GRAVITY
            jumper = pressure[window] * scenario.jumper.drag_area * (1.0 - fraction)
            force = np.maximum(load[window] * weight - jumper, 0.0)
        if added_mass:
            # The added mass is the canopy's size: a gliding wing's as it opens, square to the air.
            size = canopy.stall_drag_coefficient * canopy.area if canopy.lift_area > 0.0 else canopy.drag_area
            force = force + _added_mass_force(result, window, size, fraction, porosity)
        force_time, peak_force = _peak(time[window], force)
        until = int(np.searchsorted(time, min(following, time[-1]), side="right"))
        load_window = slice(start, max(until, start + 1))
        load_time, peak_load = _peak(time[load_window], load[load_window])
        speed = float(air_speed(result)[start])
        t_fill = _filling_time(law, times)
        filled = int(np.searchsorted(time[window], stretch + t_fill, side="right")) + 1 if t_fill >= 0 else 1
        opening_force = _peak(time[window][:filled], force[:filled])[1]
        kind = law.name.split()[0] if isinstance(law, StagedInflation) else None
        found.append(
            Opening(
                canopy=canopy.name,
                line_stretch_time=float(stretch),
                line_stretch_speed=speed,
                line_stretch_dynamic_pressure=float(pressure[start]),
                peak_force=peak_force,
                peak_force_time=force_time,
                peak_load_factor=peak_load,
                peak_load_factor_time=load_time,
                filling_time=t_fill,
                opening_shock_factor=opening_force / (float(pressure[start]) * canopy.drag_area)
                if pressure[start] > 0.0
                else math.nan,
                pflanz_force=_pflanz(result, canopy, stretch, t_fill),
                snatch_force=snatch_force(snatch_model_for(canopy.name, kind), speed, scenario.jumper.mass),
            )
        )
    return found
