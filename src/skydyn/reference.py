"""The reference integrator: scipy's adaptive DOP853 on the core's right-hand side.

An independent check of the core's RK4: the same equations (the core's ``derivative``, its
event functions, its deployments and segment plan, called through a thin adapter), integrated
by :func:`scipy.integrate.solve_ivp` (Dormand–Prince 8(5,3), Hairer, Nørsett & Wanner,
*Solving Ordinary Differential Equations I*, 1993) with its own event location on the dense
output, and the summary's maxima refined by scipy's bounded minimiser on that output.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .constants import STANDARD_GRAVITY
from .core import layout as L
from .core.run import IntegrationError, open_jump
from .results import EventHit, JumpResult
from .scenario import Deployment, Scenario
from .summary import Summary

__all__ = ["simulate_dop853"]


def _maximum(function: Callable[[float], float], lo: float, hi: float) -> tuple[float, float]:
    """(t, value) of the maximum of ``function`` on [lo, hi]: scipy's bounded Brent, then the ends."""
    if hi <= lo:
        return lo, function(lo)
    from scipy.optimize import minimize_scalar

    found = minimize_scalar(
        lambda t: -function(t), bounds=(lo, hi), method="bounded", options={"xatol": 1e-10 * max(1.0, hi)}
    )
    candidates = [(float(found.x), -float(found.fun)), (lo, function(lo)), (hi, function(hi))]
    return max(candidates, key=lambda c: c[1])


