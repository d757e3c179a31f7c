"""A jump's definition: the jumper, the canopies with their triggers, the air, gravity and the ground.

>>> from skydyn import Scenario
>>> Scenario().exit_altitude, Scenario().canopy.area
(5000.0, 25.0)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .checks import ParameterError, check_range
from .models.atmosphere import Atmosphere, get_atmosphere
from .models.bodies import Canopy, Jumper
from .models.flight import Aircraft, Steering
from .models.gravity import GravityModel, get_gravity
from .models.wind import CALM, WindProfile

__all__ = ["Deployment", "Scenario"]


@dataclass(frozen=True)
class Scenario:
    """Everything that defines a jump, in SI units.

    Altitudes are geometric, above mean sea level (MSL); ``ground_altitude``
    is the drop zone's elevation, and heights above ground are altitude minus it.

    Parameters
    ----------
    jumper : Jumper
        Mass and freefall drag. Default: the paper's jumper (Table 1).
    canopies : tuple of Canopy
        Parachutes carried, each deployed by its own trigger; empty for a fall
        without a canopy. Default: one 25 m^2 canopy opened at 500 m.
    exit_altitude : float
        Geometric altitude of exit above mean sea level [m]. Default 5 000 m.
    atmosphere : Atmosphere or str
        Air model or its registered name. Default ``"us1976"`` (U.S. Standard Atmosphere 1976).
    gravity : float, GravityModel or str
        Gravitational acceleration [m/s^2], a model from :mod:`skydyn.models.gravity`,
        or its name. Default 9.81 (Table 1).
    ground_altitude : float
        Geometric altitude of the ground above mean sea level [m]. Default 0.
    exit_speed : float
        Downward speed at exit [m/s], in [0, 2000]. Default 0 (start at rest).
    wind : WindProfile
        The wind against altitude (:mod:`skydyn.models.wind`). Default calm.
    aircraft : Aircraft
        The aircraft's airspeed and jump-run heading at exit (:mod:`skydyn.models.flight`);
        the jumper leaves with its velocity over the ground. Default at rest in the air.
    steering : Steering
        How a canopy with lift is flown (and a lifting jumper's freefall heading).
    exit_position : (float, float)
        Where the jump starts, (east, north) [m] in the frame of the results. Default (0, 0):
        positions are then from the point on the ground below exit.
    target : (float, float), optional
        The landing target (east, north) [m], which a canopy steering to a target flies to;
        default the point below exit.

    Positions are metres east and north in a local frame over a flat Earth. A jump with no
    wind, no aircraft speed and no lift moves only vertically: the paper's model exactly.
    """

    jumper: Jumper = field(default_factory=Jumper)
    canopies: tuple[Canopy, ...] = field(default_factory=lambda: (Canopy(),))
    exit_altitude: float = 5000.0
    atmosphere: Atmosphere | str = "us1976"
    gravity: float | GravityModel | str = 9.81
    ground_altitude: float = 0.0
    exit_speed: float = 0.0
    wind: WindProfile = CALM
    aircraft: Aircraft = field(default_factory=Aircraft)
    steering: Steering = field(default_factory=Steering)
    exit_position: tuple[float, float] = (0.0, 0.0)
    target: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "atmosphere", get_atmosphere(self.atmosphere))
        object.__setattr__(self, "canopies", tuple(self.canopies))
        if isinstance(self.gravity, str):
            object.__setattr__(self, "gravity", get_gravity(self.gravity))
        air = self.air
        check_range("exit_altitude", self.exit_altitude, air.min_altitude, air.max_altitude, "m")
        check_range(
            "ground_altitude", self.ground_altitude, air.min_altitude, self.exit_altitude, "m", high_open=True
        )
        if not isinstance(self.gravity, GravityModel):
            check_range("gravity", self.gravity, 0.0, 100.0, "m/s^2", low_open=True)
        check_range("exit_speed", self.exit_speed, 0.0, 2000.0, "m/s")
        self._check_horizontal()
        names = [c.name for c in self.canopies]
        for canopy in self.canopies:
            if not isinstance(canopy, Canopy):
                raise ParameterError(f"canopies must hold Canopy objects, not {type(canopy).__name__}")
            if canopy.deploys_at_altitude:
                check_range(
                    "deploy_altitude",
                    canopy.deploy_altitude,
                    self.ground_altitude,
                    self.exit_altitude,
                    "m",
                    low_open=True,
                )
            if canopy.releases is not None and canopy.releases not in names:
                raise ParameterError(
                    f"releases = {canopy.releases!r} names no canopy of this jump; "
                    f"canopies: {', '.join(names)}"
                )
        if len(set(names)) != len(names):
            raise ParameterError(f"canopy names must differ, got {names}")

    def _check_horizontal(self) -> None:
        for name, kind in (("wind", WindProfile), ("aircraft", Aircraft), ("steering", Steering)):
            if not isinstance(getattr(self, name), kind):
                raise ParameterError(
                    f"{name} must be a {kind.__name__}, not {type(getattr(self, name)).__name__}"
                )
        for name in ("exit_position", "target"):
            point = getattr(self, name)
            if point is None:
                continue
            if len(point) != 2:
                raise ParameterError(f"{name} = {point!r} must be (east, north) in m")
            east = check_range(f"{name} east", point[0], -1e6, 1e6, "m")
            north = check_range(f"{name} north", point[1], -1e6, 1e6, "m")
            object.__setattr__(self, name, (east, north))

    @property
    def flies(self) -> bool:
        """Whether anything of the jump has lift or carries the pilot's drag (it is steered)."""
        return self.jumper.lift_coefficient > 0.0 or any(c.flies for c in self.canopies)

    @property
    def horizontal(self) -> bool:
        """Whether the jump moves horizontally: wind, the aircraft's speed, or lift."""
        return not self.wind.is_calm or self.aircraft.airspeed > 0.0 or self.flies

    @property
    def landing_target(self) -> tuple[float, float]:
        """The target a steered canopy flies to: ``target``, or the point below exit."""
        return self.target if self.target is not None else self.exit_position

    @property
    def air(self) -> Atmosphere:
        """The atmosphere model (``atmosphere`` resolved to an object)."""
        assert isinstance(self.atmosphere, Atmosphere)
        return self.atmosphere

    @property
    def canopy(self) -> Canopy | None:
        """The first canopy, or None for a fall without one."""
        return self.canopies[0] if self.canopies else None

    def gravity_at(self, altitude: float) -> float:
        """Gravitational acceleration [m/s^2] at ``altitude`` [m]."""
        return self.gravity(altitude) if callable(self.gravity) else float(self.gravity)


@dataclass(frozen=True)
class Deployment:
    """A canopy's deployment: when it started and when its lines stretched."""

    canopy: Canopy
    time: float
    """Time of deployment [s after exit]."""
    altitude: float
    """Altitude at deployment [m]."""
    speed: float
    """Speed at deployment [m/s]."""
    line_stretch_time: float
    """Time of line stretch [s after exit]."""
    east: float = 0.0
    """Position east at deployment [m]."""
    north: float = 0.0
    """Position north at deployment [m]."""
