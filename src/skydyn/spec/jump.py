"""A jump as named parameters, checked, and the scenario the physics runs on built from it."""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Collection
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from ..checks import ParameterError, check_range
from ..models.aerodynamics import HUMAN_FREEFALL
from ..models.atmosphere import ConstantDensity, TabulatedAtmosphere, get_atmosphere
from ..models.bodies import Canopy, Jumper
from ..models.filling import filling_law
from ..models.gravity import MEAN_EARTH_RADIUS, STANDARD_GRAVITY, InverseSquareGravity, get_gravity
from ..models.inflation import ExponentialInflation, InflationLaw, InstantInflation, LogisticInflation
from ..models.triggers import AadTrigger, AltitudeTrigger, SpeedTrigger, TimeTrigger, Trigger
from ..results import JumpResult
from ..simulation import Scenario, simulate
from .alternatives import REPLACED, check_alternatives
from .fields import (
    FIELDS,
    MALFUNCTION_DRAG_FRACTION,
    MAX_VERTICAL_EXIT_SPEED,
    TOTAL_MALFUNCTION_DRAG_AREA,
    JumpFields,
)
from .flight import check_freefall_plan, flying_jumper, forecast_temperature_offset, horizontal, main_canopy

__all__ = ["MAX_PLANET_RADIUS", "USPA_MINIMUM_OPENING", "JumpSpec"]

#: USPA minimum container-opening altitudes [ft above ground] (Skydiver's Information Manual,
#: Basic Safety Requirements 2-1.K): tandem 4 500; student and A licence 3 000; B 2 500; C and D 2 000.
USPA_MINIMUM_OPENING = {"tandem": 4500.0, "student / A": 3000.0, "B": 2500.0, "C / D": 2000.0}

#: The largest planet radius [m]: above the Sun's (6.96e8 m), so every planet and moon fits.
MAX_PLANET_RADIUS = 1e9


