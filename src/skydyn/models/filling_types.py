"""Canopy types: fill constant, drag-area growth exponent and opening-force coefficient.

Sources (as the reference notes cite them; each value says which it is):

* Fill constant ``n`` (t_f = n D0 / v): Knacke, *Parachute Recovery Systems Design Manual* (1992),
  Table 5-6, 4-14 across unreefed types, ribless guide surface 4-6 up to ribbon and ringslot 14,
  fitted at 150-500 ft/s; field-test fits (DTIC ADA247666): extended skirt 12 D0/V.
* Growth exponent ``j`` (drag area grows as (t / t_f)^j), from the same field-test fits: flat
  circular 6, ribbon 1, ringslot 1, extended skirt 2.
* Opening-force coefficient C_x (infinite mass), Knacke Table 5-1: extended skirt or annular 1.4,
  hemispherical 1.6, flat circular 1.7, conical 1.8.

Values marked *estimate* are not in those tables: they are chosen here, with the reason stated.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

from ..checks import ParameterError

__all__ = ["CANOPY_TYPES", "RESERVE_SLIDER", "SLIDER", "CanopyType", "SliderStages", "canopy_type"]


@dataclass(frozen=True)
class SliderStages:
    """A slider-reefed ram-air opening's stages, as multiples of the nominal diameter D0.

    ``reefed_fraction`` [-] is the drag area of the slider-reefed canopy over the full one;
    ``hold_constant`` the slider's descent in D0 (it lasts hold_constant D0 / v);
    ``disreef_constant`` the last stage's filling distance in D0 (with the speed at disreef) and
    ``disreef_exponent`` its growth exponent.
    """

    reefed_fraction: float
    hold_constant: float
    disreef_constant: float
    disreef_exponent: float
    source: str


#: A sport main's slider-reefed opening: estimates. Potvin, Peek & Brocato (2001) describe the
#: phases (line stretch and snatch, the canopy spreading under the slider, the slider's descent,
#: full inflation) on 120-360 ft^2 mains; their fitted constants are not reproduced here. The
#: reefed fraction: a slider-reefed canopy, a bundle of fabric held at the slider, shows about 6 %
#: of its planform at a drag coefficient near 1, 0.04 of this model's full drag (C_D 1.5 on the
#: planform). The distances were chosen among a handful of sets so that a 190 ft^2 main opened
#: from 120 mph at 86 kg is full 4.4 s and 155 m after the pull: "a standard sport chute fully
#: opens 150 to 200 m after pulling" (a Performance Designs test jumper, as the reference notes
#: quote); the last stage, the slider's descent proper, fills over 25 D0 at the speed at disreef.
#: The choice also looked at the peak loads (3-5 g typical of sport openings), so those are not an
#: independent check of it.
SLIDER = SliderStages(
    reefed_fraction=0.04,
    hold_constant=8.0,
    disreef_constant=25.0,
    disreef_exponent=2.0,
    source="estimate: phases after Potvin, Peek & Brocato (2001); durations from 150-200 m openings",
)

#: A reserve's slider-reefed opening: estimates. Reserves are built to open fast: TSO-C23 asks for
#: 75 % of the drag area within (MPOS/150)^2 3.00 s (reference notes), so the slider's descent is
#: taken at half the main's and its last stage at about half.
RESERVE_SLIDER = SliderStages(
    reefed_fraction=0.04,
    hold_constant=4.0,
    disreef_constant=12.0,
    disreef_exponent=2.0,
    source="estimate: about half the main's slider stages, for TSO-C23's 3 s opening",
)


@dataclass(frozen=True)
class CanopyType:
    """A canopy type's filling constants and where they come from."""

    name: str
    fill_constant: float
    """n [-]: t_f = n D0 / v (for a ram-air type, its first stage: to the slider-reefed shape)."""
    exponent: float
    """j [-]: the drag area grows as (t / t_f)^j."""
    shock_coefficient: float
    """C_x [-]: the infinite-mass opening-force coefficient."""
    source: str
    slider: SliderStages | None = None


_KNACKE_N = "n: Knacke Table 5-6"
_FIT_J = "j: field-test fit (DTIC ADA247666)"
_KNACKE_CX = "C_x: Knacke Table 5-1"

#: Canopy types by name.
CANOPY_TYPES = MappingProxyType(
    {
        t.name: t
        for t in (
            CanopyType(
                "flat-circular", 8.0, 6.0, 1.7, f"n 8: estimate in Knacke's 4-14; {_FIT_J}; {_KNACKE_CX}"
            ),
            CanopyType("conical", 8.0, 2.0, 1.8, f"n 8, j 2: estimates; {_KNACKE_CX}"),
            CanopyType(
                "hemispherical",
                8.0,
                2.0,
                1.6,
                f"n 8, j 2: estimates (drogues, pilot chutes); {_KNACKE_CX}",
            ),
            CanopyType(
                "extended-skirt",
                12.0,
                2.0,
                1.4,
                f"n 12: field-test fit 12 D0/V (DTIC ADA247666), {_KNACKE_N} range; {_FIT_J}; {_KNACKE_CX}",
            ),
            CanopyType("ribbon", 14.0, 1.0, 1.05, f"{_KNACKE_N} (14); {_FIT_J}; C_x 1.05: estimate"),
            CanopyType("ringslot", 14.0, 1.0, 1.05, f"{_KNACKE_N} (14); {_FIT_J}; C_x 1.05: estimate"),
            CanopyType(
                "ribless-guide-surface",
                5.0,
                1.0,
                1.1,
                f"{_KNACKE_N} (4-6); j 1 and C_x 1.1: estimates",
            ),
            CanopyType(
                "ram-air",
                6.0,
                2.0,
                1.0,
                "first stage n 6, j 2 and C_x 1.0: estimates (the canopy out of the bag and spread "
                f"under the slider within about 0.6 s at 50 m/s); stages: {SLIDER.source}",
                SLIDER,
            ),
            CanopyType(
                "ram-air-reserve",
                5.0,
                2.0,
                1.0,
                f"first stage n 5, j 2 and C_x 1.0: estimates; stages: {RESERVE_SLIDER.source}",
                RESERVE_SLIDER,
            ),
        )
    }
)


def canopy_type(name: str) -> CanopyType:
    """The canopy type ``name`` of :data:`CANOPY_TYPES`."""
    try:
        return CANOPY_TYPES[name]
    except KeyError:
        raise ParameterError(
            f"canopy_type = {name!r} is not known; choose one of: {', '.join(CANOPY_TYPES)}"
        ) from None
