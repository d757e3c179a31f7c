"""Knacke's opening-force method (Pflanz) and its companions, as pure functions.

Knacke, *Parachute Recovery Systems Design Manual* (1992), Sec. 5, after Pflanz: the peak opening
force of a canopy of drag area ``C_D S0`` opened at dynamic pressure ``q = rho v^2 / 2`` is

    F_o = C_x X1 q C_D S0,

with ``C_x`` the infinite-mass opening-force coefficient of the canopy type (Knacke Table 5-1) and
``X1 <= 1`` the force-reduction factor read against the ballistic parameter

    A = 2 m / (C_D S0 rho v t_f),        t_f = n D0 / v,

on the curve of the drag-area growth exponent (0.5, 1 or 2): a light load is slowed while the
canopy fills, so it meets less than the full dynamic pressure. X1 comes from Knacke's chart
digitised point by point (AjoAceite777/Parachute-Opening-Shock, MIT; ``data/pflanz_x1``), read by
log-log interpolation between its points. Also here: the mass ratio ``R_m = rho (C_D S0)^{3/2} / m``,
the MIT/OSCalc moment method's generalised fill constant and the steady drag ``q C_D S0``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError, check_range

__all__ = [
    "PFLANZ_EXPONENTS",
    "PflanzOpening",
    "ballistic_parameter",
    "drag_integral",
    "filling_time",
    "mass_ratio",
    "moment_fill_constant",
    "pflanz_opening",
    "steady_force",
    "x1_curve",
    "x1_factor",
]

#: The growth exponents of the chart's curves, and their files' suffixes.
PFLANZ_EXPONENTS = {0.5: "N5", 1.0: "N1", 2.0: "N2"}
#: The second panel's A axis is drawn this many times smaller than the main panel's (data README).
_SECOND_PANEL_SCALE = 100.0


def _read(name: str) -> NDArray[np.float64]:
    text = resources.files("skydyn.models").joinpath("data", "pflanz_x1", name).read_text()
    return np.array([[float(x) for x in line.split()] for line in text.splitlines() if line.strip()])


@functools.cache
def x1_curve(exponent: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The digitised X1(A) curve of growth exponent ``exponent`` (0.5, 1 or 2): (A, X1) arrays.

    The main panel's points, then the second panel's with its A times 100 (the chart draws it on
    an axis 100 times smaller), kept where they continue the main panel (A above its last point),
    and X1 = 1 from the first point that reaches it.
    """
    try:
        suffix = PFLANZ_EXPONENTS[float(exponent)]
    except KeyError:
        known = ", ".join(f"{e:g}" for e in PFLANZ_EXPONENTS)
        raise ParameterError(f"exponent = {exponent!r} has no Pflanz curve; choose one of: {known}") from None
    main = _read(f"X1_Curve_1_{suffix}.txt")
    second = _read(f"X1_Curve_2_{suffix}.txt")
    second[:, 0] *= _SECOND_PANEL_SCALE
    second = second[second[:, 0] > main[-1, 0]]
    points = np.vstack([main, second])
    points[:, 1] = np.minimum(points[:, 1], 1.0)
    full = np.flatnonzero(points[:, 1] >= 1.0)
    if full.size:
        points = points[: full[0] + 1]
    return points[:, 0].copy(), points[:, 1].copy()


def x1_factor(ballistic: float, exponent: float = 1.0) -> float:
    """Knacke's force-reduction factor X1 [-] at ballistic parameter ``ballistic`` [-].

    Log-log interpolation between the digitised points of the ``exponent`` curve (0.5, 1 or 2);
    beyond the last point (the infinite-mass end) X1 = 1; below the chart (A < 0.01) the first
    two points' power law continues.
    """
    check_range("ballistic_parameter", ballistic, 0.0, math.inf, "", low_open=True)
    a, x1 = x1_curve(exponent)
    if ballistic >= a[-1]:
        return 1.0 if x1[-1] >= 1.0 else float(x1[-1])
    log_a, log_x = np.log(a), np.log(x1)
    if ballistic < a[0]:
        slope = (log_x[1] - log_x[0]) / (log_a[1] - log_a[0])
        return float(math.exp(log_x[0] + slope * (math.log(ballistic) - log_a[0])))
    return float(np.exp(np.interp(math.log(ballistic), log_a, log_x)))


def filling_time(fill_constant: float, diameter: float, speed: float) -> float:
    """Knacke's filling time t_f = n D0 / v [s]: fill constant [-], nominal diameter [m], speed [m/s]."""
    check_range("speed", speed, 0.0, 2000.0, "m/s", low_open=True)
    return fill_constant * diameter / speed


