"""Lift polars and steady gliding flight: ram-air canopies, wingsuits, tracking suits.

A parabolic polar (FLIGHT-REFERENCE.md §2, after hartmandrector/polar, MIT): over a range of
lift coefficients,

    C_D = C_D,min + k (C_L - C_L0)^2

or a table of measured points (:class:`TabulatedPolar`), C_D interpolated between them.

A body flown at a trim C_L glides steadily (lift = W cos(gamma), drag = W sin(gamma)) at

    tan(gamma) = C_D / C_L,   V = sqrt(2 W / (rho S C_R)),   C_R = sqrt(C_L^2 + C_D^2)

sinking at V C_D / C_R and going forward at V C_L / C_R: at a fixed C_L the airspeed scales as
sqrt(W/S) / sqrt(rho). Turning steadily at the same C_L (:func:`steady_turn`) it banks, flies
faster and sinks faster.

>>> polar = GlidePolar(drag_min=0.1970, k=1.6934, lift_at_drag_min=0.3582, lift_range=(0.2764, 0.9751))
>>> round(polar.drag(0.45), 3)
0.211
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..checks import ParameterError, check_range

__all__ = [
    "SPORT_RAM_AIR",
    "GlidePolar",
    "Polar",
    "SteadyGlide",
    "SteadyTurn",
    "TabulatedPolar",
    "steady_glide",
    "steady_turn",
    "turn_at_rate",
]


@dataclass(frozen=True)
class GlidePolar:
    """A parabolic drag polar ``C_D = drag_min + k (C_L - lift_at_drag_min)^2``.

    Parameters
    ----------
    drag_min : float
        The least drag coefficient [-], in (0, 5].
    k : float
        The polar's curvature [-], in [0, 100].
    lift_at_drag_min : float
        The lift coefficient at the least drag [-].
    lift_range : (float, float)
        The lift coefficients the polar holds for [-] (the wing's flyable range).
    """

    drag_min: float
    k: float
    lift_at_drag_min: float = 0.0
    lift_range: tuple[float, float] = (0.0, 2.0)

    def __post_init__(self) -> None:
        check_range("polar drag_min", self.drag_min, 0.0, 5.0, "", low_open=True)
        check_range("polar k", self.k, 0.0, 100.0, "")
        low, high = (float(x) for x in self.lift_range)
        if not low < high:
            raise ParameterError(f"polar lift_range = {self.lift_range} must be (low, high) with low < high")
        object.__setattr__(self, "lift_range", (low, high))

    def drag(self, lift: float) -> float:
        """C_D [-] at lift coefficient ``lift``, which must be in the polar's range."""
        low, high = self.lift_range
        check_range("trim lift coefficient", lift, low, high, "")
        return self.drag_min + self.k * (lift - self.lift_at_drag_min) ** 2


@dataclass(frozen=True)
class TabulatedPolar:
    """A drag polar as a table of points (C_L, C_D), C_D interpolated in C_L between them.

    The interpolant is the monotone piecewise cubic Hermite one (PCHIP; Fritsch & Carlson, "Monotone
    piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2), 1980, with the slopes of Fritsch &
    Butland, 1984, as scipy's ``PchipInterpolator``, which the tests check it against to 1e-14). It
    passes through every point, stays between the values of the two points around it (so a table of
    positive drags never interpolates to a negative one, and a point of least drag is not undercut
    the way a spline overshoots), and is exact for a parabola at its end slopes; two points give the
    straight line. Written here rather than called from scipy, so that a jump with a tabulated polar
    does not import scipy (0.3 s of a cold ``skydyn simulate``).

    Parameters
    ----------
    lift_coefficients : sequence of float
        C_L of the points [-], strictly increasing, in [-5, 5]; at least two.
    drag_coefficients : sequence of float
        C_D of the points [-], in (0, 5].
    source : str
        Where the table came from, for messages (a file name).
    """

    lift_coefficients: tuple[float, ...]
    drag_coefficients: tuple[float, ...]
    source: str = "table"
    _slopes: tuple[float, ...] = field(init=False, repr=False, compare=False, default=())

    def __post_init__(self) -> None:
        lift = tuple(float(x) for x in self.lift_coefficients)
        drag = tuple(float(x) for x in self.drag_coefficients)
        where = f"polar {self.source}"
        if len(lift) != len(drag):
            raise ParameterError(
                f"{where}: {len(lift)} lift and {len(drag)} drag coefficients; give one of each per point"
            )
        if len(lift) < 2:
            raise ParameterError(f"{where}: {len(lift)} point(s); a polar table needs at least 2")
        for k, (cl, cd) in enumerate(zip(lift, drag, strict=True)):
            check_range(f"{where} C_L[{k}]", cl, -5.0, 5.0, "")
            check_range(f"{where} C_D[{k}]", cd, 0.0, 5.0, "", low_open=True)
            if k and cl <= lift[k - 1]:
                raise ParameterError(
                    f"{where} C_L[{k}] = {cl:g} is not above the point before it ({lift[k - 1]:g}); "
                    "give the points in increasing C_L"
                )
        object.__setattr__(self, "lift_coefficients", lift)
        object.__setattr__(self, "drag_coefficients", drag)
        object.__setattr__(self, "_slopes", _pchip_slopes(lift, drag))

    @classmethod
    def sampled(
        cls, polar: GlidePolar, lift_coefficients: Sequence[float], source: str = ""
    ) -> TabulatedPolar:
        """The table of ``polar`` at ``lift_coefficients`` [-] (inside its range)."""
        lift = tuple(float(x) for x in lift_coefficients)
        return cls(lift, tuple(polar.drag(x) for x in lift), source or "sampled")

    @property
    def lift_range(self) -> tuple[float, float]:
        """The lift coefficients the table holds for: its first and last C_L [-]."""
        return self.lift_coefficients[0], self.lift_coefficients[-1]

    def drag(self, lift: float) -> float:
        """C_D [-] at lift coefficient ``lift``, which must lie inside the table."""
        x, y, d = self.lift_coefficients, self.drag_coefficients, self._slopes
        check_range(f"trim lift coefficient (polar {self.source})", lift, x[0], x[-1], "")
        k = bisect.bisect_right(x, lift) - 1
        if x[k] == lift:
            return y[k]
        h = x[k + 1] - x[k]
        t = (lift - x[k]) / h
        # The cubic Hermite basis on [x_k, x_k+1].
        return (
            (1.0 + 2.0 * t) * (1.0 - t) ** 2 * y[k]
            + t * (1.0 - t) ** 2 * h * d[k]
            + t * t * (3.0 - 2.0 * t) * y[k + 1]
            + t * t * (t - 1.0) * h * d[k + 1]
        )


def _pchip_slopes(x: tuple[float, ...], y: tuple[float, ...]) -> tuple[float, ...]:
    """PCHIP's slopes at the points: Fritsch–Butland's weighted harmonic mean of the secants inside
    (zero at a local extremum), the three-point formula limited to keep the shape at the ends."""
    h = [b - a for a, b in itertools.pairwise(x)]
    secant = [(y[k + 1] - y[k]) / h[k] for k in range(len(h))]
    if len(h) == 1:
        return secant[0], secant[0]
    slopes = [0.0] * len(x)
    for k in range(1, len(x) - 1):
        before, after = secant[k - 1], secant[k]
        if _sign(before) == _sign(after) != 0:
            w1, w2 = 2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]
            slopes[k] = (w1 + w2) / (w1 / before + w2 / after)
    slopes[0] = _end_slope(h[0], h[1], secant[0], secant[1])
    slopes[-1] = _end_slope(h[-1], h[-2], secant[-1], secant[-2])
    return tuple(slopes)


