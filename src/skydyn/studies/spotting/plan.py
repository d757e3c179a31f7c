"""The spot: where each group on a load exits along the jump run, opens and can still reach the
target; the green and red lights; the exit intervals for the separation required at opening.

Positions are metres east and north of the target, over a flat Earth, in a wind that depends on
altitude only. The jump run is a ground track through the point ``offset`` metres to the right of
the target; an exit point is the distance ``s`` along it from there (negative before it). With
each kind's flight relative to its exit (:mod:`.flights`), everything else is vector arithmetic:

- opening point = exit point + the kind's opening offset;
- a group reaches the target from ``s`` when the target lies ``margin`` inside the footprint
  around its opening point: an interval of ``s`` (its window), since the footprint is convex;
- green light = the first exit point from which every group reaches, red light = the last
  (the common window);
- the exit interval for a separation D at opening: the previous group's canopy, flying along the
  run (the critical case, after sf-jumprun and S. Geens' APF thesis "Exit Separation"), moves at
  v = its forward airspeed + the wind along the run at its opening height; the aircraft at its
  ground speed V. Groups of one kind are D / (V - v) apart in time, and the general case adds the
  difference of their opening offsets and times. A relative speed V - v under 15 m/s is warned
  of; at or below 5 m/s no separation is usable (sf-jumprun's limits, FLIGHT-REFERENCE.md §1).

The first group exits at the green light, the others one interval after the one before. Without
a common window the first group exits at its own window's start, and a group whose window starts
further along the run waits for it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ...checks import ParameterError, check_range
from ...constants import FOOT
from ...models.atmosphere import Atmosphere, get_atmosphere
from ...models.wind import WindProfile, into_mean_wind
from .flights import KindFlight, aircraft_on_track, fly_kinds, line_window, unit
from .groups import Group
from .results import GroupSpot, SpotPlan, SpotWarning
from .separation import (
    GROUP_SEPARATION,
    LOW_RELATIVE_SPEED,
    MIN_RELATIVE_SPEED,
    SOLO_SEPARATION,
    canopy_velocity,
    exit_interval,
)

__all__ = ["GroupSpot", "SpotPlan", "SpotWarning", "plan_spot"]


def default_jump_run(wind: WindProfile, top: float, bottom: float) -> float:
    """Into the mean wind between ``top`` and ``bottom`` [m MSL] (the upper winds) [deg]; 0 if calm."""
    return into_mean_wind(wind, top, bottom)


def plan_spot(
    groups: Sequence[Group],
    wind: WindProfile,
    *,
    exit_altitude: float,
    ground_altitude: float = 0.0,
    aircraft_speed: float = 80 * 1852.0 / 3600.0,
    jump_run: float | None = None,
    offset: float = 0.0,
    solo_separation: float = SOLO_SEPARATION,
    group_separation: float = GROUP_SEPARATION,
    margin: float = 100.0,
    arrival_height: float = 1000 * FOOT,
    min_interval: float = 0.0,
    atmosphere: Atmosphere | str = "us1976",
    headings: int = 16,
    dt: float = 0.05,
    density: str = "exact",
    flying_side: str = "left",
) -> SpotPlan:
    """The spot of a load of ``groups`` (in exit order) in ``wind``.

    Parameters
    ----------
    groups : sequence of Group
        The load, in exit order.
    wind : WindProfile
        The wind against altitude (horizontally uniform).
    exit_altitude, ground_altitude : float
        Altitudes above mean sea level [m].
    aircraft_speed : float
        The aircraft's true airspeed on the run [m/s]; default 80 kt.
    jump_run : float, optional
        The run's ground track [deg true]; default into the mean wind from exit to the lowest opening.
    offset : float
        The run's offset to the right of the target [m].
    solo_separation, group_separation : float
        The separation at opening required between two solo jumpers, and when either is a group [m];
        defaults USPA's 1 000 and 1 500 ft.
    margin : float
        The distance the target must lie inside a canopy's reachable area [m]; default 100 m.
    arrival_height : float
        The height above ground at which a canopy must be able to reach the target [m]; default
        1 000 ft, the landing pattern's entry.
    min_interval : float
        The least time between two exits [s], in [0, 120]; default 0: the separation at opening alone
        sets the intervals (a group flying off the line may then follow at once).
    atmosphere : Atmosphere or str
        The air; default the U.S. Standard Atmosphere 1976.
    headings : int
        Headings in the ring of canopy flights per kind, in [8, 72].
    dt : float
        RK4 step [s].
    density : {"exact", "interpolated"}
        The engine's air density: the atmosphere's formula, or cells fitted to it within 1e-10
        relative, about twice as fast (:func:`skydyn.engine.simulate_table`).
    flying_side : {"left", "right"}
        The side of the run tracking and wingsuit groups fly their pattern on; default left, a
        left-door aircraft's (:mod:`.flights`).
    """
    if not groups:
        raise ParameterError("groups: the load is empty; give at least one group, e.g. belly:1")
    for name, value in (("solo separation", solo_separation), ("group separation", group_separation)):
        check_range(name, value, 0.0, 5000.0, "m")
    check_range("margin", margin, -5000.0, 5000.0, "m")
    check_range("offset", offset, -20_000.0, 20_000.0, "m")
    check_range("arrival_height", arrival_height, 0.0, 3000.0, "m")
    check_range("min_interval", min_interval, 0.0, 120.0, "s")
    if isinstance(headings, bool) or not isinstance(headings, int) or not 8 <= headings <= 72:
        raise ParameterError(f"headings = {headings!r} is outside the valid range [8, 72] (a whole number)")
    air = get_atmosphere(atmosphere)
    lowest = ground_altitude + min(g.kind.opening_height for g in groups)
    track = default_jump_run(wind, exit_altitude, lowest) if jump_run is None else jump_run
    check_range("jump_run", track, 0.0, 360.0, "deg")
    aircraft, ground_speed = aircraft_on_track(aircraft_speed, track, wind.at(exit_altitude))
    flights = fly_kinds(
        [g.kind for g in groups],
        wind=wind,
        atmosphere=air,
        exit_altitude=exit_altitude,
        ground_altitude=ground_altitude,
        aircraft=aircraft,
        track=track,
        arrival_height=arrival_height,
        headings=headings,
        dt=dt,
        density=density,
        side=flying_side,
    )
    context = _Context(track, offset, margin, ground_speed, min_interval)
    windows = [context.window(flights[g.kind.name]) for g in groups]
    warnings: list[SpotWarning] = []
    for k, (group, window) in enumerate(zip(groups, windows, strict=True)):
        if window is None:
            warnings.append(
                SpotWarning(
                    "unreachable",
                    f"group {k + 1} ({group.label}): its canopy cannot reach the target with a "
                    f"{margin:g} m margin from any exit point on this jump run",
                    k,
                )
            )
    reachable = [w for w in windows if w is not None]
    green = max(w[0] for w in reachable) if reachable else None
    red = min(w[1] for w in reachable) if reachable else None
    if green is not None and red is not None and green > red:
        warnings.append(SpotWarning("no_common_window", "no exit point lets every group reach the target"))
        green = red = None
    start = green if green is not None else _fallback_start(windows, flights[groups[0].kind.name], context)
    spots = _sequence(groups, flights, windows, context, start, wind, (solo_separation, group_separation))
    warnings += _sequence_warnings(spots, red, margin)
    warnings += _together_warnings(spots)
    return SpotPlan(
        jump_run=track,
        aircraft_heading=aircraft.heading,
        ground_speed=ground_speed,
        offset=offset,
        green_light=green,
        red_light=red,
        groups=tuple(spots),
        warnings=tuple(warnings),
        wind=wind,
        exit_altitude=exit_altitude,
        ground_altitude=ground_altitude,
        margin=margin,
        arrival_height=arrival_height,
        flying_side=flying_side,
    )


@dataclass(frozen=True)
class _Context:
    track: float
    offset: float
    margin: float
    ground_speed: float
    min_interval: float

    def exit_point(self, s: float) -> tuple[float, float]:
        d = unit(self.track)
        return s * d[0] + self.offset * d[1], s * d[1] - self.offset * d[0]

    def window(self, flight: KindFlight) -> tuple[float, float] | None:
        """Exit distances from which the target is ``margin`` inside the footprint."""
        base = self.exit_point(0.0)
        start = (-base[0] - flight.opening[0], -base[1] - flight.opening[1])
        return line_window(flight.footprint, start, unit(self.track), self.margin)

    def margin_at(self, flight: KindFlight, s: float) -> float:
        e, n = self.exit_point(s)
        return flight.reach_margin((-e - flight.opening[0], -n - flight.opening[1]))


def _fallback_start(
    windows: Sequence[tuple[float, float] | None], first: KindFlight, context: _Context
) -> float:
    """Without a common window: the first group's window start, else its opening over the target."""
    if windows[0] is not None:
        return windows[0][0]
    d = unit(context.track)
    return -(first.opening[0] * d[0] + first.opening[1] * d[1])