def ballistic_parameter(mass: float, drag_area: float, density: float, speed: float, t_fill: float) -> float:
    """Knacke's ballistic parameter A = 2 m / (C_D S0 rho v t_f) [-].

    ``mass`` [kg], ``drag_area`` C_D S0 [m^2], ``density`` [kg/m^3], ``speed`` at line stretch
    [m/s], ``t_fill`` the filling time [s].
    """
    check_range("drag_area", drag_area, 0.0, math.inf, "m^2", low_open=True)
    check_range("t_fill", t_fill, 0.0, math.inf, "s", low_open=True)
    return 2.0 * mass / (drag_area * density * speed * t_fill)


def mass_ratio(mass: float, drag_area: float, density: float) -> float:
    """The mass ratio R_m = rho (C_D S0)^{3/2} / m [-] (Knacke; OSCalc): canopy air mass over load."""
    check_range("mass", mass, 0.0, math.inf, "kg", low_open=True)
    return density * drag_area**1.5 / mass


def steady_force(density: float, speed: float, drag_area: float) -> float:
    """The full canopy's drag at the line-stretch speed, q C_D S0 [N] (C_x X1 = 1)."""
    return 0.5 * density * speed**2 * drag_area


def drag_integral(ratio: float) -> float:
    """The MIT/OSCalc moment method's drag integral I_D [-] by mass ratio R_m (reference notes):
    0.45 (the middle of 0.4-0.5) above 0.1, 0.35 above 0.01, 0.2 below."""
    if ratio > 0.1:
        return 0.45
    if ratio > 0.01:
        return 0.35
    return 0.2


def moment_fill_constant(speed: float, t_fill: float, drag_area: float, ratio: float) -> float:
    """The MIT/OSCalc generalised fill constant n_gen = v t_f I_D / sqrt(C_D S0) [-]."""
    return speed * t_fill * drag_integral(ratio) / math.sqrt(drag_area)


@dataclass(frozen=True)
class PflanzOpening:
    """Knacke/Pflanz's opening of one canopy, in SI units."""

    filling_time: float
    """t_f = n D0 / v [s]."""
    ballistic_parameter: float
    """A [-]."""
    x1: float
    """Force-reduction factor X1 [-]."""
    force: float
    """Peak opening force C_x X1 q C_D S0 [N]."""
    steady_force: float
    """q C_D S0 [N]."""
    mass_ratio: float
    """R_m [-]."""
    moment_fill_constant: float
    """n_gen of the moment method [-]."""

    @property
    def shock_factor(self) -> float:
        """Opening-shock factor C_x X1 = force over the steady force [-]."""
        return self.force / self.steady_force


def pflanz_opening(
    mass: float,
    drag_area: float,
    density: float,
    speed: float,
    fill_constant: float,
    diameter: float,
    shock_coefficient: float,
    exponent: float = 1.0,
    t_fill: float | None = None,
) -> PflanzOpening:
    """Knacke/Pflanz's peak opening force of a canopy and the numbers behind it.

    Parameters
    ----------
    mass : float
        The suspended mass [kg].
    drag_area : float
        The full canopy's C_D S0 [m^2].
    density : float
        Air density at line stretch [kg/m^3].
    speed : float
        Speed at line stretch [m/s].
    fill_constant, diameter : float
        n [-] and the nominal diameter D0 [m]: t_f = n D0 / v.
    shock_coefficient : float
        C_x [-] (Knacke Table 5-1).
    exponent : float
        The drag-area growth exponent: the X1 curve (0.5, 1 or 2).
    t_fill : float, optional
        A filling time [s] to use instead of n D0 / v.

    Examples
    --------
    The corrected worked example of the reference notes (inputs of AjoAceite777's):

    >>> o = pflanz_opening(25.0, 0.8 * 12.0, 1.18, 24.0, 11.7, math.sqrt(4 * 12.0 / math.pi), 1.4, 0.5)
    >>> round(o.filling_time, 2), round(o.ballistic_parameter, 4), round(o.x1, 3), round(o.force)
    (1.91, 0.0965, 0.215, 980)
    """
    t_f = filling_time(fill_constant, diameter, speed) if t_fill is None else t_fill
    a = ballistic_parameter(mass, drag_area, density, speed, t_f)
    x1 = x1_factor(a, exponent)
    steady = steady_force(density, speed, drag_area)
    ratio = mass_ratio(mass, drag_area, density)
    return PflanzOpening(
        filling_time=t_f,
        ballistic_parameter=a,
        x1=x1,
        force=shock_coefficient * x1 * steady,
        steady_force=steady,
        mass_ratio=ratio,
        moment_fill_constant=moment_fill_constant(speed, t_f, drag_area, ratio),
    )