@dataclass(frozen=True)
class JumpSpec(JumpFields):
    """A jump as named parameters, in SI units (see :data:`FIELDS` for each one's meaning).

    A number may also be given as text with its unit, as in a scenario file:
    ``JumpSpec(exit_altitude="13500 ft", mass="190 lb")`` holds 4114.8 m and 86.18 kg.
    :meth:`from_file` reads a scenario file.
    """

    def __post_init__(self) -> None:
        for spec_field in fields(self):
            meta = spec_field.metadata
            value = getattr(self, spec_field.name)
            if meta["dimension"] is not None and isinstance(value, str):
                # A value as a user writes it: "13500 ft", "190 lb"; a bare "4114.8" is SI.
                from ..io.units import parse_quantity

                value = parse_quantity(spec_field.name, value, meta["dimension"])
                object.__setattr__(self, spec_field.name, value)
            if "choices" in meta and value not in meta["choices"]:
                raise ParameterError(
                    f"{spec_field.name} = {value!r} is not one of: {', '.join(meta['choices'])}"
                )
            if meta["dimension"] is not None and value is not None:
                if isinstance(value, bool) or not isinstance(value, int | float):
                    raise ParameterError(f"{spec_field.name} = {value!r} is not a number")
                if not math.isfinite(value):
                    raise ParameterError(f"{spec_field.name} = {value!r} is not a finite number")
        if not 0.0 <= self.vertical_exit_speed <= MAX_VERTICAL_EXIT_SPEED:
            raise ParameterError(
                f"vertical_exit_speed = {self.vertical_exit_speed:g} m/s is outside the valid range "
                f"[0, {MAX_VERTICAL_EXIT_SPEED:g}] m/s: it is the vertical speed at exit (0 from a level "
                "jump plane or a balloon), not the aircraft's airspeed"
            )
        if self.malfunction_drag_fraction is not None:
            check_range(
                "malfunction_drag_fraction", self.malfunction_drag_fraction, 0.0, 1.0, "", low_open=True
            )
        # Two ways of giving one property (a terminal speed and a drag area) would leave one unused.
        check_alternatives(
            {
                name: f"{name} = {getattr(self, name)!r}"
                for name in REPLACED
                if getattr(self, name) != FIELDS[name].default
            }
        )

    @classmethod
    def from_file(cls, path: str | Path, **overrides: Any) -> JumpSpec:
        """The jump a scenario file describes, with ``overrides`` (SI, or text with units) over it.

        The file's ``[sweep]`` and ``[montecarlo]`` tables are not part of a jump: read them with
        :func:`skydyn.io.scenario_file.load_scenario`.
        """
        from ..io.scenario_file import load_scenario

        document = load_scenario(path)
        return document.spec(**{name: _read(name, value) for name, value in overrides.items()})

    # -- derived -------------------------------------------------------------------------------

    def _msl(self, altitude: float) -> float:
        return altitude + self.ground_altitude if self.altitude_reference == "agl" else altitude

    def jumper(self) -> Jumper:
        """The jumper: from terminal speed, drag area, or drag coefficient and area."""
        if self.terminal_speed is not None:
            base = Jumper.from_terminal_speed(self.mass, self.terminal_speed)
        elif self.drag_area is not None:
            base = Jumper.from_drag_area(self.mass, self.drag_area)
        else:
            base = Jumper(self.mass, self.cd, self.area)
        base = flying_jumper(self, base)
        if self.mach_drag == "human":
            # The human table's shape, scaled so that its subsonic C_D is the jumper's.
            cd = float(base.drag_coefficient)  # type: ignore[arg-type]
            table = HUMAN_FREEFALL.scaled(cd / HUMAN_FREEFALL.subsonic)
            return dataclasses.replace(base, drag_coefficient=table)
        return base

    def main_canopy_area(self) -> float:
        """The main canopy's area [m^2] (from the wing loading when one is given)."""
        if self.wing_loading is not None:
            if not 0.0 < self.wing_loading <= 100.0:
                raise ParameterError(
                    f"wing_loading = {self.wing_loading:g} kg/m^2 is outside the valid range (0, 100] kg/m^2"
                )
            return self.mass / self.wing_loading
        return self.canopy_area

    def _inflation(self) -> InflationLaw:
        if self.inflation == "filling":
            area, fraction = self.main_canopy_area(), self.reefed_fraction
            return filling_law(self.canopy_type, area, self.fill_factor, fraction, self.disreef_time)
        if self.inflation == "instant":
            return InstantInflation()
        if self.inflation == "logistic":
            return LogisticInflation(self.logistic_midpoint, self.logistic_rate)
        return ExponentialInflation(self.tau)

    def _drogue_trigger(self) -> Trigger:
        if self.drogue_deploy_altitude is not None:
            return AltitudeTrigger(self._msl(self.drogue_deploy_altitude))
        if self.drogue_deploy_speed is not None:
            return SpeedTrigger(self.drogue_deploy_speed)
        return TimeTrigger(3.0 if self.drogue_deploy_time is None else self.drogue_deploy_time)

    def main_drag_coefficient(self) -> float:
        """The main's drag coefficient as it flies: ``canopy_cd``, less its malfunction's share.

        A malfunctioned main keeps its area (its wing loading is the canopy's) and flies with
        ``malfunction_drag_fraction`` of its drag area, by default the malfunction's own
        (:data:`~skydyn.spec.fields.MALFUNCTION_DRAG_FRACTION`); a total malfunction by default
        drags only its pilot chute and bag, :data:`~skydyn.spec.fields.TOTAL_MALFUNCTION_DRAG_AREA`.
        """
        if self.main_malfunction == "none":
            return self.canopy_cd
        fraction = self.malfunction_drag_fraction
        if fraction is None:
            fraction = MALFUNCTION_DRAG_FRACTION[self.main_malfunction]
        if fraction is None:  # a total malfunction: the pilot chute and the bag
            return TOTAL_MALFUNCTION_DRAG_AREA / self.main_canopy_area()
        return self.canopy_cd * fraction

    def cuts_away(self) -> bool:
        """Whether the jumper cuts the main away and deploys the reserve at ``cutaway_altitude``."""
        return (
            self.canopy
            and self.main_malfunction != "none"
            and self.cutaway_altitude is not None
            and self.reserve_area is not None
        )

    def malfunction_text(self, system: str = "si") -> str | None:
        """The main's malfunction in words, in ``system`` units; None without one."""
        if not self.canopy or self.main_malfunction == "none":
            return None
        from ..io.units import format_quantity

        area = self.main_canopy_area()
        full, flown = self.canopy_cd * area, self.main_drag_coefficient() * area
        text = (
            f"main malfunction: {self.main_malfunction}, drag area "
            f"{format_quantity(flown, 'area', system)} of {format_quantity(full, 'area', system)} "
            f"({flown / full:.1%})"
        )
        if self.cuts_away():
            return text + "; cut away for the reserve"
        return text + ("; no cutaway" if self.reserve_area is not None else "; no reserve")

    def malfunction_notes(self) -> list[str]:
        """Doubtful but legal malfunction choices, one line each: a malfunction with no reserve."""
        if self.canopy and self.main_malfunction != "none" and self.reserve_area is None:
            return [
                f"main_malfunction = {self.main_malfunction!r} without a reserve (reserve_area): "
                "the jumper lands under the malfunctioned main"
            ]
        return []

    def canopies(self) -> tuple[Canopy, ...]:
        """The canopies carried: drogue, main and reserve as given."""
        canopies = []
        if self.drogue_area is not None:
            canopies.append(
                Canopy(
                    area=self.drogue_area,
                    drag_coefficient=self.drogue_cd,
                    name="drogue",
                    trigger=self._drogue_trigger(),
                    line_stretch_time=self.drogue_line_stretch,
                    inflation=filling_law("hemispherical", self.drogue_area, self.fill_factor)
                    if self.drogue_inflation == "filling"
                    else ExponentialInflation(self.drogue_tau),
                )
            )
        if self.canopy:
            releases = "drogue" if self.drogue_area is not None and self.release_drogue else None
            options = {"deploy_altitude": self._msl(self.deploy_altitude), "inflation": self._inflation()}
            main = main_canopy(
                self, line_stretch_time=self.line_stretch, max_deploy_speed=self.canopy_max_speed, **options
            )
            canopies.append(dataclasses.replace(main, name="main", releases=releases))
        if self.reserve_area is not None:
            reserve: Trigger = AadTrigger(self.aad_altitude + self.ground_altitude, self.aad_speed)
            if self.cuts_away():
                # By hand at the cutaway altitude: the cutaway handle releases the main first.
                reserve = AltitudeTrigger(self._msl(self.cutaway_altitude))  # type: ignore[arg-type]
            canopies.append(
                Canopy(
                    area=self.reserve_area,
                    drag_coefficient=self.reserve_cd,
                    name="reserve",
                    trigger=reserve,
                    line_stretch_time=self.reserve_line_stretch,
                    inflation=filling_law("ram-air-reserve", self.reserve_area, self.fill_factor)
                    if self.reserve_inflation == "filling"
                    else ExponentialInflation(),
                    releases="main" if self.cuts_away() else None,
                )
            )
        return tuple(canopies)

    def air(self) -> Any:
        """The atmosphere model."""
        if self.atmosphere == "table":
            if not self.atmosphere_table:
                raise ParameterError("atmosphere = 'table' needs atmosphere_table, the path of a profile CSV")
            path = Path(self.atmosphere_table)
            try:
                stamp = path.stat()
            except OSError as error:
                raise ParameterError(f"atmosphere_table = {str(path)!r} cannot be read: {error}") from None
            return _profile(str(path.resolve()), stamp.st_mtime_ns, stamp.st_size)
        if self.atmosphere == "constant":
            return ConstantDensity(self.constant_density)
        offset = forecast_temperature_offset(self)
        offset = self.temperature_offset if offset is None else offset
        return get_atmosphere(self.atmosphere, temperature_offset=offset)

    def check_heights(self, given: Collection[str] = ()) -> None:
        """Raise if the exit is not above the ground, or an opening altitude not between the two.

        The message blames an input the user gave (``given``: the names of the fields given):
        an exit below the default opening altitude blames the exit when only the exit was given.
        Altitudes are stated in the reference they are given in (above ground for ``agl``).
        """
        air = self.air()
        agl = self.altitude_reference == "agl"
        ref = " above ground" if agl else ""
        ground = 0.0 if agl else self.ground_altitude
        exit_msl = self._msl(self.exit_altitude)
        if not air.min_altitude <= exit_msl <= air.max_altitude:
            return  # the scenario's own check names the exit altitude's range
        top = air.max_altitude - (self.ground_altitude if agl else 0.0)
        if exit_msl <= self.ground_altitude:
            raise ParameterError(
                f"exit_altitude = {self.exit_altitude:g} m{ref} is outside the valid range "
                f"({ground:g}, {top:g}] m{ref}: the exit must be above the ground "
                f"(ground_altitude = {self.ground_altitude:g} m)"
            )
        for name in ("deploy_altitude", "drogue_deploy_altitude"):
            value = getattr(self, name)
            if value is None or (name == "deploy_altitude" and not self.canopy):
                continue
            if name == "drogue_deploy_altitude" and self.drogue_area is None:
                continue
            if self._msl(value) > exit_msl:
                if "exit_altitude" in given and name not in given:
                    raise ParameterError(
                        f"exit_altitude = {self.exit_altitude:g} m{ref} is below the opening altitude "
                        f"{name} = {value:g} m{ref} (not given: a default or preset value); give an "
                        f"exit above it, or a {name} below the exit"
                    )
                raise ParameterError(
                    f"{name} = {value:g} m{ref} is outside the valid range ({ground:g}, "
                    f"{self.exit_altitude:g}] m{ref}: above the exit altitude "
                    f"(exit_altitude = {self.exit_altitude:g} m{ref})"
                )
            if self._msl(value) <= self.ground_altitude:
                raise ParameterError(
                    f"{name} = {value:g} m{ref} is outside the valid range ({ground:g}, "
                    f"{self.exit_altitude:g}] m{ref}: at or below the ground "
                    f"(ground_altitude = {self.ground_altitude:g} m)"
                )
        if self.cutaway_altitude is not None and self.canopy:
            self._check_cutaway(ref, ground)
        check_freefall_plan(self, exit_msl)

    def _check_cutaway(self, ref: str, ground: float) -> None:
        """Raise if the cutaway is not below the main's deployment and above the ground."""
        value = self.cutaway_altitude
        assert value is not None
        valid = f"the valid range ({ground:g}, {self.deploy_altitude:g}) m{ref}"
        if self._msl(value) >= self._msl(self.deploy_altitude):
            raise ParameterError(
                f"cutaway_altitude = {value:g} m{ref} is outside {valid}: at or above the main's "
                f"deployment (deploy_altitude = {self.deploy_altitude:g} m{ref}); the main must "
                "deploy and fail before it is cut away"
            )
        if self._msl(value) <= self.ground_altitude:
            raise ParameterError(
                f"cutaway_altitude = {value:g} m{ref} is outside {valid}: at or below the ground "
                f"(ground_altitude = {self.ground_altitude:g} m)"
            )

    def to_scenario(self) -> Scenario:
        """The scenario, in SI and above sea level."""
        self.check_heights()
        return Scenario(
            jumper=self.jumper(),
            canopies=self.canopies(),
            exit_altitude=self._msl(self.exit_altitude),
            atmosphere=self.air(),
            gravity=self.gravity_model(),
            ground_altitude=self.ground_altitude,
            exit_speed=self.vertical_exit_speed,
            **horizontal(self),
        )

    def gravity_model(self) -> Any:
        """The gravity model; inverse-square with this jump's surface gravity and planet radius."""
        if isinstance(self.gravity, str) and self.gravity.strip().lower() == "inverse-square":
            g0 = STANDARD_GRAVITY if self.gravity_surface is None else self.gravity_surface
            radius = MEAN_EARTH_RADIUS if self.planet_radius is None else self.planet_radius
            check_range("gravity_surface", g0, 0.0, 100.0, "m/s^2", low_open=True)
            check_range("planet_radius", radius, 0.0, MAX_PLANET_RADIUS, "m", low_open=True)
            return InverseSquareGravity(g0, radius)
        return get_gravity(self.gravity, latitude=self.latitude)

    def simulate(self) -> JumpResult:
        """Simulate this jump with its own method, step and time limit."""
        return simulate(self.to_scenario(), method=self.method, dt=self.dt, t_max=self.t_max)

    def warnings(self, result: JumpResult | None = None, system: str = "si") -> list[str]:
        """Doubtful but legal choices and results, one line each (see :mod:`skydyn.outcomes`).

        Without ``result``: openings below the USPA minimums, an absurd wing loading. With it,
        also: a landing without an open canopy or faster than a survivable canopy landing, a hard
        opening, a canopy opened faster than its rated speed. In ``system`` units.
        """
        from ..outcomes import jump_notes, scenario_notes

        if result is None:
            return [note.message for note in scenario_notes(self.to_scenario(), system)]
        return [note.message for note in jump_notes(result, system, scenario=True)]

    def replace(self, **changes: Any) -> JumpSpec:
        """A copy with some fields changed; a change replaces the alternatives of what it changes.

        ``spec.replace(drag_area=0.3)`` on a jumper given by terminal speed simulates a drag area
        of 0.3 m^2 (the terminal speed is cleared): see :data:`ALTERNATIVES`. Two alternatives in
        one call are an error.
        """
        check_alternatives({name: f"{name} = {value!r}" for name, value in changes.items()})
        cleared = {
            other: FIELDS[other].default
            for name in changes
            for other in REPLACED.get(name, ())
            if other not in changes
        }
        return dataclasses.replace(self, **{**cleared, **changes})


def _read(name: str, value: Any) -> Any:
    """An override: text with a unit read in SI (other values as they are)."""
    if name in FIELDS and FIELDS[name].dimension is not None and isinstance(value, str):
        from ..io.units import parse_quantity

        return parse_quantity(name, value, FIELDS[name].dimension)  # type: ignore[arg-type]
    return value


@functools.lru_cache(maxsize=16)
def _profile(path: str, modified: int, size: int) -> TabulatedAtmosphere:
    """A profile CSV read once per version of the file (sweeps and Monte Carlo build many scenarios)."""
    from ..io.soundings import read_sounding

    return read_sounding(path)
