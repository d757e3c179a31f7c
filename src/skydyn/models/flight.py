"""The horizontal side of a jump: the aircraft a jumper leaves, and how a lifting body is flown.

Headings and directions are degrees true, clockwise from north. Positions are metres east and
north in a local frame over a flat Earth (:mod:`skydyn.core.flight`).

>>> Aircraft(airspeed=41.2, heading=270.0).velocity()[0]
-41.2
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from ..checks import ParameterError, check_range
from ..constants import FOOT, STANDARD_GRAVITY

__all__ = [
    "MAX_BANK",
    "MAX_FREEFALL_TURNS",
    "STEERING_MODES",
    "Aircraft",
    "Steering",
    "pattern_entry",
    "span_bank",
    "turn_rate_at_bank",
]

#: Ways of flying a canopy with lift (:class:`Steering`).
STEERING_MODES = ("heading", "into_wind", "target", "pattern")
#: The largest bank angle of turns [deg].
MAX_BANK = 70.0


@dataclass(frozen=True)
class Aircraft:
    """The jump aircraft at exit: its airspeed along the jump run.

    The jumper leaves with the aircraft's velocity over the ground: its airspeed along
    ``heading`` plus the wind at exit (FLIGHT-REFERENCE.md §1). That horizontal speed, decaying
    in the relative wind, is the forward throw.

    Parameters
    ----------
    airspeed : float
        True airspeed at exit [m/s], in [0, 150]. Default 0: a jumper who leaves at rest in the
        air (a balloon, a hovering helicopter), the paper's case. Jump planes exit at about
        36–46 m/s (70–90 kt).
    heading : float
        Jump-run heading [deg true], in [0, 360]. Default 0 (north).
    """

    airspeed: float = 0.0
    heading: float = 0.0

    def __post_init__(self) -> None:
        check_range("aircraft airspeed", self.airspeed, 0.0, 150.0, "m/s")
        check_range("jump-run heading", self.heading, 0.0, 360.0, "deg")

    def velocity(self) -> tuple[float, float]:
        """(east, north) [m/s] of the aircraft's velocity through the air."""
        heading = math.radians(self.heading)
        return self.airspeed * math.sin(heading), self.airspeed * math.cos(heading)


