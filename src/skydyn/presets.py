"""Named jumpers, canopies and whole jumps, with their values and where the values come from.

A preset is a partial :class:`~skydyn.spec.JumpSpec`: a mapping of field names
to SI values. Jumper and canopy presets set only their own fields; a jump
preset may set any. Explicit values given after a preset override it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from .checks import ParameterError

__all__ = ["CANOPIES", "JUMPERS", "JUMPS", "Preset", "get_preset"]

MPH = 0.44704  # m/s, exact (1959 international yard)
POUND = 0.45359237  # kg, exact (1959 international pound)
FOOT = 0.3048  # m, exact
PAPER = "Kosaido, Saptaji & Wibowo (2026), Table 1"
RAM_AIR = (
    "slider-reefed opening after Potvin, Peek & Brocato (2001), stage constants estimates "
    "(skydyn.models.filling_types.SLIDER); a gliding wing on skydyn's sport polar "
    "(skydyn.models.polar.SPORT_RAM_AIR, calibrated to the Skydiving Handbook's 20 mph forward, "
    "7 mph down, 3:1)"
)
#: A ram-air main's preset fields: a gliding wing with a slider-reefed filling-time opening.
_GLIDING = {"canopy_kind": "ram-air", "inflation": "filling", "canopy_type": "ram-air"}


@dataclass(frozen=True)
class Preset:
    """A named set of parameter values, its description and its source."""

    name: str
    description: str
    values: MappingProxyType[str, Any]
    source: str


def _preset(name: str, description: str, source: str, **values: Any) -> Preset:
    return Preset(name, description, MappingProxyType(values), source)


#: Jumpers. The skydivers' fall rates are quoted near sea level; ``terminal_speed`` derives the
#: drag area from them (``Jumper.from_terminal_speed``).
JUMPERS = MappingProxyType(
    {
        p.name: p
        for p in (
            _preset(
                "paper", "the paper's jumper: 80 kg, Cd 1.0 on 0.7 m^2", PAPER, mass=80.0, cd=1.0, area=0.7
            ),
            _preset(
                "belly",
                "belly-to-earth, 190 lb exit weight, 120 mph terminal speed",
                "USPA Skydiver's Information Manual 6-3 (120 mph belly-to-earth); 190 lb is a typical "
                "exit weight (body plus 20-30 lb of gear, manufacturers' guides)",
                mass=190 * POUND,
                terminal_speed=120 * MPH,
            ),
            _preset(
                "head-down",
                "head-down (or standing), 190 lb exit weight, 160 mph terminal speed",
                "USPA Skydiver's Information Manual 6-3 (160 mph head-down)",
                mass=190 * POUND,
                terminal_speed=160 * MPH,
            ),
            _preset(
                "tracking",
                "a tracking jumper, 190 lb: 0.7 m^2, C_D 0.55, C_L 0.5 (a 0.9 glide: 85 mph down, 77 mph "
                "forward at sea level)",
                "estimates within the tracking speeds jumpers report (80-100 mph down, about a 1:1 "
                "glide); the flat drag of the 'Slick Sin' skydiver of hartmandrector/polar (C_D S "
                "0.75 m^2) bounds it (FLIGHT-REFERENCE.md section 2)",
                mass=190 * POUND,
                cd=0.55,
                area=0.7,
                jumper_lift_coefficient=0.5,
            ),
            _preset(
                "wingsuit",
                "a wingsuit (Aura 5 polar), 77.5 kg, 2 m^2 at C_L 0.45: a 2.9 glide, 27 mph down, "
                "76 mph forward at sea level",
                "hartmandrector/polar (MIT) polar-data.ts, Aura 5: S 2 m^2, m 77.5 kg, C_D = 0.1014 + "
                "0.4021 (C_L - 0.0790)^2 (FLIGHT-REFERENCE.md section 2)",
                mass=77.5,
                cd=0.1014 + 0.4021 * (0.45 - 0.0790) ** 2,
                area=2.0,
                jumper_lift_coefficient=0.45,
            ),
        )
    }
)

#: Canopies. The T-10's drag coefficient is chosen to give its published descent rate.
CANOPIES = MappingProxyType(
    {
        p.name: p
        for p in (
            _preset(
                "paper-15",
                "15 m^2, Cd 1.5 (the paper's Opale Rescue)",
                PAPER,
                canopy_area=15.0,
                canopy_cd=1.5,
            ),
            _preset(
                "paper-25",
                "25 m^2, Cd 1.5 (the paper's Ultra Cross 100)",
                PAPER,
                canopy_area=25.0,
                canopy_cd=1.5,
            ),
            _preset(
                "paper-33",
                "33 m^2, Cd 1.5 (the paper's Sky Country SQ-33)",
                PAPER,
                canopy_area=33.0,
                canopy_cd=1.5,
            ),
            *(
                _preset(
                    f"{kind}-{size}",
                    f"{size} ft^2 {kind} ram-air main: a gliding wing, slider-reefed filling-time opening",
                    f"{RAM_AIR}; {size} ft^2: {why}",
                    canopy_area=size * FOOT**2,
                    **_GLIDING,
                )
                for kind, size, why in (
                    ("sport", 120, "a small sport main (1.6 lb/ft^2 at 190 lb)"),
                    ("sport", 150, "a sport main (1.3 lb/ft^2 at 190 lb)"),
                    ("sport", 170, "a sport main (1.1 lb/ft^2 at 190 lb)"),
                    ("sport", 190, "the fun jump's main (1.0 lb/ft^2 at 190 lb)"),
                    ("sport", 230, "a large sport main (0.8 lb/ft^2 at 190 lb)"),
                    ("student", 260, "a student main, large for a light wing loading"),
                    ("student", 290, "a large student main"),
                )
            ),
            _preset(
                "drag-190",
                "the fun jump's 190 ft^2 main as the paper models canopies: pure drag, Cd 1.5",
                "Kosaido et al. (2026): a canopy of pure drag; Cd 1.5 as the paper's",
                canopy_area=190 * FOOT**2,
                canopy_cd=1.5,
            ),
            _preset(
                "t10",
                "T-10 military round canopy, 35 ft nominal diameter (89.4 m^2), Cd 0.50, extended skirt",
                "US Army T-10 data: 35 ft nominal diameter, 22-24 ft/s descent, up to 360 lb; Cd 0.50 on the "
                "nominal area gives 23 ft/s (7.0 m/s) for a 300 lb (136 kg) load at sea level; a 10 % "
                "extended skirt: fill constant 12 and growth exponent 2 (skydyn.models.filling_types)",
                canopy_area=math.pi / 4 * (35 * FOOT) ** 2,
                canopy_cd=0.50,
                line_stretch=1.0,
                inflation="filling",
                canopy_type="extended-skirt",
            ),
        )
    }
)

#: Whole jumps.
JUMPS = MappingProxyType(
    {
        p.name: p
        for p in (
            *(
                _preset(
                    f"paper-{exit_altitude // 1000}k-{area}",
                    f"the paper's case: exit {exit_altitude} m, {area} m^2 canopy, NASA Glenn air, g = 9.81",
                    PAPER,
                    **JUMPERS["paper"].values,
                    canopy_area=float(area),
                    canopy_cd=1.5,
                    exit_altitude=float(exit_altitude),
                    deploy_altitude=500.0,
                    line_stretch=0.5,
                    tau=0.8,
                    atmosphere="nasa-glenn",
                    gravity="9.81",
                    dt=0.05,
                    t_max=3000.0,
                )
                for exit_altitude in (5000, 20000)
                for area in (15, 25, 33)
            ),
            _preset(
                "fun-jump",
                "belly-to-earth jumper, exit 13 500 ft, opening at 3 000 ft above ground",
                "USPA SIM 6-3 (fall rate); 3 000 ft is the USPA minimum opening for students and A licences",
                **JUMPERS["belly"].values,
                exit_altitude=13500 * FOOT,
                deploy_altitude=3000 * FOOT,
                canopy_area=190 * FOOT**2,
                canopy_cd=1.5,
                atmosphere="us1976",
                gravity="9.80665",
            ),
            _preset(
                "sport-jump",
                "the fun jump on a 190 ft^2 ram-air main and a 176 ft^2 reserve, both with filling-time "
                "openings, the reserve fired by an AAD",
                f"as fun-jump; {RAM_AIR}; 176 ft^2: a common reserve size; reserve stages: estimates "
                "(skydyn.models.filling_types.RESERVE_SLIDER)",
                **JUMPERS["belly"].values,
                exit_altitude=13500 * FOOT,
                deploy_altitude=3000 * FOOT,
                canopy_area=190 * FOOT**2,
                **_GLIDING,
                reserve_area=176 * FOOT**2,
                reserve_inflation="filling",
                atmosphere="us1976",
                gravity="9.80665",
            ),
            _preset(
                "tandem",
                "a tandem pair: 210 kg, a 1.0 m^2 drogue at 3 s, a 365 ft^2 main opened at 4 500 ft, "
                "all filling-time openings",
                "USPA Basic Safety Requirements (4 500 ft tandem minimum opening); the pair's 160 mph "
                "without the drogue and 210 kg are estimates; the drogue (C_D 0.8 on 1.0 m^2, a "
                "hemispherical canopy: skydyn.models.filling_types) brings it to about 110 mph; "
                f"{RAM_AIR}",
                mass=210.0,
                terminal_speed=160 * MPH,
                exit_altitude=13500 * FOOT,
                deploy_altitude=4500 * FOOT,
                canopy_area=365 * FOOT**2,
                **_GLIDING,
                drogue_area=1.0,
                drogue_cd=0.8,
                drogue_deploy_time=3.0,
                drogue_inflation="filling",
                atmosphere="us1976",
                gravity="9.80665",
            ),
        )
    }
)

_GROUPS = {"jumper": JUMPERS, "canopy": CANOPIES, "jump": JUMPS}


def get_preset(group: str, name: str) -> Preset:
    """The preset ``name`` of ``group`` (``"jumper"``, ``"canopy"`` or ``"jump"``)."""
    presets = _GROUPS[group]
    try:
        return presets[name]
    except KeyError:
        raise ParameterError(
            f"{group} preset = {name!r} is not known; choose one of: {', '.join(presets)}"
        ) from None
