"""The bodies that fall: the jumper and the canopies, as immutable validated parameters."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..checks import ParameterError, check_range
from ..constants import STANDARD_GRAVITY
from .aerodynamics import MachTable
from .inflation import ExponentialInflation, InflationLaw
from .polar import Polar
from .schedule import DragSchedule
from .triggers import AltitudeTrigger, Trigger

#: Density [kg/m^3] and gravity [m/s^2] of the U.S. Standard Atmosphere at sea level, the
#: conditions at which skydivers quote terminal speeds.
SEA_LEVEL_DENSITY = 1.225

__all__ = ["Canopy", "Jumper", "terminal_speed"]


def terminal_speed(mass: float, gravity: float, density: float, drag_area: float) -> float:
    """Speed at which drag balances weight, sqrt(2 m g / (rho CdA)) [m/s] (Kosaido et al. 2026, Eq. 31).

    ``mass`` [kg], ``gravity`` [m/s^2], ``density`` [kg/m^3], ``drag_area`` Cd*A [m^2].
    """
    return math.sqrt(2.0 * mass * gravity / (density * drag_area))


@dataclass(frozen=True)
class Jumper:
    """A jumper in freefall: the whole falling mass and its drag in freefall.

    Parameters
    ----------
    mass : float
        Exit weight as mass: jumper plus clothing and gear [kg], in (0, 1000].
        Default 80 kg (Kosaido et al. 2026, Table 1).
    drag_coefficient : float or MachTable
        Freefall drag coefficient on ``area`` [-], in (0, 10], default 1.0; or a
        :class:`~skydyn.models.aerodynamics.MachTable` of C_D against Mach number.
    area : float
        Reference (frontal) area [m^2], in (0, 50]. Default 0.7 m^2.
    horizontal_drag_ratio : float
        The drag area the jumper shows a horizontal relative wind over the one it shows the
        vertical relative wind [-], in (0, 5]. Default 1 (the same drag every way). A belly
        flyer shows its chest to the air below and its head to the air ahead: the
        "Slick Sin" skydiver of hartmandrector/polar has C_D 0.467 head-on and 1.505 flat, a
        ratio of 0.31 (FLIGHT-REFERENCE.md §2). It acts only with horizontal motion (the
        aircraft's throw, wind).
    lift_coefficient : float
        Trim lift coefficient on ``area`` [-], in [0, 5]: a wingsuit or a tracking suit flies
        (:mod:`skydyn.models.polar`). Default 0: drag only.
    drag_schedule : DragSchedule, optional
        The freefall drag area through the fall, by time or height, as the body changes
        position (:mod:`skydyn.models.schedule`); it replaces ``drag_area`` (and scales a Mach
        table's drag by its ratio to it). Default none.

    Use :meth:`from_drag_area` when only the product ``Cd * A`` is known.
    """

    mass: float = 80.0
    drag_coefficient: float | MachTable = 1.0
    area: float = 0.7
    horizontal_drag_ratio: float = 1.0
    lift_coefficient: float = 0.0
    drag_schedule: DragSchedule | None = None

    def __post_init__(self) -> None:
        check_range("mass", self.mass, 0.0, 1000.0, "kg", low_open=True)
        if not isinstance(self.drag_coefficient, MachTable):
            check_range("drag_coefficient", self.drag_coefficient, 0.0, 10.0, "", low_open=True)
        check_range("area", self.area, 0.0, 50.0, "m^2", low_open=True)
        check_range("horizontal_drag_ratio", self.horizontal_drag_ratio, 0.0, 5.0, "", low_open=True)
        check_range("lift_coefficient", self.lift_coefficient, 0.0, 5.0, "")

    @property
    def lift_area(self) -> float:
        """C_L S in freefall [m^2]: 0 for a jumper without lift."""
        return self.lift_coefficient * self.area

    @classmethod
    def flying(
        cls, mass: float, area: float, polar: Polar, lift_coefficient: float, **options: object
    ) -> Jumper:
        """A jumper with lift (a wingsuit, a tracking suit) flown at ``lift_coefficient`` on ``polar``.

        ``mass`` [kg], ``area`` the polar's reference area [m^2]; the drag coefficient is the
        polar's at the trim lift coefficient (a :class:`~skydyn.models.polar.GlidePolar` or a
        :class:`~skydyn.models.polar.TabulatedPolar`).
        """
        drag = polar.drag(lift_coefficient)
        return cls(mass=mass, drag_coefficient=drag, area=area, lift_coefficient=lift_coefficient, **options)  # type: ignore[arg-type]

    @classmethod
    def from_drag_area(cls, mass: float, drag_area: float) -> Jumper:
        """A jumper of ``mass`` [kg] with freefall drag area ``drag_area`` = Cd*A [m^2].

        Stored as ``drag_coefficient = 1`` on ``area = drag_area``.
        """
        check_range("drag_area", drag_area, 0.0, 50.0, "m^2", low_open=True)
        return cls(mass=mass, drag_coefficient=1.0, area=drag_area)

    @classmethod
    def from_terminal_speed(
        cls,
        mass: float,
        terminal_speed: float,
        *,
        density: float = SEA_LEVEL_DENSITY,
        gravity: float = STANDARD_GRAVITY,
    ) -> Jumper:
        """A jumper whose terminal speed is ``terminal_speed`` [m/s] at sea level.

        Skydivers know their fall rate in a position (120 mph belly-to-earth,
        160 mph head-down; USPA Skydiver's Information Manual, section 6-3),
        quoted near the ground. At terminal speed drag balances weight,
        m g = rho v^2 CdA / 2, so

            CdA = 2 m g / (rho v^2)

        with rho = 1.225 kg/m^3 and g = 9.80665 m/s^2 unless given. Stored as
        ``drag_coefficient = 1`` on ``area = CdA``.
        """
        check_range("mass", mass, 0.0, 1000.0, "kg", low_open=True)
        check_range("terminal_speed", terminal_speed, 1.0, 500.0, "m/s")
        drag_area = 2.0 * mass * gravity / (density * terminal_speed**2)
        return cls.from_drag_area(mass, drag_area)

    @property
    def drag_area(self) -> float:
        """Freefall drag area Cd*A [m^2] (at low Mach numbers for a Mach-dependent C_D)."""
        cd = self.drag_coefficient
        return (cd.subsonic if isinstance(cd, MachTable) else cd) * self.area

    def drag_area_at(self, mach: float) -> float:
        """Freefall drag area Cd(M)*A [m^2] at Mach number ``mach``."""
        cd = self.drag_coefficient
        return (cd(mach) if isinstance(cd, MachTable) else cd) * self.area

    def terminal_speed(self, density: float = SEA_LEVEL_DENSITY, gravity: float = STANDARD_GRAVITY) -> float:
        """Subsonic terminal speed sqrt(2 m g / (rho CdA)) [m/s], at sea level unless given."""
        return math.sqrt(2.0 * self.mass * gravity / (density * self.drag_area))


@dataclass(frozen=True)
class Canopy:
    """A parachute: its full drag, when it is deployed and how it opens.

    Deployment starts when the jumper falls through ``deploy_altitude``; for
    ``line_stretch_time`` the lines and canopy unstow and add no drag; then the
    drag area grows as ``inflation`` prescribes (Kosaido et al. 2026, Sec. 2.1.2).

    Parameters
    ----------
    area : float
        Canopy reference area [m^2], in (0, 5000]. Default 25 m^2.
    drag_coefficient : float
        Drag coefficient on ``area`` when fully open [-], in (0, 10]. Default 1.5.
    deploy_altitude : float
        Geometric altitude above mean sea level at which deployment starts [m].
        Default 500 m. Used when ``trigger`` is not given (and ignored otherwise).
    line_stretch_time : float
        Delay from deployment to line stretch, during which no canopy drag acts
        [s], in [0, 60]. Default 0.5 s.
    inflation : InflationLaw
        Inflated fraction against time after line stretch; default the paper's
        exponential law with tau = 0.8 s.
    name : str
        A label for reports, e.g. ``"main"`` or ``"drogue"``.
    trigger : Trigger, optional
        When deployment starts (:mod:`skydyn.models.triggers`: altitude, time after
        exit, speed, an AAD rule or a callable); default an altitude trigger at
        ``deploy_altitude``.
    releases : str, optional
        Name of a canopy (a drogue, say) released, its drag removed, the moment
        this one deploys.
    max_deploy_speed : float, optional
        The manufacturer's maximum deployment speed [m/s]; faster openings are
        flagged.
    lift_coefficient : float
        Trim lift coefficient on ``area`` [-], in [0, 5]. Default 0: a canopy of pure drag (a
        round canopy, a drogue), which drifts with the wind. A ram-air canopy flies
        (:meth:`ram_air`), steered as the jump's :class:`~skydyn.models.flight.Steering` says.
    stall_drag_coefficient : float
        A lifting canopy's drag coefficient on ``area`` when the air meets it square on (opening in
        a vertical relative wind) [-], in (0, 5]. Default 1.17, a square flat plate normal to the
        flow (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3): an estimate for a stalled ram-air wing.
    includes_pilot : bool
        Whether ``drag_coefficient`` is the whole system's, the pilot's and the lines' drag
        included (C_D = C_D,canopy + (C_D A)_pilot / S + (C_D A)_lines / S): the jumper's
        freefall drag and lift then fade out as this canopy inflates. Default False (the
        paper's model: the jumper's freefall drag stays).

    Notes
    -----
    A ram-air canopy descends slowly because it flies: its lift, not its drag,
    carries most of the weight. Modelled as pure drag, as in the paper, it needs an
    effective drag area several times its planform area to match a real descent
    rate; :meth:`ram_air` gives it lift.
    """

    area: float = 25.0
    drag_coefficient: float = 1.5
    deploy_altitude: float = 500.0
    line_stretch_time: float = 0.5
    inflation: InflationLaw = field(default_factory=ExponentialInflation)
    name: str = "main"
    trigger: Trigger | None = None
    releases: str | None = None
    max_deploy_speed: float | None = None
    lift_coefficient: float = 0.0
    includes_pilot: bool = False
    stall_drag_coefficient: float = 1.17

    def __post_init__(self) -> None:
        check_range("canopy_area", self.area, 0.0, 5000.0, "m^2", low_open=True)
        check_range("canopy lift_coefficient", self.lift_coefficient, 0.0, 5.0, "")
        check_range("stall_drag_coefficient", self.stall_drag_coefficient, 0.0, 5.0, "", low_open=True)
        check_range("canopy_cd", self.drag_coefficient, 0.0, 10.0, "", low_open=True)
        check_range("line_stretch_time", self.line_stretch_time, 0.0, 60.0, "s")
        if self.trigger is None:
            object.__setattr__(self, "trigger", AltitudeTrigger(self.deploy_altitude))
        elif isinstance(self.trigger, AltitudeTrigger):
            object.__setattr__(self, "deploy_altitude", self.trigger.altitude)
        if not callable(getattr(self.trigger, "value", None)):
            raise ParameterError(f"trigger = {self.trigger!r} has no value(t, y) method")
        if self.max_deploy_speed is not None:
            check_range("max_deploy_speed", self.max_deploy_speed, 0.0, 2000.0, "m/s", low_open=True)
        if self.releases is not None and self.releases == self.name:
            raise ParameterError(f"releases = {self.releases!r} names the canopy itself")

    @property
    def drag_area(self) -> float:
        """Full drag area Cd*A [m^2]."""
        return self.drag_coefficient * self.area

    @property
    def lift_area(self) -> float:
        """Full lift area C_L S [m^2] at trim: 0 for a canopy of pure drag."""
        return self.lift_coefficient * self.area

    @property
    def flies(self) -> bool:
        """Whether the canopy has lift or carries the pilot's drag (it is then steered)."""
        return self.lift_coefficient > 0.0 or self.includes_pilot

    @classmethod
    def ram_air(
        cls,
        area: float,
        polar: Polar,
        lift_coefficient: float,
        pilot_drag_area: float,
        line_drag_area: float,
        **options: object,
    ) -> Canopy:
        """A gliding ram-air canopy of ``area`` [m^2] flown at ``lift_coefficient`` on ``polar``
        (parabolic or tabulated, :mod:`skydyn.models.polar`).

        The system's drag coefficient is the canopy's polar C_D plus the pilot's and the lines'
        drag areas [m^2] over the area (FLIGHT-REFERENCE.md §2, after B. LeBlanc, Performance
        Designs, "Advanced Wing Loading Concepts"): two sizes of one canopy at the same wing
        loading do not fly alike.
        """
        check_range("pilot_drag_area", pilot_drag_area, 0.0, 10.0, "m^2")
        check_range("line_drag_area", line_drag_area, 0.0, 10.0, "m^2")
        check_range("canopy_area", area, 0.0, 5000.0, "m^2", low_open=True)
        drag = polar.drag(lift_coefficient) + (pilot_drag_area + line_drag_area) / area
        return cls(
            area=area,
            drag_coefficient=drag,
            lift_coefficient=lift_coefficient,
            includes_pilot=True,
            **options,  # type: ignore[arg-type]
        )

    @property
    def deploys_at_altitude(self) -> bool:
        """Whether the trigger is an altitude (the common case)."""
        return isinstance(self.trigger, AltitudeTrigger)

    def wing_loading(self, mass: float) -> float:
        """Exit weight over canopy area [kg/m^2] (multiply by 0.2048 for lb/ft^2)."""
        return mass / self.area

    @classmethod
    def from_wing_loading(cls, mass: float, wing_loading: float, **options: object) -> Canopy:
        """A canopy sized to carry ``mass`` [kg] at ``wing_loading`` [kg/m^2].

        Wing loading is exit weight over canopy area (skydivers quote lb/ft^2:
        190 lb on 150 ft^2 is 1.27 lb/ft^2 = 6.2 kg/m^2).
        """
        check_range("wing_loading", wing_loading, 0.0, 100.0, "kg/m^2", low_open=True)
        return cls(area=mass / wing_loading, **options)  # type: ignore[arg-type]