def _end_slope(h0: float, h1: float, m0: float, m1: float) -> float:
    """The slope at an end: the three-point formula, zeroed or capped where it would bend the shape."""
    d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if _sign(d) != _sign(m0):
        return 0.0
    if _sign(m0) != _sign(m1) and abs(d) > 3.0 * abs(m0):
        return 3.0 * m0
    return d


def _sign(value: float) -> int:
    return (value > 0.0) - (value < 0.0)


#: A drag polar: parabolic or tabulated; either gives C_D at a trim C_L (``drag``) over ``lift_range``.
Polar = GlidePolar | TabulatedPolar


@dataclass(frozen=True)
class SteadyGlide:
    """A steady straight glide through still air."""

    airspeed: float
    """Speed through the air [m/s]."""
    sink_rate: float
    """Vertical speed, downward [m/s]."""
    forward_speed: float
    """Horizontal airspeed [m/s]."""
    glide_ratio: float
    """Forward speed over sink rate, C_L / C_D [-]."""
    glide_angle: float
    """Below the horizon [deg]."""


def steady_glide(weight: float, density: float, lift_area: float, drag_area: float) -> SteadyGlide:
    """The steady glide of a body of ``weight`` [N] with C_L S ``lift_area`` and C_D S ``drag_area`` [m^2].

    ``density`` [kg/m^3]. With S folded into the coefficients, V = sqrt(2 W / (rho (C_R S))).
    """
    check_range("weight", weight, 0.0, 1e6, "N", low_open=True)
    check_range("density", density, 0.0, 10.0, "kg/m^3", low_open=True)
    check_range("drag area", drag_area, 0.0, 1e4, "m^2", low_open=True)
    check_range("lift area", lift_area, 0.0, 1e4, "m^2")
    resultant = math.hypot(lift_area, drag_area)
    speed = math.sqrt(2.0 * weight / (density * resultant))
    return SteadyGlide(
        airspeed=speed,
        sink_rate=speed * drag_area / resultant,
        forward_speed=speed * lift_area / resultant,
        glide_ratio=lift_area / drag_area,
        glide_angle=math.degrees(math.atan2(drag_area, lift_area)),
    )


