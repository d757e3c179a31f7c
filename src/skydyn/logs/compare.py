"""A simulated jump beside a logged one: aligned at the exit, residuals by phase, events side by side.

**Alignment.** Time zero is the log's exit (:func:`~skydyn.logs.events.find_events`) and the
simulation's; heights are above each one's ground (the log's: its measured ground elevation, the
lowest fix of the jump without a landing; the simulation's: the scenario's ground). Positions are
moved so the log's exit point is the simulation's: the ground tracks are compared as drifts from
the exit, whatever the frames' origins.

**Residuals** (simulation − log) of the height, the downward speed, the horizontal speed over the
ground and, for a jump that moves horizontally, the distance between the ground tracks, at the
log's fixes from the exit to the first landing of the two (the simulation's series interpolated
linearly to the fix times). They are summarised by phase, the phases cut at the log's events:
``freefall`` (exit to deployment), ``opening`` (deployment to canopy open), ``canopy`` (open to
landing), and over the whole jump: the mean (a bias), the root mean square, and the largest in
magnitude with its time. GNSS noise sets a floor: about the receiver's ``vAcc`` on the height,
``sAcc`` on the speeds and ``hAcc`` on the track.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError
from ..results import JumpResult
from .events import JumpEvents, find_events
from .flysight import Track
from .frames import track_enu

__all__ = [
    "PHASES",
    "QUANTITIES",
    "Comparison",
    "PhaseResiduals",
    "Residual",
    "compare_jump",
    "comparison_text",
]

#: The phases of the residuals, cut at the log's events, then the whole jump.
PHASES = ("freefall", "opening", "canopy", "whole jump")
#: The compared quantities and their dimensions (``track``: the distance between ground tracks).
QUANTITIES = {
    "height": "length",
    "vertical_speed": "speed",
    "horizontal_speed": "speed",
    "track": "length",
}


@dataclass(frozen=True)
class Residual:
    """One quantity's residuals (simulation − log) over a phase, in SI units."""

    mean: float
    rms: float
    largest: float
    """The residual of largest magnitude, with its sign."""
    time: float
    """When it happens [s from the exit]."""

    @classmethod
    def of(cls, time: NDArray[np.float64], values: NDArray[np.float64]) -> Residual:
        """The residuals ``values`` at ``time`` summarised."""
        k = int(np.argmax(np.abs(values)))
        return cls(
            float(np.mean(values)), float(np.sqrt(np.mean(values**2))), float(values[k]), float(time[k])
        )


@dataclass(frozen=True)
class PhaseResiduals:
    """The residuals of one phase: its span [s from the exit], its fixes, each quantity's."""

    phase: str
    start: float
    end: float
    count: int
    residuals: dict[str, Residual]


