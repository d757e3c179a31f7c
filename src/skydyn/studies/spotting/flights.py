"""Each group kind's flight relative to its exit point: its opening point and the footprint its
canopy can reach, from one batch of simulations per kind.

In a horizontally uniform wind field (the wind a function of altitude only, over a flat Earth) a
jump's trajectory relative to its exit point does not depend on where the exit is: the equations of
motion hold no position. So one freefall per kind gives its opening point relative to any exit, and
a ring of canopy flights from that opening, each holding one heading, gives the points it can reach:
a canopy whose airspeed depends on altitude alone arrives at the opening point plus the wind's
drift plus its air-relative path, whose horizontal extent is a disc swept by the heading; mixing
headings reaches the inside of the ring, so the reachable area is the convex hull of the ring's
arrival points (turns cost height, so it is a little smaller: the reach margin covers it).

The canopy flights end at ``arrival_height`` above the ground (by default 1 000 ft, the downwind
leg's entry: FLIGHT-REFERENCE.md §2), run as jumps whose ground is raised to that height: a canopy
"reaches" the target when it can be over it with the height to fly a landing pattern.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...checks import ParameterError
from ...engine.batch import simulate_table
from ...models.atmosphere import Atmosphere
from ...models.flight import Aircraft, Steering
from ...models.polar import steady_glide
from ...models.wind import WindProfile
from ...scenario import Scenario
from ...simulation import simulate
from .groups import GroupKind

__all__ = ["KindFlight", "aircraft_on_track", "convex_hull", "fly_kinds", "unit"]

#: Standard gravity [m/s^2] (3rd CGPM, 1901): the jumps' gravity.
GRAVITY = 9.80665

Point = tuple[float, float]


def unit(heading: float) -> Point:
    """The (east, north) unit vector of a heading [deg true]."""
    angle = math.radians(heading)
    return math.sin(angle), math.cos(angle)


def aircraft_on_track(airspeed: float, track: float, wind: Point) -> tuple[Aircraft, float]:
    """The aircraft crabbing into ``wind`` (east, north) [m/s] to fly the ground ``track`` [deg];
    with its ground speed along the track [m/s].

    Its air velocity a and the wind sum to the ground velocity V d: |a| = airspeed, so
    V = w.d + sqrt(airspeed^2 - (w.n)^2) with n the track's normal.
    """
    d = unit(track)
    along = wind[0] * d[0] + wind[1] * d[1]
    across = wind[0] * d[1] - wind[1] * d[0]
    if airspeed <= abs(across):
        raise ParameterError(
            f"aircraft_speed = {airspeed:g} m/s is outside the valid range: it must exceed the "
            f"crosswind on the jump run at exit ({abs(across):.1f} m/s) to hold the track {track:g} deg"
        )
    ground = along + math.sqrt(airspeed**2 - across**2)
    if ground <= 0.0:
        raise ParameterError(
            f"aircraft_speed = {airspeed:g} m/s is outside the valid range: the headwind on the jump "
            f"run at exit ({-along:.1f} m/s) stops the aircraft over the ground"
        )
    air_east, air_north = ground * d[0] - wind[0], ground * d[1] - wind[1]
    heading = math.degrees(math.atan2(air_east, air_north)) % 360.0
    return Aircraft(airspeed, round(heading, 9) % 360.0), ground


def convex_hull(points: Sequence[Point]) -> tuple[Point, ...]:
    """The convex hull of ``points``, counter-clockwise (Andrew's monotone chain)."""
    ordered = sorted(set(points))
    if len(ordered) < 3:
        return tuple(ordered)

    def cross(o: Point, a: Point, b: Point) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[Point] = []
    upper: list[Point] = []
    for p in ordered:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0.0:
            lower.pop()
        lower.append(p)
    for p in reversed(ordered):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0.0:
            upper.pop()
        upper.append(p)
    return tuple(lower[:-1] + upper[:-1])


@dataclass(frozen=True)
class KindFlight:
    """A group kind's jump relative to its exit point (positions [m] east and north)."""

    kind: GroupKind
    opening: Point
    """The opening point (the main's deployment) less the exit point [m]."""
    opening_time: float
    """Time from exit to the main's deployment [s]."""
    opening_altitude: float
    """Altitude of the deployment [m MSL]."""
    footprint: tuple[Point, ...]
    """The reachable area at the arrival height: its convex hull, less the opening point [m]."""
    arrivals: tuple[Point, ...]
    """The arrival points of the ring's headings, less the opening point [m]."""
    canopy_speed: float
    """The main's steady forward airspeed at the opening altitude [m/s]."""
    canopy_sink: float
    """The main's steady sink rate there [m/s]."""
    canopy_time: float
    """The longest time from deployment to the arrival height in the ring [s]."""
    freefall_heading: float | None = None
    """A flying kind's heading from exit [deg true]; None for a kind without lift."""
    freefall_turns: tuple[tuple[float, float], ...] = ()
    """Its flight plan's turns: heights above the ground [m] and the headings below them [deg true]."""
    freefall_path: tuple[Point, ...] = ()
    """A flying kind's freefall ground track, less the exit point [m], from exit to the opening
    (every ``PATH_STEP`` seconds); empty for a kind without lift."""

    def reach_margin(self, target_from_opening: Point) -> float:
        """How far inside the footprint a point lies (the opening to it) [m]; negative outside."""
        return polygon_margin(self.footprint, target_from_opening)


def polygon_margin(polygon: Sequence[Point], point: Point) -> float:
    """The distance from ``point`` to the edges of a counter-clockwise convex ``polygon`` [m],
    negative outside (then by its farthest edge line: at most the distance to the polygon)."""
    margins = []
    for (e0, n0), (e1, n1) in zip(polygon, (*polygon[1:], polygon[0]), strict=True):
        length = math.hypot(e1 - e0, n1 - n0)
        outward = ((n1 - n0) / length, -(e1 - e0) / length)
        margins.append(-(outward[0] * (point[0] - e0) + outward[1] * (point[1] - n0)))
    return min(margins)


def line_window(polygon: Sequence[Point], start: Point, direction: Point, margin: float) -> Point | None:
    """The interval of s for which ``start - s direction`` lies ``margin`` [m] inside ``polygon``
    (the inner parallel body of a convex polygon is its edge half-planes moved in); None if empty."""
    low, high = -math.inf, math.inf
    for (e0, n0), (e1, n1) in zip(polygon, (*polygon[1:], polygon[0]), strict=True):
        length = math.hypot(e1 - e0, n1 - n0)
        nu = ((n1 - n0) / length, -(e1 - e0) / length)
        slope = -(nu[0] * direction[0] + nu[1] * direction[1])
        room = -margin - (nu[0] * (start[0] - e0) + nu[1] * (start[1] - n0))
        if abs(slope) < 1e-12:
            if room < 0.0:
                return None
        elif slope > 0.0:
            high = min(high, room / slope)
        else:
            low = max(low, room / slope)
    return (low, high) if low <= high else None


#: The along leg's signed share of the freefall height tried for a pattern kind (> 0: flown back
#: along the run, < 0: forward along it): the out and in legs share the rest equally. No share is
#: zero: with no along leg the two turns make one reversal, whose side nothing in the plan sets.
PATTERN_SPLITS = tuple(float(x) for x in np.linspace(-0.9, 0.9, 12))


def pattern_turns(
    kind: GroupKind, track: float, split: float, freefall: float
) -> tuple[float, tuple[tuple[float, float], ...]]:
    """A pattern kind's freefall flight plan: the heading from exit [deg true] and its turns, each a
    height above the opening height [m] and the heading below it.

    Out on the kind's heading offset from the run, along it (back if ``split`` > 0, forward if < 0)
    for ``|split|`` of the ``freefall`` height [m] between exit and opening, then back in toward the
    run, the out and in legs sharing the rest equally (the turns' circles leave it on the out leg's side).
    ``split`` is in (-1, 0) or (0, 1).
    """
    if not 0.0 < abs(split) < 1.0:
        raise ParameterError(f"pattern split = {split:g} is outside the valid range (-1, 0) or (0, 1)")
    out = (track + kind.heading_offset) % 360.0
    back_in = (out + 180.0) % 360.0
    along = (track + (180.0 if split > 0.0 else 0.0)) % 360.0
    leg = 0.5 * (1.0 - abs(split))
    return out, (((1.0 - leg) * freefall, along), (leg * freefall, back_in))


def _scenario(
    kind: GroupKind,
    heading: float,
    track: float,
    common: dict[str, object],
    ground: float,
    arrival: float,
    split: float | None = None,
) -> Scenario:
    freefall_heading = (track + kind.heading_offset) % 360.0
    turns: tuple[tuple[float, float], ...] = ()
    if split is not None:
        exit_altitude = float(common["exit_altitude"])  # type: ignore[arg-type]
        freefall_heading, plan = pattern_turns(
            kind, track, split, exit_altitude - ground - kind.opening_height
        )
        # The jump's ground is raised to the arrival height: the turns' heights are above it.
        turns = tuple((kind.opening_height - arrival + height, turn) for height, turn in plan)
    steering = Steering(
        mode="heading", heading=heading, freefall_heading=freefall_heading, freefall_turns=turns
    )
    return Scenario(
        jumper=kind.jumper,
        canopies=kind.canopies(ground),
        ground_altitude=ground + arrival,
        steering=steering,
        **common,  # type: ignore[arg-type]
    )


def solve_split(
    kind: GroupKind,
    track: float,
    common: dict[str, object],
    ground: float,
    arrival: float,
    dt: float,
    density: str,
) -> float:
    """The along leg's split (:func:`pattern_turns`) that opens a pattern kind nearest abeam its
    exit (its opening's offset along the run nearest zero).

    One batch of jumps over :data:`PATTERN_SPLITS`, then one at the linear interpolation between
    the two neighbouring splits of one sign that bracket a zero offset; the best of them. Between
    the smallest splits of either sign the plan's two turns switch from one side to the other (a
    short along leg forward or back), and the offset jumps by about a turning circle's diameter
    (several hundred metres for a tracker): the zero offset may lie in that gap.
    """

    def along(splits: Sequence[float]) -> np.ndarray:
        scenarios = [_scenario(kind, 0.0, track, common, ground, arrival, x) for x in splits]
        table = simulate_table(scenarios, dt=dt, density=density)
        if np.any(table["status"] != 0):
            raise ParameterError(f"the {kind.name} group did not reach the arrival height in the time limit")
        d = unit(track)
        return np.asarray(table["opening_east"] * d[0] + table["opening_north"] * d[1])

    splits = list(PATTERN_SPLITS)
    offsets = list(along(splits))
    for k in range(len(PATTERN_SPLITS) - 1):
        a, b = offsets[k], offsets[k + 1]
        x0, x1 = PATTERN_SPLITS[k], PATTERN_SPLITS[k + 1]
        if (a >= 0.0) != (b >= 0.0) and x0 * x1 > 0.0:
            root = float(x0 + (x1 - x0) * a / (a - b))
            splits.append(root)
            offsets.append(float(along([root])[0]))
            break
    return float(splits[int(np.argmin(np.abs(offsets)))])


def fly_kinds(
    kinds: Sequence[GroupKind],
    *,
    wind: WindProfile,
    atmosphere: Atmosphere,
    exit_altitude: float,
    ground_altitude: float,
    aircraft: Aircraft,
    track: float,
    arrival_height: float,
    headings: int = 16,
    dt: float = 0.05,
    density: str = "exact",
    side: str = "left",
) -> dict[str, KindFlight]:
    """Each kind's :class:`KindFlight`, from one batch of ``headings`` jumps per kind.

    ``exit_altitude`` and ``ground_altitude`` [m MSL]; ``track`` the jump run's ground track [deg];
    ``arrival_height`` [m above ground] where the canopy flights end. ``density`` is the engine's
    (``"interpolated"``: about twice as fast, to 1e-9 relative; :func:`skydyn.engine.simulate_table`).
    ``side`` is the side of the run pattern kinds fly on: ``"left"`` (their own heading offset) or
    ``"right"`` (its mirror image).
    """
    if side not in ("left", "right"):
        raise ParameterError(f"flying side = {side!r} is not 'left' or 'right'")
    unique = [
        dataclasses.replace(kind, heading_offset=-kind.heading_offset)
        if side == "right" and kind.pattern
        else kind
        for kind in {kind.name: kind for kind in kinds}.values()
    ]
    for kind in unique:
        if kind.opening_height <= arrival_height:
            raise ParameterError(
                f"arrival height = {arrival_height:g} m is outside the valid range: it must be below "
                f"the {kind.name} opening height ({kind.opening_height:g} m above ground)"
            )
        if ground_altitude + kind.opening_height >= exit_altitude:
            raise ParameterError(
                f"exit_altitude = {exit_altitude:g} m is below the {kind.name} opening "
                f"({ground_altitude + kind.opening_height:g} m); give a higher exit"
            )
    common = {
        "exit_altitude": exit_altitude,
        "atmosphere": atmosphere,
        "gravity": GRAVITY,
        "wind": wind,
        "aircraft": aircraft,
    }
    splits = {
        kind.name: solve_split(kind, track, common, ground_altitude, arrival_height, dt, density)
        for kind in unique
        if kind.pattern and kind.flies
    }
    ring = [360.0 * k / headings for k in range(headings)]
    scenarios = [
        _scenario(kind, heading, track, common, ground_altitude, arrival_height, splits.get(kind.name))
        for kind in unique
        for heading in ring
    ]
    table = simulate_table(scenarios, dt=dt, density=density)
    if np.any(table["status"] != 0):
        bad = int(np.flatnonzero(table["status"] != 0)[0])
        raise ParameterError(
            f"the {unique[bad // headings].name} canopy did not reach the arrival height in the time limit"
        )
    return {
        kind.name: _flight(
            kind, table[i * headings : (i + 1) * headings], scenarios[i * headings], arrival_height, dt
        )
        for i, kind in enumerate(unique)
    }


#: The time between the points of a flying kind's freefall path [s].
PATH_STEP = 2.0


def freefall_path(scenario: Scenario, dt: float) -> tuple[Point, ...]:
    """A jump's ground track from exit to the main's deployment, less the exit point [m]: the
    series every :data:`PATH_STEP` seconds, and the deployment."""
    result = simulate(scenario, dt=dt)
    deploy = result.summary.deploy_time
    assert deploy is not None  # the kinds' mains open by height
    every = max(1, round(PATH_STEP / dt))
    keep = np.flatnonzero(result.time < deploy)[::every]
    x0, y0 = scenario.exit_position
    path = [(float(result.east[k]) - x0, float(result.north[k]) - y0) for k in keep]
    summary = result.summary
    assert summary.opening_east is not None and summary.opening_north is not None
    return (*path, (summary.opening_east - x0, summary.opening_north - y0))


def _flight(kind: GroupKind, rows: np.ndarray, scenario: Scenario, arrival: float, dt: float) -> KindFlight:
    opening = (float(rows["opening_east"][0]), float(rows["opening_north"][0]))
    arrivals = tuple(
        (float(e) - opening[0], float(n) - opening[1])
        for e, n in zip(rows["landing_east"], rows["landing_north"], strict=True)
    )
    altitude = float(rows["deploy_altitude"][0])
    main = kind.canopies(0.0)[-1]
    glide = steady_glide(
        kind.jumper.mass * GRAVITY, float(scenario.air.density(altitude)), main.lift_area, main.drag_area
    )
    return KindFlight(
        kind=kind,
        opening=opening,
        opening_time=float(rows["deploy_time"][0]),
        opening_altitude=altitude,
        footprint=convex_hull(arrivals),
        arrivals=arrivals,
        canopy_speed=glide.forward_speed,
        canopy_sink=glide.sink_rate,
        canopy_time=float(np.max(rows["canopy_time"])),
        freefall_heading=scenario.steering.freefall_heading if kind.flies else None,
        freefall_turns=tuple(
            (height + arrival, heading) for height, heading in scenario.steering.freefall_turns
        ),
        freefall_path=freefall_path(scenario, dt) if kind.flies else (),
    )