@dataclass(frozen=True)
class Steering:
    """How a canopy with lift is flown, and a lifting jumper's heading in freefall.

    Parameters
    ----------
    mode : {"heading", "into_wind", "target", "pattern"}
        ``"heading"``: hold ``heading``; ``"into_wind"``: face the wind at the canopy's height;
        ``"target"``: fly toward a point 20 m upwind of the target (arriving high, it turns back
        and forth over it); ``"pattern"``: toward the target above ``downwind_height``, then a
        landing pattern's downwind leg (with the wind), base and final (into the wind) legs,
        entered at ``downwind_height``, ``base_height`` and ``final_height`` above ground.
        Default ``"pattern"``.
    heading : float
        The canopy's heading in ``"heading"`` mode, and where the air is calm [deg true].
    freefall_heading : float, optional
        The heading a jumper with lift (a wingsuit, a tracking suit) flies from exit [deg true];
        default the jump run's.
    freefall_turns : tuple of (float, float)
        The rest of that jumper's freefall flight plan: up to two turns, each a height above the
        ground [m] and the heading flown below it [deg true], heights descending. A wingsuit's
        pattern beside the jump run, say: out from the run, back along it, in toward it
        (Gerdes & Weiss, "Wingsuit Progression Part Three", *Parachutist*, August 2018). Each turn
        is flown by banking the lift, as a canopy's (``bank``); a turn dead behind the heading
        flown turns left. Turns are the jumper's while its lift lasts: below an open ram-air main,
        the canopy's steering flies instead (a ``JumpSpec`` refuses turns outside the freefall).
        Default none: one heading.
    bank : float
        The largest bank angle turns are flown at [deg], in [0, 70]. Default 30°: a moderate
        canopy turn (about 30°/s at 10 m/s airspeed).
    downwind_height, base_height, final_height : float
        Heights above ground where the pattern's legs start [m]; defaults 1 000, 600 and 300 ft
        (the pattern commonly taught to students; FLIGHT-REFERENCE.md §2).
    hand : {"left", "right"}
        A left-hand pattern turns left onto base and final. Default ``"left"``.
    """

    mode: str = "pattern"
    heading: float = 0.0
    freefall_heading: float | None = None
    freefall_turns: tuple[tuple[float, float], ...] = ()
    bank: float = 30.0
    downwind_height: float = 1000.0 * FOOT
    base_height: float = 600.0 * FOOT
    final_height: float = 300.0 * FOOT
    hand: str = "left"

    def __post_init__(self) -> None:
        if self.mode not in STEERING_MODES:
            raise ParameterError(f"steering = {self.mode!r} is not one of {', '.join(STEERING_MODES)}")
        if self.hand not in ("left", "right"):
            raise ParameterError(f"pattern hand = {self.hand!r} is not 'left' or 'right'")
        check_range("canopy heading", self.heading, 0.0, 360.0, "deg")
        if self.freefall_heading is not None:
            check_range("freefall heading", self.freefall_heading, 0.0, 360.0, "deg")
        object.__setattr__(self, "freefall_turns", _freefall_turns(self.freefall_turns))
        check_range("bank", self.bank, 0.0, MAX_BANK, "deg")
        check_range("final_height", self.final_height, 0.0, 3000.0, "m")
        check_range("base_height", self.base_height, self.final_height, 3000.0, "m")
        check_range("downwind_height", self.downwind_height, self.base_height, 3000.0, "m")

    @classmethod
    def from_turn_rate(
        cls,
        turn_rate: float,
        airspeed: float,
        glide_angle: float = 0.0,
        gravity: float = STANDARD_GRAVITY,
        **options: object,
    ) -> Steering:
        """Steering whose turns are flown at ``turn_rate`` [deg/s] at ``airspeed`` [m/s] on a path
        ``glide_angle`` [deg] below the horizon (a turning glide's,
        :func:`~skydyn.models.polar.turn_at_rate`), under ``gravity`` [m/s^2].

        A coordinated turn at rate omega and airspeed V banks its lift by mu about the velocity,
        tan(mu) = omega V / g. ``bank`` is the core's angle (:mod:`skydyn.core.flight`): the span's tilt
        from the horizontal about the reference heading, the horizontal relative wind nudged 1 m/s
        along the command; the span across a path gamma below the horizon turns the lift by
        tan(mu) = (tan(bank) cos(gamma) + sin(delta) sin(gamma)) / cos(delta), delta the nudge's
        angle. The bank is set for a heading error of 90° (the middle of a reversal, where the bank
        is full): tan(delta) = 1 m/s / (V cos(gamma)).
        """
        check_range("airspeed", airspeed, 0.0, 150.0, "m/s", low_open=True)
        check_range("glide angle", glide_angle, 0.0, 89.0, "deg")
        check_range("gravity", gravity, 0.0, 100.0, "m/s^2", low_open=True)
        bank = span_bank(turn_rate, airspeed, glide_angle, gravity)
        if not -1e-9 <= bank <= MAX_BANK + 1e-9:  # the turns a bank in [0, MAX_BANK] flies
            low, high = (turn_rate_at_bank(b, airspeed, glide_angle, gravity) for b in (0.0, MAX_BANK))
            check_range("turn rate", turn_rate, low, high, "deg/s")
        return cls(bank=min(max(bank, 0.0), MAX_BANK), **options)  # type: ignore[arg-type]


def span_bank(
    turn_rate: float, airspeed: float, glide_angle: float, gravity: float = STANDARD_GRAVITY
) -> float:
    """The core's largest bank [deg] for a turn at ``turn_rate`` [deg/s], ``airspeed`` [m/s] and
    ``glide_angle`` [deg] a quarter turn from its command (:meth:`Steering.from_turn_rate`); below 0
    where the reference heading's nudge alone turns faster, above :data:`MAX_BANK` where no bank can."""
    tan_mu = math.radians(turn_rate) * airspeed / gravity
    gamma = math.radians(glide_angle)
    delta = _nudge_angle(airspeed, gamma)
    tan_bank = (tan_mu * math.cos(delta) - math.sin(delta) * math.sin(gamma)) / math.cos(gamma)
    return math.degrees(math.atan(tan_bank)) / _full_bank()


