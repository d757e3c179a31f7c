"""Lift polars and steady gliding flight: ram-air canopies, wingsuits, tracking suits.

A parabolic polar (FLIGHT-REFERENCE.md §2, after hartmandrector/polar, MIT): over a range of
lift coefficients,

    C_D = C_D,min + k (C_L - C_L0)^2

A body flown at a trim C_L glides steadily (lift = W cos(gamma), drag = W sin(gamma)) at

    tan(gamma) = C_D / C_L,   V = sqrt(2 W / (rho S C_R)),   C_R = sqrt(C_L^2 + C_D^2)

sinking at V C_D / C_R and going forward at V C_L / C_R: at a fixed C_L the airspeed scales as
sqrt(W/S) / sqrt(rho).

>>> polar = GlidePolar(drag_min=0.1970, k=1.6934, lift_at_drag_min=0.3582, lift_range=(0.2764, 0.9751))
>>> round(polar.drag(0.45), 3)
0.211
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..checks import ParameterError, check_range

__all__ = ["SPORT_RAM_AIR", "GlidePolar", "SteadyGlide", "steady_glide"]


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


#: A sport ram-air main's polar (C), calibrated to the dropzone.com Skydiving Handbook's figures
#: for a sport canopy, "about 20 miles per hour forward and 6 to 8 miles per hour down … 3 to 1
#: glide" (FLIGHT-REFERENCE.md §2): with a 0.4 m^2 pilot and 0.5 m^2 of lines (the defaults of
#: :class:`skydyn.spec.JumpSpec`), a 170 ft^2 main carrying 190 lb (1.12 lb/ft^2) at its trim
#: C_L of 0.93 flies 19.9 mph forward and 7.0 mph down at sea level, a 2.85:1 glide. The shape
#: (the least drag 0.08 at C_L 0.2) is an estimate; only the trim point is calibrated.
SPORT_RAM_AIR = GlidePolar(drag_min=0.08, k=0.355, lift_at_drag_min=0.2, lift_range=(0.3, 1.3))
