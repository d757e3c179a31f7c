"""The fields of a jump: each one's name, type, default, place in a scenario file, dimension and help.

:class:`JumpFields` is the table itself, the fields :class:`~skydyn.spec.JumpSpec` holds;
:data:`FIELDS` describes each one (:class:`SpecField`) for the command line, scenario files,
sweeps and Monte Carlo studies.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from ..models.filling_types import CANOPY_TYPES
from ..models.gravity import MEAN_EARTH_RADIUS, STANDARD_GRAVITY
from .flight_fields import FlightFields

__all__ = [
    "DEPRECATED",
    "FIELDS",
    "MALFUNCTION_DRAG_FRACTION",
    "MAX_VERTICAL_EXIT_SPEED",
    "TOTAL_MALFUNCTION_DRAG_AREA",
    "JumpFields",
    "SpecField",
    "numeric_fields",
]

#: The largest vertical speed at exit [m/s]. A jump plane flies level and a balloon hangs still, so
#: a jumper leaves with next to no vertical speed; 60 m/s (134 mph) is above a belly-to-earth
#: terminal speed (54 m/s, 120 mph), which no exit starts faster than, and it rejects the classic
#: slip of typing the aircraft's airspeed (a Twin Otter's 80-90 kt, 41-46 m/s, passes; a King Air's or
#: Skyvan's 110-130 kt, 57-67 m/s, mostly does not; the forward speed is not modelled yet).
MAX_VERTICAL_EXIT_SPEED = 60.0

#: The drag area [m^2] left by a total malfunction (a pilot chute in tow, or a bag lock): the main
#: never leaves its bag, or the bag never opens, so only the pilot chute and the bag drag. A 30-inch
#: (0.76 m) pilot chute has 0.46 m^2 of flat area; at a drag coefficient of about 0.75 on it (the
#: upper end of the 0.62-0.77 Knacke's *Parachute Recovery Systems Design Manual*, Table 5-1, gives
#: for hemispherical canopies) it drags 0.34 m^2, and a bag of 0.3 m by 0.2 m at C_D 1 about
#: 0.06 m^2 more. An estimate, not a measurement: give malfunction_drag_fraction to change it.
TOTAL_MALFUNCTION_DRAG_AREA = 0.4

#: The fraction of the main's drag area a malfunctioned main flies with, by malfunction; a total
#: malfunction has the fixed :data:`TOTAL_MALFUNCTION_DRAG_AREA` instead. Stated assumptions, not
#: measurements: a streamer (the canopy out of the bag, lines stretched, not inflated) is a
#: high-speed malfunction, 10 % leaving the default jump (37.5 m^2 of main, 0.7 m^2 of jumper) at
#: 17 m/s, three times the open main's 5.8 m/s; a partial (a line-over, broken lines, cells closed)
#: is a low-speed one that still calls for a cutaway, 40 % leaving 9.0 m/s, above the 7.5 m/s of a
#: survivable canopy landing (:class:`skydyn.outcomes.Limits`).
MALFUNCTION_DRAG_FRACTION = {"total": None, "streamer": 0.10, "partial": 0.40}

_TYPES = tuple(CANOPY_TYPES)

#: Old names still read, with a warning: old name -> field. ``exit_speed`` was the vertical exit
#: speed; it is now the aircraft's airspeed, as jumpers mean it.
DEPRECATED: dict[str, str] = {}


def _spec(section: str, key: str, dimension: str | None, help: str, **extra: Any) -> dict[str, Any]:
    return {"section": section, "key": key, "dimension": dimension, "help": help, **extra}


@dataclass(frozen=True)
class VerticalFields:
    """The vertical fields of a jump, in SI units, with their defaults."""

    # The jump
    exit_altitude: float = field(
        default=5000.0, metadata=_spec("jump", "exit_altitude", "length", "exit altitude [m]")
    )
    ground_altitude: float = field(
        default=0.0,
        metadata=_spec("jump", "ground_altitude", "length", "elevation of the ground above sea level [m]"),
    )
    altitude_reference: str = field(
        default="msl",
        metadata=_spec(
            "jump",
            "altitude_reference",
            None,
            "exit and opening altitudes above sea level (msl) or ground (agl)",
            choices=("msl", "agl"),
        ),
    )
    vertical_exit_speed: float = field(
        default=0.0,
        metadata=_spec(
            "jump",
            "vertical_exit_speed",
            "speed",
            f"downward speed at exit [m/s], at most {MAX_VERTICAL_EXIT_SPEED:g} m/s; "
            "not the aircraft's airspeed",
        ),
    )
    # The jumper
    mass: float = field(
        default=80.0, metadata=_spec("jumper", "mass", "mass", "exit weight: jumper, clothing and rig [kg]")
    )
    cd: float = field(
        default=1.0, metadata=_spec("jumper", "cd", "dimensionless", "freefall drag coefficient")
    )
    area: float = field(
        default=0.7, metadata=_spec("jumper", "area", "area", "freefall reference area [m^2]")
    )
    drag_area: float | None = field(
        default=None,
        metadata=_spec(
            "jumper", "drag_area", "area", "freefall drag area Cd*A [m^2], instead of cd and area"
        ),
    )
    terminal_speed: float | None = field(
        default=None,
        metadata=_spec(
            "jumper",
            "terminal_speed",
            "speed",
            "sea-level terminal speed [m/s] in the jumper's position, instead of cd and area",
        ),
    )
    mach_drag: str = field(
        default="none",
        metadata=_spec(
            "jumper",
            "mach_drag",
            None,
            "Mach dependence of the jumper's drag: none, or human (transonic rise)",
            choices=("none", "human"),
        ),
    )
    # The main canopy
    canopy: bool = field(
        default=True, metadata=_spec("canopy", "enabled", None, "whether a main canopy is carried")
    )
    canopy_area: float = field(default=25.0, metadata=_spec("canopy", "area", "area", "canopy area [m^2]"))
    wing_loading: float | None = field(
        default=None,
        metadata=_spec(
            "canopy", "wing_loading", "wing_loading", "exit weight over canopy area [kg/m^2], instead of area"
        ),
    )
    canopy_cd: float = field(
        default=1.5, metadata=_spec("canopy", "cd", "dimensionless", "canopy drag coefficient")
    )
    deploy_altitude: float = field(
        default=500.0, metadata=_spec("canopy", "deploy_altitude", "length", "deployment altitude [m]")
    )
    line_stretch: float = field(
        default=0.5,
        metadata=_spec("canopy", "line_stretch", "time", "delay from deployment to line stretch [s]"),
    )
    inflation: str = field(
        default="exponential",
        metadata=_spec(
            "canopy",
            "inflation",
            None,
            "inflation model; filling: t_f = n D0 / v by canopy_type (Knacke)",
            choices=("exponential", "instant", "logistic", "filling"),
        ),
    )
    tau: float = field(
        default=0.8, metadata=_spec("canopy", "tau", "time", "exponential inflation time constant [s]")
    )
    logistic_midpoint: float = field(
        default=1.0,
        metadata=_spec(
            "canopy",
            "logistic_midpoint",
            "time",
            "logistic inflation: time of fastest inflation after line stretch [s]",
        ),
    )
    logistic_rate: float = field(
        default=5.0, metadata=_spec("canopy", "logistic_rate", "frequency", "logistic inflation rate [1/s]")
    )
    canopy_type: str = field(
        default="ram-air",
        metadata=_spec("canopy", "type", None, "canopy type for inflation = filling", choices=_TYPES),
    )
    fill_factor: float = field(
        default=1.0,
        metadata=_spec("canopy", "fill_factor", "dimensionless", "scales every filling law's fill constants"),
    )
    reefed_fraction: float | None = field(
        default=None,
        metadata=_spec("canopy", "reefed_fraction", "dimensionless", "a round main's reefed drag fraction"),
    )
    disreef_time: float = field(
        default=2.0, metadata=_spec("canopy", "disreef_time", "time", "disreef after line stretch [s]")
    )
    canopy_max_speed: float | None = field(
        default=None,
        metadata=_spec(
            "canopy", "max_deploy_speed", "speed", "manufacturer's maximum deployment speed [m/s]"
        ),
    )
    main_malfunction: str = field(
        default="none",
        metadata=_spec(
            "canopy",
            "malfunction",
            None,
            "the main deploys but fails: total (pilot chute in tow or bag lock: only the pilot chute "
            f"and bag drag, {TOTAL_MALFUNCTION_DRAG_AREA:g} m^2), streamer "
            f"({MALFUNCTION_DRAG_FRACTION['streamer']:.0%} of the main's drag area) or partial "
            f"({MALFUNCTION_DRAG_FRACTION['partial']:.0%})",
            choices=("none", *MALFUNCTION_DRAG_FRACTION),
        ),
    )
    malfunction_drag_fraction: float | None = field(
        default=None,
        metadata=_spec(
            "canopy",
            "malfunction_drag_fraction",
            "dimensionless",
            "fraction of the main's drag area a malfunctioned main flies with, in (0, 1]; "
            "default by malfunction (see main_malfunction)",
        ),
    )
    # A drogue
    drogue_area: float | None = field(
        default=None, metadata=_spec("drogue", "area", "area", "drogue area [m^2]; no drogue when not given")
    )
    drogue_cd: float = field(
        default=0.8, metadata=_spec("drogue", "cd", "dimensionless", "drogue drag coefficient")
    )
    drogue_deploy_time: float | None = field(
        default=None,
        metadata=_spec("drogue", "deploy_time", "time", "drogue deployment, seconds after exit [s]"),
    )
    drogue_deploy_altitude: float | None = field(
        default=None, metadata=_spec("drogue", "deploy_altitude", "length", "drogue deployment altitude [m]")
    )
    drogue_deploy_speed: float | None = field(
        default=None,
        metadata=_spec("drogue", "deploy_speed", "speed", "drogue deployment when reaching this speed [m/s]"),
    )
    drogue_line_stretch: float = field(
        default=0.2, metadata=_spec("drogue", "line_stretch", "time", "drogue line-stretch delay [s]")
    )
    drogue_tau: float = field(
        default=0.3, metadata=_spec("drogue", "tau", "time", "drogue inflation time constant [s]")
    )
    drogue_inflation: str = field(
        default="exponential",
        metadata=_spec("drogue", "inflation", None, "drogue inflation", choices=("exponential", "filling")),
    )
    release_drogue: bool = field(
        default=True, metadata=_spec("drogue", "release", None, "release the drogue when the main deploys")
    )
    # A reserve fired by an automatic activation device
    reserve_area: float | None = field(
        default=None,
        metadata=_spec("reserve", "area", "area", "reserve area [m^2]; no reserve when not given"),
    )
    reserve_cd: float = field(
        default=1.5, metadata=_spec("reserve", "cd", "dimensionless", "reserve drag coefficient")
    )
    aad_altitude: float = field(
        default=225.0,
        metadata=_spec("reserve", "aad_altitude", "length", "AAD firing height above ground [m]"),
    )
    aad_speed: float = field(
        default=35.0, metadata=_spec("reserve", "aad_speed", "speed", "AAD firing speed [m/s]")
    )
    cutaway_altitude: float | None = field(
        default=None,
        metadata=_spec(
            "reserve",
            "cutaway_altitude",
            "length",
            "with a main malfunction: the altitude at which the jumper cuts the main away and deploys "
            "the reserve by hand [m], instead of the AAD; below the main's deploy_altitude",
        ),
    )
    reserve_line_stretch: float = field(
        default=0.3, metadata=_spec("reserve", "line_stretch", "time", "reserve line-stretch delay [s]")
    )
    reserve_inflation: str = field(
        default="exponential",
        metadata=_spec("reserve", "inflation", None, "reserve inflation", choices=("exponential", "filling")),
    )
    # The air and gravity
    atmosphere: str = field(
        default="us1976",
        metadata=_spec(
            "atmosphere",
            "model",
            None,
            "atmosphere model",
            choices=("us1976", "nasa-glenn", "constant", "table"),
        ),
    )
    temperature_offset: float = field(
        default=0.0,
        metadata=_spec(
            "atmosphere", "temperature_offset", "temperature_difference", "hot (+) or cold (-) day offset [K]"
        ),
    )
    atmosphere_table: str | None = field(
        default=None,
        metadata=_spec("atmosphere", "table", None, "CSV of a measured profile, for model = table"),
    )
    constant_density: float = field(
        default=1.225,
        metadata=_spec("atmosphere", "density", "density", "density for model = constant [kg/m^3]"),
    )
    gravity: str = field(
        default="9.81", metadata=_spec("gravity", "model", None, "a value [m/s^2], inverse-square, or wgs84")
    )
    latitude: float | None = field(
        default=None,
        metadata=_spec("gravity", "latitude", "angle", "latitude of the drop zone for wgs84 gravity [deg]"),
    )
    gravity_surface: float | None = field(
        default=None,
        metadata=_spec(
            "gravity",
            "surface",
            "acceleration",
            "inverse-square gravity: the acceleration at the planet's radius (sea level) [m/s^2]; "
            f"default {STANDARD_GRAVITY:g} (a bare number is m/s^2 in every unit system)",
        ),
    )
    planet_radius: float | None = field(
        default=None,
        metadata=_spec(
            "gravity",
            "radius",
            "length",
            f"inverse-square gravity: the planet's radius [m]; default {MEAN_EARTH_RADIUS:.1f}, "
            "the Earth's mean",
        ),
    )
    # The numerics
    method: str = field(
        default="rk4",
        metadata=_spec("simulation", "method", None, "integration method", choices=("rk4", "dop853")),
    )
    dt: float = field(default=0.05, metadata=_spec("simulation", "dt", "time", "RK4 time step [s]"))
    t_max: float = field(default=3000.0, metadata=_spec("simulation", "t_max", "time", "time limit [s]"))


@dataclass(frozen=True)
class JumpFields(FlightFields, VerticalFields):
    """The fields of a jump, in SI units, with their defaults; :class:`~skydyn.spec.JumpSpec` checks them.

    The vertical ones first, then the horizontal ones (:mod:`.flight_fields`).
    """


@dataclass(frozen=True)
class SpecField:
    """How a :class:`JumpSpec` field is named, placed in a file and parsed."""

    name: str
    section: str
    key: str
    dimension: str | None
    help: str
    default: Any
    choices: tuple[str, ...] | None
    kind: type

    @property
    def option(self) -> str:
        """Its command-line option, e.g. ``--canopy-area``."""
        return "--" + self.name.replace("_", "-")


def _kind(annotation: Any) -> type:
    text = str(annotation)
    if "bool" in text:
        return bool
    if "float" in text:
        return float
    return str


#: Every field, in order.
FIELDS: dict[str, SpecField] = {
    f.name: SpecField(
        f.name,
        f.metadata["section"],
        f.metadata["key"],
        f.metadata["dimension"],
        f.metadata["help"],
        f.default,
        f.metadata.get("choices"),
        _kind(f.type),
    )
    for f in fields(JumpFields)
}


def numeric_fields() -> list[str]:
    """The names of the fields a sweep or a Monte Carlo study may vary."""
    return [name for name, f in FIELDS.items() if f.dimension is not None]