def turn_rate_at_bank(
    bank: float, airspeed: float, glide_angle: float, gravity: float = STANDARD_GRAVITY
) -> float:
    """The heading rate [deg/s] of a turn at the core's ``bank`` [deg], ``airspeed`` [m/s] and
    ``glide_angle`` [deg] a quarter turn from its command: :func:`span_bank` inverted."""
    gamma = math.radians(glide_angle)
    delta = _nudge_angle(airspeed, gamma)
    tan_bank = math.tan(math.radians(bank) * _full_bank())
    tan_mu = (tan_bank * math.cos(gamma) + math.sin(delta) * math.sin(gamma)) / math.cos(delta)
    return math.degrees(gravity * tan_mu / airspeed)


def _full_bank() -> float:
    """The fraction of the largest bank flown a quarter turn from the command: the core banks by
    tanh(error / 15°) of it (:mod:`skydyn.core.flight`)."""
    from ..core.flight import BANK_ERROR_SCALE

    return math.tanh(0.5 * math.pi / BANK_ERROR_SCALE)


def _nudge_angle(airspeed: float, gamma: float) -> float:
    """The reference heading's angle from the track a quarter turn from the command [rad]."""
    from ..core.flight import REFERENCE_NUDGE

    return math.atan2(REFERENCE_NUDGE, airspeed * math.cos(gamma))


def pattern_entry(
    target: tuple[float, float],
    steering: Steering,
    wind_at: Callable[[float], tuple[float, float]],
    ground: float,
    forward_speed: float,
    sink_rate: float,
    fallback_heading: float,
) -> tuple[float, float]:
    """Where a landing pattern's downwind leg starts [m east, north], for its legs to end at ``target``.

    Each leg is flown for its height over ``sink_rate`` [m/s] at ``forward_speed`` [m/s] through
    the air (the canopy's steady glide), on its heading — downwind, base (90° on the pattern's
    hand), final (into the wind) — drifting with the wind at the leg's middle height
    (``wind_at(altitude) -> (east, north)``; ``ground`` [m MSL]). In calm air "into the wind" is
    ``fallback_heading`` [deg]. Returns ``target`` less the legs' displacements.
    """
    hand = 1.0 if steering.hand == "left" else -1.0
    legs = (
        (steering.downwind_height, steering.base_height, math.pi),
        (steering.base_height, steering.final_height, hand * 0.5 * math.pi),
        (steering.final_height, 0.0, 0.0),
    )
    east, north = target
    for top, bottom, angle in legs:
        we, wn = wind_at(ground + 0.5 * (top + bottom))
        speed = math.hypot(we, wn)
        into = (-we / speed, -wn / speed) if speed > 0.0 else _unit(fallback_heading)
        ca, sa = math.cos(angle), math.sin(angle)
        he, hn = into[0] * ca + into[1] * sa, -into[0] * sa + into[1] * ca  # clockwise by angle
        duration = (top - bottom) / sink_rate
        east -= (forward_speed * he + we) * duration
        north -= (forward_speed * hn + wn) * duration
    return east, north


def _unit(heading: float) -> tuple[float, float]:
    return math.sin(math.radians(heading)), math.cos(math.radians(heading))


#: The most turns a freefall flight plan holds (the core's layout has room for two).
MAX_FREEFALL_TURNS = 2
#: The highest freefall turn above the ground [m].
MAX_TURN_HEIGHT = 50_000.0


def _freefall_turns(turns: object) -> tuple[tuple[float, float], ...]:
    """The freefall turns as a tuple of (height [m], heading [deg]) pairs, checked."""
    try:
        rows = [tuple(turn) for turn in turns]  # type: ignore[attr-defined]
    except TypeError:
        rows = [()]
    if any(len(row) != 2 for row in rows):
        raise ParameterError(
            f"freefall turns = {turns!r} is not a sequence of (height above ground [m], heading [deg]) pairs"
        )
    if len(rows) > MAX_FREEFALL_TURNS:
        raise ParameterError(
            f"freefall turns = {len(rows)} turns is outside the valid range [0, {MAX_FREEFALL_TURNS}]"
        )
    pairs = []
    above = MAX_TURN_HEIGHT
    for k, (height, heading) in enumerate(rows):
        low = check_range(
            f"freefall turn {k + 1} height", height, 0.0, above, "m", low_open=True, high_open=k > 0
        )
        pairs.append((low, check_range(f"freefall turn {k + 1} heading", heading, 0.0, 360.0, "deg")))
        above = low
    return tuple(pairs)