def _sequence(
    groups: Sequence[Group],
    flights: dict[str, KindFlight],
    windows: Sequence[tuple[float, float] | None],
    context: _Context,
    start: float,
    wind: WindProfile,
    separations: tuple[float, float],
) -> list[GroupSpot]:
    d = unit(context.track)
    # Each canopy flies toward the other group's opening point, the critical case: the earlier
    # group's along the run, the later group's (should it open first) back along it.
    velocity = {name: canopy_velocity(f, wind, context.track) for name, f in flights.items()}
    back = {name: canopy_velocity(f, wind, context.track, -1.0) for name, f in flights.items()}
    spots: list[GroupSpot] = []
    for k, group in enumerate(groups):
        flight = flights[group.kind.name]
        interval = required = relative = None
        t = 0.0
        if k:
            # Each earlier group sets a least exit time; the latest of them counts.
            for before in spots:
                need = separations[0] if before.group.solo and group.solo else separations[1]
                pair = (velocity[before.group.kind.name], back[group.kind.name])
                dt = exit_interval(before.flight, flight, context.ground_speed, pair, context.track, need)
                t = max(t, before.exit_time + dt)
            before = spots[-1]
            t = max(t, before.exit_time + context.min_interval)
            window = windows[k]
            if window is not None:  # a group whose window starts further on waits for it
                t = max(t, (window[0] - start) / context.ground_speed)
            required = separations[0] if before.group.solo and group.solo else separations[1]
            interval = t - before.exit_time
            v = velocity[before.group.kind.name]
            relative = context.ground_speed - (v[0] * d[0] + v[1] * d[1])
        s = start + context.ground_speed * t
        exit_point = context.exit_point(s)
        reach = context.margin_at(flight, s)
        spots.append(
            GroupSpot(
                group=group,
                flight=flight,
                exit_distance=s,
                exit_time=t,
                exit_point=exit_point,
                opening_point=(exit_point[0] + flight.opening[0], exit_point[1] + flight.opening[1]),
                reach_margin=reach,
                reaches=reach >= context.margin - 1e-9,
                window=windows[k],
                interval=interval,
                separation=required,
                relative_speed=relative,
            )
        )
    return spots