@dataclass(frozen=True, eq=False)
class Comparison:
    """A simulated jump compared with a log (see the module's description).

    Attributes
    ----------
    source : str
        The log's file name.
    time : ndarray, shape (n,)
        The compared fixes' times from the exit [s].
    phase : ndarray of str, shape (n,)
        Each fix's phase (one of :data:`PHASES` but the last).
    logged, simulated : dict of str to ndarray, shape (n,)
        ``height`` [m above the ground], ``vertical_speed`` (down) and ``horizontal_speed`` [m/s],
        ``east`` and ``north`` [m, from the simulation's frame, the exits made one]; the logged
        series over the whole logged jump are in ``log_time`` and ``logged_jump``.
    log_time : ndarray
        Every logged fix from 10 s before the exit to 10 s after the landing [s from the exit].
    logged_jump : dict of str to ndarray
        The logged series at ``log_time``.
    phases : tuple of PhaseResiduals
        By phase (those with fixes), then the whole jump.
    events : list of (str, str, float or None, float or None)
        Name, dimension, the log's value and the simulation's: exit height, maximum downward
        speed, freefall time, deployment height and speed, canopy time, landing time, and the
        landing's distance from the exit for a horizontal jump.
    horizontal : bool
        Whether the ground tracks are compared (the scenario moves horizontally).
    ground_elevation : float
        The log's ground [m MSL].
    notes : tuple of str
        What the log lacked, one line each.
    """

    source: str
    time: NDArray[np.float64]
    phase: NDArray[np.str_]
    logged: dict[str, NDArray[np.float64]]
    simulated: dict[str, NDArray[np.float64]]
    log_time: NDArray[np.float64]
    logged_jump: dict[str, NDArray[np.float64]]
    phases: tuple[PhaseResiduals, ...]
    events: list[tuple[str, str, float | None, float | None]]
    horizontal: bool
    ground_elevation: float
    notes: tuple[str, ...] = ()

    def residuals(self, phase: str = "whole jump") -> dict[str, Residual]:
        """The residuals of ``phase`` (empty when it has no fixes)."""
        return next((p.residuals for p in self.phases if p.phase == phase), {})

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data (SI): residuals by phase and the events side by side."""
        return {
            "log": self.source,
            "ground_elevation": self.ground_elevation,
            "fixes": len(self.time),
            "horizontal": self.horizontal,
            "residuals": {
                p.phase: {
                    "start": p.start,
                    "end": p.end,
                    "fixes": p.count,
                    **{
                        name: {"mean": r.mean, "rms": r.rms, "largest": r.largest, "time": r.time}
                        for name, r in p.residuals.items()
                    },
                }
                for p in self.phases
            },
            "events": {
                name: {"log": logged, "simulated": simulated} for name, _, logged, simulated in self.events
            },
            "notes": list(self.notes),
        }


def _log_series(
    track: Track, events: JumpEvents, ground: float, exit_time: float, exit_point: tuple[float, float]
) -> dict[str, NDArray[np.float64]]:
    east, north, _ = track_enu(track, events)
    e0, n0 = float(np.interp(exit_time, track.time, east)), float(np.interp(exit_time, track.time, north))
    return {
        "height": track.hMSL - ground,
        "vertical_speed": np.asarray(track.velD, float),
        "horizontal_speed": track.ground_speed,
        "east": east - e0 + exit_point[0],
        "north": north - n0 + exit_point[1],
    }


def _simulated(result: JumpResult, time: NDArray[np.float64]) -> dict[str, NDArray[np.float64]]:
    def at(values: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.interp(time, result.time, values)

    return {
        "height": at(result.height),
        "vertical_speed": at(result.speed),
        "horizontal_speed": at(result.ground_speed),
        "east": at(result.east),
        "north": at(result.north),
    }


def _phases(time: NDArray[np.float64], events: JumpEvents) -> NDArray[np.str_]:
    exit_time = events.exit_time or 0.0
    deploy = math.inf if events.deploy_time is None else events.deploy_time - exit_time
    opened = deploy if events.opening_time is None else events.opening_time - exit_time
    return np.where(time < deploy, "freefall", np.where(time < opened, "opening", "canopy"))


def _residuals(
    time: NDArray[np.float64],
    phase: NDArray[np.str_],
    logged: dict[str, NDArray[np.float64]],
    simulated: dict[str, NDArray[np.float64]],
    horizontal: bool,
) -> tuple[PhaseResiduals, ...]:
    difference = {
        name: simulated[name] - logged[name] for name in ("height", "vertical_speed", "horizontal_speed")
    }
    if horizontal:
        difference["track"] = np.hypot(
            simulated["east"] - logged["east"], simulated["north"] - logged["north"]
        )
    rows = []
    for name in PHASES:
        keep = np.ones(len(time), bool) if name == "whole jump" else phase == name
        if not np.any(keep):
            continue
        rows.append(
            PhaseResiduals(
                name,
                float(time[keep][0]),
                float(time[keep][-1]),
                int(np.count_nonzero(keep)),
                {q: Residual.of(time[keep], values[keep]) for q, values in difference.items()},
            )
        )
    return tuple(rows)


def _events(
    result: JumpResult, events: JumpEvents, ground: float, logged: dict[str, NDArray[np.float64]], time: Any
) -> list[tuple[str, str, float | None, float | None]]:
    s, scenario = result.summary, result.scenario
    exit_time = events.exit_time or 0.0

    def above(value: float | None, base: float) -> float | None:
        return None if value is None else value - base

    rows: list[tuple[str, str, float | None, float | None]] = [
        (
            "exit height",
            "length",
            above(events.exit_altitude, ground),
            scenario.exit_altitude - scenario.ground_altitude,
        ),
        ("max vertical speed", "speed", events.max_vertical_speed, float(np.max(result.speed))),
        ("freefall time", "time", events.freefall_time, s.freefall_time),
        (
            "deployment height",
            "length",
            above(events.deploy_altitude, ground),
            above(s.deploy_altitude, s.ground_altitude),
        ),
        ("deployment speed", "speed", events.deploy_speed, s.deploy_speed),
        (
            "canopy time",
            "time",
            events.canopy_time,
            above(s.landing_time, s.deploy_time or 0.0) if s.deploy_time is not None else None,
        ),
        ("landing time", "time", above(events.landing_time, exit_time), s.landing_time),
    ]
    if scenario.horizontal and events.landing_time is not None and s.landing_east is not None:
        k = int(np.argmin(np.abs(time - (events.landing_time - exit_time))))
        logged_drift = math.hypot(logged["east"][k] - result.east[0], logged["north"][k] - result.north[0])
        simulated_drift = math.hypot(
            s.landing_east - result.east[0], (s.landing_north or 0.0) - result.north[0]
        )
        rows.append(("landing from exit", "length", logged_drift, simulated_drift))
    return rows


def compare_jump(result: JumpResult, track: Track, events: JumpEvents | None = None) -> Comparison:
    """Compare a simulated jump with a logged one (see the module's description).

    Parameters
    ----------
    result : JumpResult
        The simulated jump (time zero at its exit).
    track : Track
        The log.
    events : JumpEvents, optional
        The log's events; default :func:`~skydyn.logs.events.find_events` of ``track``.

    Raises
    ------
    skydyn.checks.ParameterError
        When the log has no exit to align the simulation to.
    """
    events = find_events(track) if events is None else events
    if events.exit_time is None:
        raise ParameterError(
            f"{track.source}: no exit in the log ({events.notes[0] if events.notes else 'no freefall'}); "
            "nothing to align the simulation to"
        )
    notes = []
    exit_time = events.exit_time
    end = events.landing_time if events.landing_time is not None else float(track.time[-1])
    if events.ground_elevation is not None:
        ground = events.ground_elevation
    else:
        ground = float(np.min(track.hMSL[(track.time >= exit_time) & (track.time <= end)]))
        notes.append(f"no landing in the log: its ground is its lowest fix, {ground:.1f} m MSL")
    series = _log_series(track, events, ground, exit_time, (float(result.east[0]), float(result.north[0])))
    time_all = track.time - exit_time
    shown = (time_all >= -10.0) & (time_all <= end - exit_time + 10.0)
    compared = (time_all >= 0.0) & (time_all <= min(end - exit_time, float(result.time[-1])))
    time = time_all[compared]
    logged = {name: values[compared] for name, values in series.items()}
    simulated = _simulated(result, time)
    phase = _phases(time, events)
    horizontal = result.scenario.horizontal
    return Comparison(
        track.source,
        time,
        phase,
        logged,
        simulated,
        time_all[shown],
        {name: values[shown] for name, values in series.items()},
        _residuals(time, phase, logged, simulated, horizontal),
        _events(result, events, ground, logged, time),
        horizontal,
        ground,
        tuple(notes),
    )


def comparison_text(comparison: Comparison, system: str = "si") -> str:
    """The comparison as text for the terminal: the events side by side, then the residuals' rms
    and largest value by phase, in ``system``'s units."""
    from ..io.units import convert_si, unit_label

    def shown(value: float | None, dimension: str, sign: str = "") -> str:
        if value is None:
            return "—"
        number = float(convert_si(value, dimension, system)) if dimension != "time" else value
        digits = 2 if dimension in ("time", "speed") else 0
        number = round(number, digits) + 0.0  # no "-0"
        unit = "s" if dimension == "time" else unit_label(dimension, system)
        return f"{number:{sign}.{digits}f} {unit}"

    c = comparison
    lines = [
        f"compared with {c.source}: time from its exit, heights above its ground "
        f"({shown(c.ground_elevation, 'length')} MSL)",
        f"  {'':<20}{'log':>12}{'simulated':>12}{'difference':>13}",
    ]
    for name, dimension, logged, simulated in c.events:
        difference = None if logged is None or simulated is None else simulated - logged
        lines.append(
            f"  {name:<20}{shown(logged, dimension):>12}{shown(simulated, dimension):>12}"
            f"{shown(difference, dimension, '+'):>13}"
        )
    names = [q for q in QUANTITIES if q in c.residuals()]
    heads = {
        "height": f"height [{unit_label('length', system)}]",
        "vertical_speed": f"down [{unit_label('speed', system)}]",
        "horizontal_speed": f"horizontal [{unit_label('speed', system)}]",
        "track": f"track [{unit_label('length', system)}]",
    }
    lines += [
        "",
        "  residuals, simulated − log: rms and largest",
        f"  {'phase':<11}{'seconds':>13}{'fixes':>7}" + "".join(f"{heads[q]:>18}" for q in names),
    ]
    for p in c.phases:
        cells = []
        for q in names:
            r = p.residuals[q]
            rms, largest = (float(convert_si(v, QUANTITIES[q], system)) for v in (r.rms, r.largest))
            cells.append(f"{rms:>9.1f} {largest:>+7.1f}")
        lines.append(
            f"  {p.phase:<11}{f'{p.start:.1f}–{p.end:.1f}':>13}{p.count:>7}"
            + "".join(f"{x:>18}" for x in cells)
        )
    by_phase = [p for p in c.phases if p.phase != "whole jump"]
    if by_phase:
        worst = []
        for q in names:
            p = max(by_phase, key=lambda p: p.residuals[q].rms)
            r = p.residuals[q]
            at = f"{shown(r.largest, QUANTITIES[q], '+')} at {r.time:.1f} s"
            worst.append(f"{q.replace('_', ' ')} in {p.phase} ({at})")
        lines.append("  they differ most: " + "; ".join(worst))
    lines += [f"  note: {note}" for note in c.notes]
    return "\n".join(lines)