class _Jump:
    """A jump in progress on the core's workspace, integrated segment by segment by DOP853."""

    def __init__(self, scenario: Scenario, t_max: float) -> None:
        self.scenario = scenario
        jump = open_jump(scenario, t_max, record=True)
        self.core, self.m, self.work, self.book = jump.core, jump.m, jump.work, jump.book
        self.breakpoints, self.pieces = jump.breakpoints, jump.pieces
        self.winds, self.jf, self.ji, self.schedule = jump.winds, jump.jf, jump.ji, jump.schedule
        self.hits = np.zeros((2 * len(scenario.canopies) + 2, L.N_H))
        self.deploys = np.zeros((max(len(scenario.canopies), 1), L.N_D))
        self.scratch = np.zeros((6, L.N_STATE))
        # The integrated components: the vertical two, or the whole state with horizontal motion.
        self.n = int(self.m[1][L.QI_STATE])
        self.exit_state = jump.y.copy()

    def full(self, y: NDArray[np.float64]) -> NDArray[np.float64]:
        """The core's whole state vector for integrated components ``y``."""
        state = self.exit_state.copy()
        state[: self.n] = y
        return state

    def derivative(self, t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        dydt = np.zeros((1, L.N_STATE))
        self.core.derivative_at(t, self.full(y), dydt, 0, self.m)
        return dydt[0, : self.n]

    def mach(self, y: NDArray[np.float64]) -> float:
        return float(self.core.mach_number(self.full(y), self.m))

    def plan(self, t: float, y: NDArray[np.float64], t_max: float) -> tuple[float, list[Any]]:
        """Deploy what is due, fix the piece and the events; (end time, scipy event functions)."""
        core, m, book, work = self.core, self.m, self.book, self.work
        core.deploy_due(t, self.full(y), work[11], book, work[3], work[5], m, self.hits, self.deploys)
        next_layer = core.fix_piece(y[L.ALTITUDE], m[0][L.Q_GROUND], self.breakpoints, -1, self.pieces, m)
        next_level = core.fix_flight(self.full(y), self.jf, self.ji, self.winds, m)
        rising = bool(self.derivative(t, y)[L.DOWNWARD_SPEED] > 0.0)
        next_row, row_level = core.fix_schedule(t, self.full(y), rising, self.ji, self.schedule, m[0], m[1])
        next_level = max(next_level, row_level)
        mach_now = self.mach(y) if m[1][L.QI_MACH] != 0 else 0.0
        core.plan_events(next_layer, next_level, mach_now, book, work[3], work[6], m)
        kinds, canopies, directions, terminals, levels = work[6]
        functions = []
        for e in range(int(book[L.B_EVENTS])):

            def event(t: float, y: NDArray[np.float64], e: int = e) -> float:
                state = self.full(y)
                return float(core.event_value(kinds[e], canopies[e], levels[e], t, state, self.scratch, m))

            event.terminal = bool(terminals[e])  # type: ignore[attr-defined]
            event.direction = int(directions[e])  # type: ignore[attr-defined]
            event.kind = int(kinds[e])  # type: ignore[attr-defined]
            event.canopy = int(canopies[e])  # type: ignore[attr-defined]
            functions.append(event)
        return min(float(core.segment_end_time(t, t_max, m)), max(float(next_row), t)), functions


def simulate_dop853(scenario: Scenario, *, dt: float, t_max: float, rtol: float, atol: float) -> JumpResult:
    """Simulate ``scenario`` with DOP853 (settings already checked); see :func:`skydyn.simulate`."""
    jump = _Jump(scenario, t_max)
    t, y = 0.0, jump.exit_state[: jump.n].copy()
    columns: dict[str, list[Any]] = {
        n: []
        for n in (
            "time",
            "altitude",
            "speed",
            "acceleration",
            "density",
            "mach",
            "drag_area",
            "inflation",
            "phase",
            "east",
            "north",
            "east_speed",
            "north_speed",
            "load_factor",
        )
    }
    hits: list[EventHit] = []
    peak: tuple[float, float] | None = None
    best_mach = (0.0, jump.mach(y))
    status = "time_limit"
    first_segment = True
    while True:
        t_end, events = jump.plan(t, y, t_max)
        phase = L.PHASE_NAMES[int(jump.core.segment_phase(t, jump.m))]
        solution = _integrate(jump, t, t_end, y, events, rtol, atol)
        ts = [t] if solution is None else [float(v) for v in solution.t]
        ys = [y.copy()] if solution is None else [column.copy() for column in solution.y.T]

        def state_at(when: float, solution: Any = solution, start: Any = y) -> NDArray[np.float64]:
            return start if solution is None else np.asarray(solution.sol(when), dtype=float)

        segment_hits = _hits(solution, events)
        hits += [
            EventHit(L.EVENT_NAMES[e.kind], tt, tuple(float(c) for c in ss))
            for tt, e, ss in segment_hits
            if e.kind != L.EV_DEPLOY
        ]
        _record(jump, columns, ts[0 if first_segment else 1 :], ys[0 if first_segment else 1 :], phase)
        peak, best_mach = _segment_maxima(jump, ts, ys, state_at, peak, best_mach)
        first_segment = False
        t, y = ts[-1], np.asarray(ys[-1], dtype=float)
        ended = (
            next((e for _, e, _ in segment_hits if e.terminal), None)
            if solution is not None and solution.status == 1
            else None
        )
        if ended is not None and ended.kind == L.EV_GROUND:
            status = "landed"
            break
        if ended is not None and ended.kind == L.EV_DEPLOY:
            jump.book[L.B_DEPLOY_NEXT] = ended.canopy
        elif ended is None and t >= t_max:
            break
    return _result(jump, columns, hits, peak, best_mach, status, dt)


def _integrate(
    jump: _Jump, t: float, t_end: float, y: Any, events: list[Any], rtol: float, atol: float
) -> Any:
    """scipy's DOP853 over one segment with its events and dense output; None for an empty one."""
    from scipy.integrate import solve_ivp

    if not t_end > t:
        return None
    solution = solve_ivp(
        jump.derivative,
        (t, t_end),
        y,
        method="DOP853",
        rtol=rtol,
        atol=atol,
        events=events,
        dense_output=True,
    )
    if solution.status == -1:
        raise IntegrationError(f"DOP853 failed: {solution.message}")
    for when, state in zip(solution.t, solution.y.T, strict=True):
        if not np.all(np.isfinite(state)):
            raise IntegrationError(f"the solution became non-finite at t = {when:g} s: state {tuple(state)}")
    return solution


def _hits(solution: Any, events: list[Any]) -> list[tuple[float, Any, Any]]:
    """The segment's located events as (time, event, state), in time order."""
    found: list[tuple[float, Any, Any]] = []
    if solution is not None:
        for event, times, states in zip(events, solution.t_events, solution.y_events, strict=True):
            found += [(float(tt), event, ss) for tt, ss in zip(times, states, strict=True)]
    found.sort(key=lambda hit: hit[0])
    return found


def _record(jump: _Jump, columns: dict[str, list[Any]], ts: list[float], ys: list[Any], phase: str) -> None:
    """Add a segment's output points with their derived quantities to the time series."""
    core, m = jump.core, jump.m
    q, qi = m[0], m[1]
    total = q[L.Q_CANOPY_TOTAL]
    for when, integrated in zip(ts, ys, strict=True):
        state = jump.full(np.asarray(integrated, dtype=float))
        mach = float(core.mach_number(state, m))
        area = float(core.canopy_area_at(when, qi, m[5], m[6], m[7], m[8]))
        jumper = float(core.jumper_drag_area(q, m[3], mach))
        columns["time"].append(when)
        columns["altitude"].append(float(state[L.ALTITUDE]))
        columns["speed"].append(float(state[L.DOWNWARD_SPEED]))
        rates = jump.derivative(when, state[: jump.n])
        columns["acceleration"].append(float(rates[L.DOWNWARD_SPEED]))
        up = float(core.gravity(q, qi, state[L.ALTITUDE])) - float(rates[L.DOWNWARD_SPEED])
        sideways = (rates[L.EAST_SPEED], rates[L.NORTH_SPEED]) if jump.n > L.VERTICAL_STATE else (0.0, 0.0)
        columns["load_factor"].append(
            math.sqrt(up * up + sideways[0] ** 2 + sideways[1] ** 2) / STANDARD_GRAVITY
        )
        columns["density"].append(float(core.density_at(q, qi, m[2], state[L.ALTITUDE])))
        columns["mach"].append(mach)
        columns["drag_area"].append(jumper + area if qi[L.QI_OPEN] > 0 else jumper)
        columns["inflation"].append(area / total if total else 0.0)
        columns["phase"].append(phase)
        for name, i in (("east", L.EAST), ("north", L.NORTH), ("east_speed", L.EAST_SPEED)):
            columns[name].append(float(state[i]))
        columns["north_speed"].append(float(state[L.NORTH_SPEED]))


def _segment_maxima(
    jump: _Jump,
    ts: list[float],
    ys: list[Any],
    state_at: Callable[[float], NDArray[np.float64]],
    peak: tuple[float, float] | None,
    best_mach: tuple[float, float],
) -> tuple[tuple[float, float] | None, tuple[float, float]]:
    """The peak deceleration (once a canopy is out) and the highest Mach number, with this segment's."""

    def deceleration(when: float) -> float:
        return -float(jump.derivative(when, state_at(when))[L.DOWNWARD_SPEED])

    def mach(when: float) -> float:
        return jump.mach(state_at(when))

    def window(values: list[float]) -> tuple[float, float]:
        k = int(np.argmax(values))
        return ts[max(k - 1, 0)], ts[min(k + 1, len(ts) - 1)]

    if jump.m[1][L.QI_OPEN] > 0:
        candidate = _maximum(deceleration, *window([deceleration(when) for when in ts]))
        if peak is None or candidate[1] > peak[1]:
            peak = candidate
    candidate = _maximum(mach, *window([jump.mach(np.asarray(s)) for s in ys]))
    if candidate[1] > best_mach[1]:
        best_mach = candidate
    return peak, best_mach


def _positions(jump: _Jump, columns: dict[str, list[Any]], first: Any, landed: bool) -> dict[str, Any]:
    """The summary's horizontal numbers from the solution, as the core computes them."""
    east, north = columns["east"][-1], columns["north"][-1]
    exit_east, exit_north = jump.scenario.exit_position
    opening = None if first is None else (first.east, first.north)
    wind_east, wind_north = jump.scenario.wind.at(columns["altitude"][-1])
    airspeed = math.sqrt(
        (columns["east_speed"][-1] - wind_east) ** 2
        + (columns["north_speed"][-1] - wind_north) ** 2
        + columns["speed"][-1] ** 2
    )
    return {
        "final_east": east,
        "final_north": north,
        "opening_east": opening[0] if opening else None,
        "opening_north": opening[1] if opening else None,
        "landing_east": east if landed else None,
        "landing_north": north if landed else None,
        "freefall_drift": math.hypot(*(np.subtract(opening or (east, north), (exit_east, exit_north)))),
        "canopy_drift": math.hypot(east - opening[0], north - opening[1]) if opening else None,
        "landing_ground_speed": math.hypot(columns["east_speed"][-1], columns["north_speed"][-1])
        if landed
        else None,
        "landing_vertical_speed": columns["speed"][-1] if landed else None,
        "landing_airspeed": airspeed if landed else None,
    }


def _result(
    jump: _Jump,
    columns: dict[str, list[Any]],
    hits: list[EventHit],
    peak: tuple[float, float] | None,
    best_mach: tuple[float, float],
    status: str,
    dt: float,
) -> JumpResult:
    scenario = jump.scenario
    deployments = [
        Deployment(scenario.canopies[int(d[L.D_CANOPY])], *(float(v) for v in d[1:]))
        for d in jump.deploys[: int(jump.book[L.B_DEPLOYS])]
    ]
    hits += [
        EventHit("deploy", float(h[L.H_TIME]), tuple(h[L.H_STATE : L.H_STATE + jump.n].tolist()))
        for h in jump.hits[: int(jump.book[L.B_HITS])]
    ]
    hits.sort(key=lambda e: e.time)
    time, altitude, speed = columns["time"], columns["altitude"], columns["speed"]
    candidates = list(zip(speed, time, altitude, strict=True))
    candidates += [(e.state[1], e.time, e.state[0]) for e in hits if e.name == "max_speed"]
    max_speed, max_speed_time, max_speed_altitude = max(candidates)
    first = next((d for d in deployments if d.canopy.name == "main"), deployments[0] if deployments else None)
    landed = status == "landed"
    final_time, final_altitude, final_speed = time[-1], altitude[-1], speed[-1]
    mach1 = [e for e in hits if e.name == "mach1"]
    supersonic, since = 0.0, (0.0 if columns["mach"][0] > 1.0 else None)
    for hit in mach1:
        if since is None:
            since = hit.time
        else:
            supersonic += hit.time - since
            since = None
    if since is not None and columns["mach"][-1] > 1.0:
        supersonic += final_time - since
    summary = Summary(
        max_speed=max_speed,
        max_speed_time=max_speed_time,
        max_speed_altitude=max_speed_altitude,
        deploy_time=first.time if first else None,
        deploy_altitude=first.altitude if first else None,
        deploy_speed=first.speed if first else None,
        peak_deceleration_g=peak[1] / STANDARD_GRAVITY if peak else None,
        peak_deceleration_time=peak[0] if peak else None,
        impact_speed=final_speed if landed else None,
        landing_time=final_time if landed else None,
        freefall_time=first.time if first else final_time,
        canopy_time=(final_time - first.time) if (first and landed) else None,
        final_time=final_time,
        final_altitude=final_altitude,
        final_speed=final_speed,
        status=status,
        max_mach=best_mach[1],
        max_mach_time=best_mach[0],
        mach1_time=mach1[0].time if mach1 else None,
        mach1_altitude=mach1[0].state[0] if mach1 else None,
        supersonic_time=supersonic,
        ground_altitude=scenario.ground_altitude,
        **_positions(jump, columns, first, landed),
    )
    if not all(math.isfinite(v) for v in (max_speed, final_speed, final_altitude)):
        raise IntegrationError("the DOP853 solution became non-finite")
    return JumpResult(
        scenario=scenario,
        method="dop853",
        dt=dt,
        **{name: np.asarray(values) for name, values in columns.items()},
        events=hits,
        deployments=deployments,
        summary=summary,
    )
