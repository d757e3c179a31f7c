"""The groups on a load: their kinds (belly, freefly, tracking, wingsuit, tandem, student), each
with its jumper, canopy and opening height, and the load as groups in exit order.

>>> load = parse_load("belly:4,freefly:2,wingsuit:1,tandem:2")
>>> [(g.kind.name, g.count) for g in load]
[('belly', 4), ('freefly', 2), ('wingsuit', 1), ('tandem', 2)]
>>> round(GROUP_KINDS["belly"].jumper.terminal_speed() / MPH, 6)
120.0
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

from ...checks import ParameterError, check_range
from ...constants import FOOT
from ...models.bodies import Canopy, Jumper
from ...models.polar import SPORT_RAM_AIR, GlidePolar
from ...models.triggers import TimeTrigger

__all__ = ["AURA_5", "GROUP_KINDS", "MPH", "POUND", "Group", "GroupKind", "parse_load"]

#: The mile per hour [m/s] and the pound [kg], exact (1959 international yard and pound).
MPH = 0.44704
POUND = 0.45359237

#: The Aura 5 wingsuit's polar (hartmandrector/polar, MIT, ``polar-data.ts``; FLIGHT-REFERENCE.md
#: §2): S 2 m^2, m 77.5 kg, C_D = 0.1014 + 0.4021 (C_L - 0.0790)^2 over C_L 0.0007-0.9501.
AURA_5 = GlidePolar(drag_min=0.1014, k=0.4021, lift_at_drag_min=0.0790, lift_range=(0.0007, 0.9501))

#: A sport main's trim lift coefficient, and the pilot's and lines' drag areas [m^2]: the values
#: :data:`skydyn.models.polar.SPORT_RAM_AIR` is calibrated with (the JumpSpec defaults).
_TRIM_LIFT = 0.93
_PILOT_DRAG_AREA = 0.4
_LINE_DRAG_AREA = 0.5
#: A tandem pair under canopy shows about twice one pilot's drag area [m^2] (an estimate).
_TANDEM_PILOT_DRAG_AREA = 0.8
_EXIT_WEIGHT = 190 * POUND
_SIM = "USPA Skydiver's Information Manual 6-3"
#: A flying group's pattern lies to the left of the run (as a left-hand pattern does, the one flown
#: from a left-door aircraft; Gerdes & Weiss, "Wingsuit Progression Part Three", Parachutist,
#: August 2018, who have wingsuits angle away from the run at exit and fly lanes beside it).
_OUT_LEG = -90.0


@dataclass(frozen=True)
class GroupKind:
    """A kind of group on a load: how its jumpers fall and fly, and where they open.

    Parameters
    ----------
    name : str
        The kind's name, as typed (``"belly"``).
    description : str
        The kind in words.
    source : str
        Where its numbers come from.
    jumper : Jumper
        One jumper (a tandem pair as one body) in freefall.
    canopy_area : float
        The ram-air main's area [m^2], on the sport polar :data:`SPORT_RAM_AIR`.
    opening_height : float
        Height above the ground at which the main deploys [m].
    pilot_drag_area : float
        The drag area under the main of the pilot (the pair for a tandem) [m^2].
    drogue_area : float
        A drogue's area [m^2] (C_D 0.8, thrown 3 s after exit, released by the main); 0: none.
    heading_offset : float
        A flying jumper's freefall heading from exit, clockwise from the jump run [deg]; ignored
        without lift.
    pattern : bool
        Whether a flying jumper flies a pattern beside the run (:mod:`.flights`): out on
        ``heading_offset``, along the run, then back in toward it; the along leg's direction and
        length are solved for the jump's wind so that the group opens abeam its exit point.
    """

    name: str
    description: str
    source: str
    jumper: Jumper
    canopy_area: float
    opening_height: float
    pilot_drag_area: float = _PILOT_DRAG_AREA
    drogue_area: float = 0.0
    heading_offset: float = 90.0
    pattern: bool = False

    def __post_init__(self) -> None:
        check_range("canopy_area", self.canopy_area, 0.0, 100.0, "m^2", low_open=True)
        check_range("opening_height", self.opening_height, 0.0, 10_000.0, "m", low_open=True)
        check_range("drogue_area", self.drogue_area, 0.0, 20.0, "m^2")
        check_range("heading_offset", self.heading_offset, -360.0, 360.0, "deg")

    @property
    def flies(self) -> bool:
        """Whether the jumper has lift in freefall (a wingsuit, a tracking suit)."""
        return self.jumper.lift_coefficient > 0.0

    def canopies(self, ground_altitude: float) -> tuple[Canopy, ...]:
        """The canopies: a drogue (for a tandem) and the ram-air main, deploying at the opening height
        above ``ground_altitude`` [m MSL]."""
        main = Canopy.ram_air(
            self.canopy_area,
            SPORT_RAM_AIR,
            _TRIM_LIFT,
            pilot_drag_area=self.pilot_drag_area,
            line_drag_area=_LINE_DRAG_AREA,
            deploy_altitude=ground_altitude + self.opening_height,
            name="main",
            releases="drogue" if self.drogue_area > 0.0 else None,
        )
        if self.drogue_area == 0.0:
            return (main,)
        drogue = Canopy(area=self.drogue_area, drag_coefficient=0.8, name="drogue", trigger=TimeTrigger(3.0))
        return drogue, main


def _kinds() -> dict[str, GroupKind]:
    belly = Jumper.from_terminal_speed(_EXIT_WEIGHT, 120 * MPH)
    return {
        kind.name: kind
        for kind in (
            GroupKind(
                "belly",
                "belly-to-earth, 190 lb, 120 mph; a 170 ft^2 main opened at 3 000 ft",
                f"{_SIM} (120 mph belly-to-earth); 3 000 ft: a common opening above the USPA B-licence "
                "minimum of 2 500 ft; 170 ft^2: the size SPORT_RAM_AIR is calibrated at",
                belly,
                170 * FOOT**2,
                3000 * FOOT,
            ),
            GroupKind(
                "freefly",
                "freefly (head-down, sit), 190 lb, 160 mph; a 150 ft^2 main opened at 3 000 ft",
                f"{_SIM} (160 mph head-down; freefly fall rates run 150-180 mph); 150 ft^2: a common "
                "freeflyer's main (an estimate)",
                Jumper.from_terminal_speed(_EXIT_WEIGHT, 160 * MPH),
                150 * FOOT**2,
                3000 * FOOT,
            ),
            GroupKind(
                "tracking",
                "tracking, 190 lb: 0.7 m^2, C_D 0.55, C_L 0.5, a pattern left of the run; a 170 "
                "ft^2 main opened at 3 500 ft",
                "estimates within the tracking speeds jumpers report (80-100 mph down, about a 1:1 "
                "glide), bounded by the flat 'Slick Sin' skydiver of hartmandrector/polar (C_D S 0.75 "
                "m^2, FLIGHT-REFERENCE.md §2); tracking groups fly a pattern beside the run, as wingsuits do",
                Jumper(_EXIT_WEIGHT, 0.55, 0.7, lift_coefficient=0.5),
                170 * FOOT**2,
                3500 * FOOT,
                heading_offset=_OUT_LEG,
                pattern=True,
            ),
            GroupKind(
                "wingsuit",
                "a wingsuit on the Aura 5 polar, 77.5 kg, 2 m^2 at C_L 0.45, a pattern left of the run "
                "(out, along it, back in); a 170 ft^2 main opened at 4 000 ft",
                "hartmandrector/polar (MIT) polar-data.ts, Aura 5 (FLIGHT-REFERENCE.md §2); wingsuits "
                "fly a pattern beside the run (Gerdes & Weiss, Parachutist, August 2018) and open higher "
                "than other solo jumpers (4 000 ft, an estimate)",
                Jumper.flying(77.5, 2.0, AURA_5, 0.45),
                170 * FOOT**2,
                4000 * FOOT,
                heading_offset=_OUT_LEG,
                pattern=True,
            ),
            GroupKind(
                "tandem",
                "a tandem pair, 210 kg, 160 mph without its 1 m^2 drogue (thrown at 3 s); a 365 ft^2 "
                "main opened at 5 500 ft",
                "USPA Basic Safety Requirements (4 500 ft tandem minimum; tandems open at 5 000-6 000 "
                "ft); 210 kg, 160 mph and the drogue (C_D 0.8 on 1 m^2) as skydyn's tandem preset; "
                "365 ft^2: a common tandem main",
                Jumper.from_terminal_speed(210.0, 160 * MPH),
                365 * FOOT**2,
                5500 * FOOT,
                pilot_drag_area=_TANDEM_PILOT_DRAG_AREA,
                drogue_area=1.0,
            ),
            GroupKind(
                "student",
                "a student, belly-to-earth, 190 lb, 120 mph; a 260 ft^2 main opened at 5 500 ft",
                f"{_SIM} (120 mph); students open at 5 500 ft (AFF levels; above the 3 000 ft student "
                "minimum of the USPA Basic Safety Requirements); 260 ft^2: skydyn's student-260 main",
                belly,
                260 * FOOT**2,
                5500 * FOOT,
            ),
        )
    }


#: The group kinds, by name.
GROUP_KINDS: MappingProxyType[str, GroupKind] = MappingProxyType(_kinds())


@dataclass(frozen=True)
class Group:
    """A group on the load: its kind and how many jumpers exit together (1: a solo jumper)."""

    kind: GroupKind
    count: int = 1

    def __post_init__(self) -> None:
        if isinstance(self.count, bool) or not isinstance(self.count, int) or not 1 <= self.count <= 100:
            raise ParameterError(
                f"group count = {self.count!r} is outside the valid range [1, 100] jumpers (a whole number)"
            )

    @property
    def solo(self) -> bool:
        """Whether the group is one jumper (a tandem pair counts as one)."""
        return self.count == 1

    @property
    def label(self) -> str:
        """The group as typed, ``belly:4``."""
        return f"{self.kind.name}:{self.count}"


def group_kind(name: str) -> GroupKind:
    """The group kind ``name``, or a one-line error naming the kinds."""
    try:
        return GROUP_KINDS[name.strip().lower()]
    except KeyError:
        raise ParameterError(
            f"group kind = {name!r} is not known; choose one of: {', '.join(GROUP_KINDS)}"
        ) from None


def parse_load(text: str) -> tuple[Group, ...]:
    """The load from ``KIND:COUNT,...`` in exit order (``belly:4,tandem:2``; a bare kind is a solo)."""
    groups = []
    for item in text.split(","):
        if not item.strip():
            raise ParameterError(
                f"groups = {text!r} has an empty entry; give KIND:COUNT,... e.g. belly:4,tandem:1"
            )
        name, _, count = item.partition(":")
        try:
            number = int(count) if count.strip() else 1
        except ValueError:
            raise ParameterError(
                f"group {item.strip()!r}: count {count.strip()!r} is not a whole number of jumpers"
            ) from None
        groups.append(Group(group_kind(name), number))
    if len(groups) > 50:
        raise ParameterError(f"groups = {len(groups)} groups is outside the valid range [1, 50]")
    return tuple(groups)