@dataclass(frozen=True)
class SteadyTurn:
    """A steady descending turn (a helix) through still air at a fixed lift coefficient."""

    velocity_bank: float
    """The bank about the velocity: the lift's tilt from the vertical plane through it [deg]."""
    turn_rate: float
    """The heading's rate of turn [deg/s]: tan(velocity_bank) = turn_rate V / g."""
    airspeed: float
    """Speed through the air [m/s]."""
    sink_rate: float
    """Vertical speed, downward [m/s]."""
    glide_angle: float
    """The path below the horizon [deg]."""
    radius: float
    """The helix's radius [m]: the horizontal airspeed over the turn rate (infinite unturned)."""


def steady_turn(
    weight: float, density: float, lift_area: float, drag_area: float, velocity_bank: float, gravity: float
) -> SteadyTurn:
    """The steady turn of a body of ``weight`` [N] flown at C_L S ``lift_area`` and C_D S ``drag_area``
    [m^2], banked ``velocity_bank`` [deg, in [0, 89]] about its velocity, in ``density`` [kg/m^3] and
    ``gravity`` [m/s^2].

    On a helix at rate omega, airspeed V and path gamma below the horizon, the forces across the
    velocity balance the weight's component and give the horizontal centripetal force, and the drag
    the weight's component along the path (the balance of a steady coordinated turn, e.g. Etkin,
    *Dynamics of Atmospheric Flight*, 1972, here with the path descending)::

        L cos(mu) = W cos(gamma),   L sin(mu) = (W / g) omega V cos(gamma),   D = W sin(gamma)

    so tan(mu) = omega V / g, tan(gamma) = (C_D / C_L) / cos(mu) and
    V = sqrt(2 W cos(gamma) / (rho C_L S cos(mu))): steeper and faster than the straight glide
    (mu = 0, :func:`steady_glide`), as a canopy's descent "always increases in a turn"
    (FLIGHT-REFERENCE.md §2).
    """
    check_range("weight", weight, 0.0, 1e6, "N", low_open=True)
    check_range("density", density, 0.0, 10.0, "kg/m^3", low_open=True)
    check_range("drag area", drag_area, 0.0, 1e4, "m^2", low_open=True)
    check_range("lift area", lift_area, 0.0, 1e4, "m^2", low_open=True)
    check_range("gravity", gravity, 0.0, 100.0, "m/s^2", low_open=True)
    check_range("velocity bank", velocity_bank, 0.0, 89.0, "deg")
    mu = math.radians(velocity_bank)
    gamma = math.atan(drag_area / lift_area / math.cos(mu))
    speed = math.sqrt(2.0 * weight * math.cos(gamma) / (density * lift_area * math.cos(mu)))
    omega = gravity * math.tan(mu) / speed
    horizontal = speed * math.cos(gamma)
    return SteadyTurn(
        velocity_bank=velocity_bank,
        turn_rate=math.degrees(omega),
        airspeed=speed,
        sink_rate=speed * math.sin(gamma),
        glide_angle=math.degrees(gamma),
        radius=horizontal / omega if omega > 0.0 else math.inf,
    )


def turn_at_rate(
    weight: float, density: float, lift_area: float, drag_area: float, turn_rate: float, gravity: float
) -> SteadyTurn:
    """The :func:`steady_turn` whose rate is ``turn_rate`` [deg/s] (the arguments as there).

    tan(mu) sqrt(cos(mu)) rises with the bank mu and the rest of omega V / g falls with it, so one
    bank gives each rate; it is found by bisection, to the last few bits.
    """
    top = steady_turn(weight, density, lift_area, drag_area, 89.0, gravity).turn_rate
    check_range("turn rate", turn_rate, 0.0, top, "deg/s")
    low, high = 0.0, 89.0
    for _ in range(200):
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        if steady_turn(weight, density, lift_area, drag_area, middle, gravity).turn_rate < turn_rate:
            low = middle
        else:
            high = middle
    return steady_turn(weight, density, lift_area, drag_area, 0.5 * (low + high), gravity)


#: A sport ram-air main's polar (C), calibrated to the dropzone.com Skydiving Handbook's figures
#: for a sport canopy, "about 20 miles per hour forward and 6 to 8 miles per hour down … 3 to 1
#: glide" (FLIGHT-REFERENCE.md §2): with a 0.4 m^2 pilot and 0.5 m^2 of lines (the defaults of
#: :class:`skydyn.spec.JumpSpec`), a 170 ft^2 main carrying 190 lb (1.12 lb/ft^2) at its trim
#: C_L of 0.93 flies 19.9 mph forward and 7.0 mph down at sea level, a 2.85:1 glide. The shape
#: (the least drag 0.08 at C_L 0.2) is an estimate; only the trim point is calibrated.
SPORT_RAM_AIR = GlidePolar(drag_min=0.08, k=0.355, lift_at_drag_min=0.2, lift_range=(0.3, 1.3))
