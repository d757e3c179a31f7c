"""Snatch: the first load peak at line stretch, when the canopy and lines are brought up to speed.

At line stretch the packed canopy (with its lines and bag) moves slower than the jumper by
``dv``: the pilot chute has dragged it back while the lines paid out. The lines come taut and
arrest the difference. Knacke (*Parachute Recovery Systems Design Manual*, 1992, Sec. 5, snatch
force) treats the lines as a spring between the two masses; with a damper beside it (a
Kelvin-Voigt line) the relative extension ``x`` obeys ``mu x'' = -k x - c x'`` with ``x(0) = 0``,
``x'(0) = dv`` and the reduced mass ``mu = m_c M / (m_c + M)``. The line tension ``k x + c x'`` is,
with ``omega = sqrt(k / mu)`` and the damping ratio ``zeta = c / (2 sqrt(k mu)) < 1``,

    F(t) = mu dv omega / sqrt(1 - zeta^2) exp(-zeta omega t) sin(omega_d t + 2 asin zeta),

whose peak is, in closed form,

    F_s = mu dv omega exp(-zeta (pi/2 - 3 asin zeta) / sqrt(1 - zeta^2))    (zeta <= 1/2),
    F_s = 2 zeta mu dv omega = c dv                                          (zeta > 1/2, at t = 0).

The undamped limit is Knacke's ``dv sqrt(k mu)``. Limits: ``dv`` is not predicted (it depends on
the pilot chute, the bag and how the lines unstow); it is taken as a fraction of the line-stretch
speed, an estimate per kind of canopy, as are the line stiffness and the damping. The pulse lasts
about ``pi / omega``, tens of milliseconds, shorter than a 13 Hz logger's sampling; the load does
not feed back into the trajectory (its impulse ``mu dv``, a few newton-seconds, changes the
jumper's speed by well under 0.1 m/s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..checks import check_range

__all__ = ["SNATCH_MODELS", "SnatchModel", "snatch_force", "snatch_model_for"]


@dataclass(frozen=True)
class SnatchModel:
    """What sets a canopy's snatch: the mass brought up to speed, the lines, the speed deficit.

    Parameters
    ----------
    canopy_mass : float
        Canopy, lines and bag [kg], in (0, 1000].
    line_stiffness : float
        The suspension lines' stiffness in parallel, E A / L [N/m], in (0, 1e9].
    damping_ratio : float
        zeta [-] of the lines' damper, in [0, 1).
    speed_deficit : float
        dv over the speed at line stretch [-], in [0, 1].
    source : str
        Where the numbers come from.
    """

    canopy_mass: float
    line_stiffness: float
    damping_ratio: float = 0.2
    speed_deficit: float = 0.1
    source: str = "estimate"

    def __post_init__(self) -> None:
        check_range("canopy_mass", self.canopy_mass, 0.0, 1000.0, "kg", low_open=True)
        check_range("line_stiffness", self.line_stiffness, 0.0, 1e9, "N/m", low_open=True)
        check_range("damping_ratio", self.damping_ratio, 0.0, 1.0, "", high_open=True)
        check_range("speed_deficit", self.speed_deficit, 0.0, 1.0, "")


def snatch_force(model: SnatchModel, speed: float, mass: float) -> float:
    """The peak line tension at line stretch [N] (the module's closed form).

    ``speed`` is the speed at line stretch [m/s], ``mass`` the jumper's (the forebody's) [kg].
    """
    check_range("speed", speed, 0.0, 2000.0, "m/s")
    check_range("mass", mass, 0.0, 1e5, "kg", low_open=True)
    mu = model.canopy_mass * mass / (model.canopy_mass + mass)
    omega = math.sqrt(model.line_stiffness / mu)
    dv = model.speed_deficit * speed
    zeta = model.damping_ratio
    if zeta > 0.5:
        return 2.0 * zeta * mu * dv * omega
    decay = zeta * (0.5 * math.pi - 3.0 * math.asin(zeta)) / math.sqrt(1.0 - zeta * zeta)
    return mu * dv * omega * math.exp(-decay)


_LINES = (
    "line stiffness: about 16 lines of 80 kN E A each (a 3.2 kN line at 4 % strain) over 3 m "
    "would give 4e5 N/m; the packed canopy's fabric and the bag are far softer, so an effective "
    "1e5 N/m is taken; damping ratio 0.2 and the speed deficit 10 % of the line-stretch speed: "
    "estimates"
)

#: Snatch models by kind of canopy: estimates, each with its reasons.
SNATCH_MODELS = {
    "main": SnatchModel(3.5, 1e5, 0.2, 0.1, f"sport main: 3.5 kg canopy, lines and bag (estimate); {_LINES}"),
    "reserve": SnatchModel(3.0, 1e5, 0.2, 0.1, f"reserve: 3.0 kg (estimate); {_LINES}"),
    "drogue": SnatchModel(
        1.0, 2e4, 0.2, 0.1, "tandem drogue: 1 kg with its bridle (estimate); a single bridle's 2e4 N/m"
    ),
    "round": SnatchModel(
        14.0, 2e5, 0.2, 0.1, "T-10 class round canopy: 14 kg (estimate); 30 lines, stiffness 2e5 N/m"
    ),
}


def snatch_model_for(name: str, kind: str | None = None) -> SnatchModel:
    """The snatch model of a canopy called ``name`` (main, reserve, drogue) of type ``kind``
    (a round type gets the round canopy's), the main's otherwise."""
    if kind is not None and kind in ("flat-circular", "conical", "extended-skirt", "ribbon", "ringslot"):
        return SNATCH_MODELS["round"]
    return SNATCH_MODELS.get(name, SNATCH_MODELS["main"])