#: An exit interval below this leaves two groups in the door at once [s]: a stated limit.
TOGETHER_INTERVAL = 1.0


def _together_warnings(spots: Sequence[GroupSpot]) -> list[SpotWarning]:
    """Groups that separation at opening lets exit at once (their openings lie apart: a flying
    group's pattern takes it off the line)."""
    return [
        SpotWarning(
            "together",
            f"group {k + 1} ({spot.group.label}) may exit {spot.interval:.1f} s after group {k}: their "
            "openings lie apart, but separation in freefall and in the door is not assessed; give a "
            "least interval (--min-interval)",
            k,
        )
        for k, spot in enumerate(spots)
        if spot.interval is not None and spot.interval < TOGETHER_INTERVAL
    ]


def _sequence_warnings(spots: Sequence[GroupSpot], red: float | None, margin: float) -> list[SpotWarning]:
    warnings = []
    for k, spot in enumerate(spots):
        name = f"group {k + 1} ({spot.group.label})"
        if spot.relative_speed is not None:
            speed = spot.relative_speed
            if speed <= MIN_RELATIVE_SPEED:
                warnings.append(
                    SpotWarning(
                        "no_usable_separation",
                        f"{name}: the aircraft outruns the canopy before it by only {speed:.1f} m/s "
                        f"(at most {MIN_RELATIVE_SPEED:g} m/s): no usable separation; change the jump run",
                        k,
                    )
                )
            elif speed < LOW_RELATIVE_SPEED:
                warnings.append(
                    SpotWarning(
                        "low_relative_speed",
                        f"{name}: the aircraft outruns the canopy before it by {speed:.1f} m/s (under "
                        f"{LOW_RELATIVE_SPEED:g} m/s): long exit intervals",
                        k,
                    )
                )
        if spot.reaches and red is not None and spot.exit_distance > red + 1e-9:
            warnings.append(
                SpotWarning(
                    "after_red_light",
                    f"{name}: exits {spot.exit_distance - red:.0f} m past the red light, from where "
                    f"its own canopy still reaches the target ({spot.reach_margin:.0f} m margin), though "
                    "not every group's would; its interval is the separation at opening, taken "
                    "horizontally (the height between canopies is not counted)",
                    k,
                )
            )
        if spot.window is not None and not spot.reaches:
            warnings.append(
                SpotWarning(
                    "past_red_light" if red is not None and spot.exit_distance > red else "short_of_target",
                    f"{name}: from its exit its canopy has a reach margin of {spot.reach_margin:.0f} m, "
                    f"under the {margin:g} m asked; the load does not fit one pass",
                    k,
                )
            )
    return warnings
