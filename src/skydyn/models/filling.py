"""Filling-time inflation laws: a canopy fills over a distance set by its size and type.

Knacke (*Parachute Recovery Systems Design Manual*, 1992, Sec. 5) finds that a canopy of a given
type fills over a roughly constant distance: the filling time from line stretch is

    t_f = n D0 / v,        D0 = sqrt(4 S0 / pi),

with ``n`` the fill constant of the type (Knacke Table 5-6), ``D0`` the nominal diameter of the
canopy's reference area ``S0`` and ``v`` the speed at line stretch. The drag area grows as
``(s / t_f)^j`` with an exponent ``j`` by type. So at the same speed a bigger canopy fills longer,
and the faster the deployment, the sooner it is full. Field tests (DTIC ADA247666, as cited in the
reference notes) add a density factor ``(rho_0 / rho)``: a canopy fills longer in thin air; it is
an option here (``density_exponent``).

:class:`StagedInflation` is the law the core evaluates (:mod:`skydyn.core.drag`): a first stage to a
reefed fraction ``r`` (1: unreefed), the reefed stage held (over a distance, as a sport canopy's
slider comes down, or to a reefing cutter's time), then the rest filled from the speed at disreef.
Sport ram-air canopies open in two peaks, the snatch at line stretch and the inflation peak seconds
later as the slider descends (Potvin, Peek & Brocato, *J. Aircraft* 38(5):818-827, 2001, from
instrumented sport jumps on 120-360 ft^2 mains).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..checks import check_range
from ..core import layout as L
from .filling_types import CANOPY_TYPES, SLIDER, CanopyType, canopy_type

__all__ = [
    "CANOPY_TYPES",
    "CanopyType",
    "StagedInflation",
    "canopy_type",
    "filling_inflation",
    "filling_law",
    "nominal_diameter",
    "reefed_inflation",
    "slider_inflation",
]

#: The speed [m/s] :meth:`StagedInflation.fraction` assumes when not given one: a belly-to-earth
#: opening (USPA SIM 6-3, 120 mph = 53.6 m/s), rounded.
REFERENCE_SPEED = 50.0


def nominal_diameter(area: float) -> float:
    """Nominal diameter D0 = sqrt(4 S0 / pi) [m] of a canopy of reference area ``area`` [m^2]."""
    check_range("canopy_area", area, 0.0, 5000.0, "m^2", low_open=True)
    return math.sqrt(4.0 * area / math.pi)


@dataclass(frozen=True)
class StagedInflation:
    """A canopy that fills in ``n D0 / v``, in one stage or two around a reefed one.

    Parameters
    ----------
    fill_distance : float
        First stage's filling distance ``n D0`` [m], in (0, 10000].
    exponent : float
        First stage's growth exponent ``j`` [-], in (0, 20]: ``f = r (s / t1)^j``.
    reefed_fraction : float
        Drag fraction ``r`` [-] reached by the first stage and held until disreef, in (0, 1];
        1 (default): unreefed, full at ``t1``.
    hold_distance : float
        Length of the reefed stage as a distance [m] (a slider's descent): it lasts
        ``hold_distance / v``. Default 0.
    disreef_at : float
        Earliest disreef [s after line stretch] (a reefing line cutter's delay). Default 0.
    disreef_distance : float
        Second stage's filling distance [m]; ``t2`` uses the speed at disreef. Default 0.
    disreef_exponent : float
        Second stage's growth exponent [-]. Default 1.
    density_exponent : float
        ``k``: every filling time times ``(1.225 / rho)^k`` [-], in [0, 2]; default 0 (Knacke's
        constant filling distance), 1 for the field-test fits' density factor.
    shock_coefficient : float
        The type's infinite-mass opening-force coefficient C_x [-] (Knacke Table 5-1), for the
        Pflanz method (:mod:`skydyn.models.opening_force`). Default 1.7 (flat circular).
    name : str
        A label for reports.
    """

    fill_distance: float
    exponent: float = 1.0
    reefed_fraction: float = 1.0
    hold_distance: float = 0.0
    disreef_at: float = 0.0
    disreef_distance: float = 0.0
    disreef_exponent: float = 1.0
    density_exponent: float = 0.0
    shock_coefficient: float = 1.7
    name: str = "filling"

    def __post_init__(self) -> None:
        check_range("fill_distance", self.fill_distance, 0.0, 1e4, "m", low_open=True)
        check_range("fill_exponent", self.exponent, 0.0, 20.0, "", low_open=True)
        check_range("reefed_fraction", self.reefed_fraction, 0.0, 1.0, "", low_open=True)
        check_range("hold_distance", self.hold_distance, 0.0, 1e4, "m")
        check_range("disreef_time", self.disreef_at, 0.0, 600.0, "s")
        check_range("disreef_distance", self.disreef_distance, 0.0, 1e4, "m")
        check_range("disreef_exponent", self.disreef_exponent, 0.0, 20.0, "", low_open=True)
        check_range("density_exponent", self.density_exponent, 0.0, 2.0, "")
        check_range("shock_coefficient", self.shock_coefficient, 0.0, 5.0, "", low_open=True)
        if self.reefed_fraction < 1.0 and self.disreef_distance <= 0.0:
            check_range("disreef_distance", self.disreef_distance, 0.0, 1e4, "m", low_open=True)

    @property
    def reefed(self) -> bool:
        """Whether the law holds a reefed stage."""
        return self.reefed_fraction < 1.0

    def filling_time(self, distance: float, speed: float, density: float = L.FILL_REFERENCE_DENSITY) -> float:
        """A stage's filling time ``distance / speed * (1.225 / density)^k`` [s] (speeds below
        1 m/s count as 1 m/s, as in the core)."""
        check_range("speed", speed, 0.0, 2000.0, "m/s")
        factor = (
            (L.FILL_REFERENCE_DENSITY / density) ** self.density_exponent if self.density_exponent else 1.0
        )
        return distance / max(speed, L.FILL_MIN_SPEED) * factor

    def stage_times(
        self,
        speed: float,
        density: float = L.FILL_REFERENCE_DENSITY,
        disreef_speed: float | None = None,
        disreef_density: float | None = None,
    ) -> tuple[float, float, float]:
        """(t1, disreef, t2) [s after line stretch] from the speed [m/s] and density [kg/m^3] at
        line stretch (and at disreef for t2; the line-stretch ones unless given), as the core sets
        them (:func:`skydyn.core.drag.start_stages`)."""
        t1 = self.filling_time(self.fill_distance, speed, density)
        disreef = max(t1 + self.filling_time(self.hold_distance, speed, density), self.disreef_at)
        t2 = self.filling_time(
            self.disreef_distance,
            speed if disreef_speed is None else disreef_speed,
            density if disreef_density is None else disreef_density,
        )
        return t1, disreef, t2

    def total_time(self, speed: float, density: float = L.FILL_REFERENCE_DENSITY) -> float:
        """Time from line stretch to full inflation [s] with the line-stretch speed throughout."""
        t1, disreef, t2 = self.stage_times(speed, density)
        return t1 if not self.reefed else disreef + t2

    def fraction(
        self,
        s: float,
        speed: float = REFERENCE_SPEED,
        density: float = L.FILL_REFERENCE_DENSITY,
        disreef_speed: float | None = None,
    ) -> float:
        """Inflated fraction [-] at ``s`` [s] after a line stretch at ``speed`` [m/s] (default
        :data:`REFERENCE_SPEED`), the formula of :func:`skydyn.core.drag.staged_fraction`."""
        t1, disreef, t2 = self.stage_times(speed, density, disreef_speed)
        return staged_fraction(self, s, t1, disreef, t2)

    def core_model(self) -> tuple[int, float, float, float]:
        """The law as the core reads it: (kind, a, b, start) (:mod:`skydyn.core.drag`)."""
        return L.INFLATION_STAGED, 0.0, 0.0, 0.0

    def core_stages(self) -> tuple[float, ...]:
        """The ``CF_FILL_DISTANCE`` ... ``CF_DENSITY_EXPONENT`` columns (:mod:`skydyn.core.layout`)."""
        return (
            self.fill_distance,
            self.exponent,
            self.reefed_fraction,
            self.hold_distance,
            self.disreef_at,
            self.disreef_distance,
            self.disreef_exponent,
            self.density_exponent,
        )


def staged_fraction(law: StagedInflation, s: float, t1: float, disreef: float, t2: float) -> float:
    """Inflated fraction [-] of ``law`` at ``s`` [s] given its stage times [s] (as the core's)."""
    r = law.reefed_fraction
    if s <= 0.0:
        return 0.0
    if s < t1:
        return r * (s / t1) ** law.exponent
    if r >= 1.0 or s <= disreef:
        return r
    x = (s - disreef) / t2
    if not x < 1.0:
        return 1.0
    return r + (1.0 - r) * x**law.disreef_exponent


def filling_inflation(
    kind: str, area: float, fill_factor: float = 1.0, density_exponent: float = 0.0
) -> StagedInflation:
    """An unreefed canopy of type ``kind`` (:data:`CANOPY_TYPES`) and area ``area`` [m^2].

    ``fill_factor`` scales the type's fill constant (packing scatter, say), in (0, 10].
    A ram-air ``kind`` gets its slider-reefed law (:func:`slider_inflation`).
    """
    check_range("fill_factor", fill_factor, 0.0, 10.0, "", low_open=True)
    spec = canopy_type(kind)
    if spec.slider is not None:
        return slider_inflation(area, kind, fill_factor, density_exponent)
    return StagedInflation(
        fill_distance=spec.fill_constant * fill_factor * nominal_diameter(area),
        exponent=spec.exponent,
        density_exponent=density_exponent,
        shock_coefficient=spec.shock_coefficient,
        name=kind,
    )


def slider_inflation(
    area: float, kind: str = "ram-air", fill_factor: float = 1.0, density_exponent: float = 0.0
) -> StagedInflation:
    """A slider-reefed ram-air canopy of ``area`` [m^2]: snatch, the slider-reefed stage, full.

    The stages' constants (:data:`~skydyn.models.filling_types.SLIDER`, per type) are estimates
    stated with their reasons there; ``fill_factor`` scales all three distances.
    """
    check_range("fill_factor", fill_factor, 0.0, 10.0, "", low_open=True)
    spec = canopy_type(kind)
    stages = spec.slider if spec.slider is not None else SLIDER
    d0 = nominal_diameter(area) * fill_factor
    return StagedInflation(
        fill_distance=spec.fill_constant * d0,
        exponent=spec.exponent,
        reefed_fraction=stages.reefed_fraction,
        hold_distance=stages.hold_constant * d0,
        disreef_distance=stages.disreef_constant * d0,
        disreef_exponent=stages.disreef_exponent,
        density_exponent=density_exponent,
        shock_coefficient=spec.shock_coefficient,
        name=kind,
    )


def reefed_inflation(
    kind: str,
    area: float,
    reefed_fraction: float,
    disreef_time: float,
    fill_factor: float = 1.0,
    density_exponent: float = 0.0,
) -> StagedInflation:
    """A round canopy or drogue of type ``kind`` reefed to ``reefed_fraction`` of its drag area
    until a cutter fires ``disreef_time`` [s] after line stretch, then filled.

    Knacke (Sec. 5) fills the reefed stage over the reefed canopy's own diameter,
    ``n D0 sqrt(r)`` (its drag area is r times the full one), and the last stage over the rest.
    """
    check_range("fill_factor", fill_factor, 0.0, 10.0, "", low_open=True)
    check_range("reefed_fraction", reefed_fraction, 0.0, 1.0, "", low_open=True)
    spec = canopy_type(kind)
    d = spec.fill_constant * fill_factor * nominal_diameter(area)
    return StagedInflation(
        fill_distance=d * math.sqrt(reefed_fraction),
        exponent=spec.exponent,
        reefed_fraction=reefed_fraction,
        disreef_at=disreef_time,
        disreef_distance=d * (1.0 - math.sqrt(reefed_fraction)) if reefed_fraction < 1.0 else d,
        disreef_exponent=spec.exponent,
        density_exponent=density_exponent,
        shock_coefficient=spec.shock_coefficient,
        name=f"{kind} reefed",
    )


def filling_law(
    kind: str,
    area: float,
    fill_factor: float = 1.0,
    reefed_fraction: float | None = None,
    disreef_time: float = 2.0,
) -> StagedInflation:
    """The filling law of a canopy of type ``kind`` and area ``area`` [m^2]: slider-reefed for a
    ram-air type, reefed to ``reefed_fraction`` until ``disreef_time`` [s] when one is given,
    unreefed otherwise."""
    if reefed_fraction is not None and canopy_type(kind).slider is None:
        return reefed_inflation(kind, area, reefed_fraction, disreef_time, fill_factor)
    return filling_inflation(kind, area, fill_factor)
