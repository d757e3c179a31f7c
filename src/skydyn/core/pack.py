"""Scenarios to flat arrays: what the core reads.

Each model describes itself (``core_model()``: an atmosphere's kind, limits and table, a
gravity model's coefficients, a trigger's or an inflation law's numbers), exactly as the
model computes them, so the core starts from the model's own floats. A model with no
formula in the core (a :class:`~skydyn.models.triggers.CallableTrigger`, an atmosphere class of
one's own) is packed as ``PYTHON_MODEL``; :func:`compilable` tells such jumps apart, and
they run on the interpreted core. :func:`skydyn.core.cells.density_cells` builds the verified cubic
interpolant of ``density="interpolated"`` (:mod:`skydyn.core.cells`).

This module needs numpy only.
"""

from __future__ import annotations

import contextlib
import math
import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..models.aerodynamics import MachTable
from ..models.atmosphere import AirModel, Atmosphere
from ..models.flight import pattern_entry
from ..models.polar import steady_glide
from . import layout as L
from .cells import cached_cells

__all__ = ["CompiledBatch", "compilable", "compile_scenarios"]


#: A trigger or inflation law that does not describe itself is called from Python.
_PYTHON_TRIGGER = (L.PYTHON_MODEL, 0.0, 0.0)
_PYTHON_INFLATION = (L.PYTHON_MODEL, 0.0, 0.0, 0.0)


def trigger_model(trigger: Any) -> tuple[int, float, float]:
    """(kind, a, b) of a deployment trigger for the core."""
    describe = getattr(trigger, "core_model", None)
    return describe() if describe is not None else _PYTHON_TRIGGER


def inflation_model(inflation: Any) -> tuple[int, float, float, float]:
    """(kind, a, b, start) of an inflation law for the core."""
    describe = getattr(inflation, "core_model", None)
    return describe() if describe is not None else _PYTHON_INFLATION


def gravity_model(gravity: Any) -> tuple[int, float, float, float]:
    """(kind, a, b, c) of a gravity model (or a constant [m/s^2]) for the core."""
    describe = getattr(gravity, "core_model", None)
    if describe is not None:
        return describe()
    if callable(gravity):
        return L.PYTHON_MODEL, 0.0, 0.0, 0.0
    return L.GRAVITY_CONSTANT, float(gravity), 0.0, 0.0


def compilable(scenario: Any) -> bool:
    """Whether the compiled core can simulate ``scenario`` (else the interpreted core does).

    Every model skydyn ships describes itself to the core, except a
    :class:`~skydyn.models.triggers.CallableTrigger` (a Python function); models of one's own (an
    atmosphere with its own formulas, a gravity model, a trigger or inflation law class)
    are called from Python.
    """
    if _cached_air_model(scenario.air).kind == L.PYTHON_MODEL:
        return False
    if gravity_model(scenario.gravity)[0] == L.PYTHON_MODEL:
        return False
    return all(
        trigger_model(c.trigger)[0] != L.PYTHON_MODEL and inflation_model(c.inflation)[0] != L.PYTHON_MODEL
        for c in scenario.canopies
    )


@dataclass
class CompiledBatch:
    """A batch of scenarios as the core's arrays (see :mod:`skydyn.core.layout`)."""

    jump_f: NDArray[np.float64]
    jump_i: NDArray[np.int64]
    canopy_f: NDArray[np.float64]
    canopy_i: NDArray[np.int64]
    air_f: NDArray[np.float64]
    air_i: NDArray[np.int64]
    rows: NDArray[np.float64]
    breakpoints: NDArray[np.float64]
    mach: NDArray[np.float64]
    pieces: NDArray[np.float64]
    cells: NDArray[np.float64]
    winds: NDArray[np.float64]

    def arrays(self) -> tuple[NDArray[Any], ...]:
        """The arrays in the core's argument order."""
        return (
            self.jump_f,
            self.jump_i,
            self.canopy_f,
            self.canopy_i,
            self.air_f,
            self.air_i,
            self.rows,
            self.breakpoints,
            self.mach,
            self.pieces,
            self.cells,
            self.winds,
        )

    def __len__(self) -> int:
        return int(self.jump_f.shape[0])


#: The core numbers of atmosphere objects already packed (models are immutable), by object.
_AIR_MODELS: weakref.WeakKeyDictionary[Atmosphere, AirModel] = weakref.WeakKeyDictionary()


def _cached_air_model(air: Atmosphere) -> AirModel:
    try:
        return _AIR_MODELS[air]
    except (KeyError, TypeError):
        pass
    model = air.core_model()
    with contextlib.suppress(TypeError):  # an object that takes no weak reference is not remembered
        _AIR_MODELS[air] = model
    return model


class _Pool:
    """Atmospheres and Mach tables of a batch, each stored once however many jumps share it."""

    def __init__(self) -> None:
        self.air_f: list[list[float]] = []
        self.air_i: list[list[int]] = []
        self.rows: list[list[float]] = []
        self.breakpoints: list[float] = []
        self.mach: list[tuple[float, float]] = []
        self.winds: list[tuple[float, float, float]] = []
        self._wind_index: dict[Any, int] = {}
        self._air_index: dict[Any, int] = {}
        self.keys: list[Any] = []
        self._air_by_id: dict[int, tuple[Atmosphere, int]] = {}
        self._mach_index: dict[Any, int] = {}

    def air(self, air: Atmosphere) -> int:
        """The pool row of an atmosphere (its hot- or cold-day offset is a per-jump number)."""
        cached = self._air_by_id.get(id(air))
        if cached is not None and cached[0] is air:
            return cached[1]
        model = _cached_air_model(air)
        # A model called from Python is its own entry: its numbers do not say what it computes.
        sound_factor = air.gamma * model.gas_constant  # as the speed of sound is computed
        key = (
            model._replace(temperature_offset=0.0),
            sound_factor,
            id(air) if model.kind == L.PYTHON_MODEL else None,
        )
        index = self._air_index.get(key)
        if index is None:
            index = len(self.air_f)
            self._air_index[key] = index
            self.keys.append(key)
            self.air_f.append([*model.limits, model.gas_constant, sound_factor, model.density])
            self.air_i.append(
                [model.kind, len(self.rows), len(model.rows), len(self.breakpoints), len(model.breakpoints)]
            )
            self.rows.extend(list(row) for row in model.rows)
            self.breakpoints.extend(model.breakpoints)
        self._air_by_id[id(air)] = (air, index)
        return index

    def wind(self, wind: Any) -> tuple[int, int]:
        """(start, count) of a wind profile's levels in the pool (none for a calm wind)."""
        if wind.is_calm:
            return 0, 0
        key = (wind.altitudes, wind.east, wind.north)
        start = self._wind_index.get(key)
        if start is None:
            start = len(self.winds)
            self._wind_index[key] = start
            self.winds.extend(zip(wind.altitudes, wind.east, wind.north, strict=True))
        return start, len(wind.altitudes)

    def schedule(self, rows: tuple[tuple[float, float], ...]) -> tuple[int, int]:
        """(start, count) of a drag schedule's (time or height, factor) rows in the table pool."""
        start = self._mach_index.get(("schedule", rows))
        if start is None:
            start = len(self.mach)
            self._mach_index[("schedule", rows)] = start
            self.mach.extend(rows)
        return start, len(rows)

    def mach_table(self, table: MachTable) -> tuple[int, int]:
        """(start, count) of a Mach table's rows in the pool."""
        key = (table.mach, table.drag_coefficient)
        start = self._mach_index.get(key)
        if start is None:
            start = len(self.mach)
            self._mach_index[key] = start
            self.mach.extend(zip(table.mach, table.drag_coefficient, strict=True))
        return start, len(table.mach)


def _per_jump(value: float | Sequence[float] | NDArray[np.float64], n: int) -> NDArray[np.float64]:
    """One value a jump: ``value`` repeated, or as given."""
    if isinstance(value, int | float):
        return np.full(n, float(value))
    return np.broadcast_to(np.asarray(value, dtype=float), (n,))


def compile_scenarios(
    scenarios: Sequence[Any],
    dt: float | Sequence[float] | NDArray[np.float64],
    t_max: float | Sequence[float] | NDArray[np.float64],
    density: str = "exact",
    record: bool = False,
) -> CompiledBatch:
    """The core's arrays for ``scenarios`` (:class:`skydyn.Scenario`).

    Parameters
    ----------
    scenarios : sequence of Scenario
        The jumps.
    dt, t_max : float or sequence of float
        RK4 step [s] and time limit [s], one for all or one per jump (already validated).
    density : {"exact", "interpolated"}
        The atmosphere's density formula itself, or cubic cells fitted to it
        (:func:`skydyn.core.cells.density_cells`), built once per atmosphere and temperature
        offset of the batch over the altitudes its jumps span.
    record : bool
        Series mode: the core records each jump's output points, events and deployments.
    """
    n = len(scenarios)
    dts, t_maxes = _per_jump(dt, n), _per_jump(t_max, n)
    width = max((len(s.canopies) for s in scenarios), default=0) or 1
    jump_f = np.zeros((n, L.N_JF))
    jump_i = np.zeros((n, L.N_JI), dtype=np.int64)
    canopy_f = np.zeros((n, width, L.N_CF))
    canopy_i = np.zeros((n, width, L.N_CI), dtype=np.int64)
    pool = _Pool()
    spans: dict[tuple[int, float], list[Any]] = {}  # (atmosphere, offset) -> [model, jumps]
    for j, scenario in enumerate(scenarios):
        _pack_jump(scenario, jump_f[j], jump_i[j], pool)
        jump_f[j, L.JF_DT] = dts[j]
        jump_f[j, L.JF_T_MAX] = t_maxes[j]
        jump_i[j, L.JI_RECORD] = 1 if record else 0
        _pack_canopies(scenario.canopies, canopy_f[j], canopy_i[j])
        if density == "interpolated":
            key = (int(jump_i[j, L.JI_AIR]), float(jump_f[j, L.JF_TEMPERATURE_OFFSET]))
            spans.setdefault(key, [scenario.air, []])[1].append(j)
    pieces, cells = _pack_cells(spans, pool, jump_i)
    return CompiledBatch(
        jump_f,
        jump_i,
        canopy_f,
        canopy_i,
        np.asarray(pool.air_f, dtype=float).reshape(-1, L.N_AF),
        np.asarray(pool.air_i, dtype=np.int64).reshape(-1, L.N_AI),
        np.asarray(pool.rows, dtype=float).reshape(-1, L.N_ROW),
        np.asarray(pool.breakpoints, dtype=float),
        np.asarray(pool.mach, dtype=float).reshape(-1, 2),
        pieces,
        cells,
        np.asarray(pool.winds, dtype=float).reshape(-1, L.N_W),
    )


def _pack_jump(scenario: Any, jf: NDArray[np.float64], ji: NDArray[np.int64], pool: _Pool) -> None:
    """A jump's own numbers: mass, heights, drag, gravity, air (into the pool), canopies' count."""
    jumper = scenario.jumper
    kind, jf[L.JF_GRAVITY_A], jf[L.JF_GRAVITY_B], jf[L.JF_GRAVITY_C] = gravity_model(scenario.gravity)
    jf[L.JF_MASS] = jumper.mass
    jf[L.JF_EXIT_ALTITUDE] = scenario.exit_altitude
    jf[L.JF_EXIT_SPEED] = scenario.exit_speed
    jf[L.JF_GROUND] = scenario.ground_altitude
    jf[L.JF_JUMPER_DRAG_AREA] = jumper.drag_area
    jf[L.JF_JUMPER_AREA] = jumper.area
    jf[L.JF_TEMPERATURE_OFFSET] = _cached_air_model(scenario.air).temperature_offset
    jf[L.JF_CANOPY_TOTAL] = float(np.sum([c.drag_area for c in scenario.canopies]))
    ji[L.JI_AIR] = pool.air(scenario.air)
    ji[L.JI_DENSITY_TABLE] = -1
    ji[L.JI_GRAVITY] = kind
    if isinstance(jumper.drag_coefficient, MachTable):
        ji[L.JI_MACH_START], ji[L.JI_MACH_COUNT] = pool.mach_table(jumper.drag_coefficient)
    ji[L.JI_CANOPIES] = len(scenario.canopies)
    names = [c.name for c in scenario.canopies]
    ji[L.JI_MAIN] = names.index("main") if "main" in names else -1
    _pack_horizontal(scenario, jf, ji, pool)
    schedule = jumper.drag_schedule
    if schedule is not None:
        kinds = {
            ("time", "linear"): L.SCHEDULE_TIME_LINEAR,
            ("time", "step"): L.SCHEDULE_TIME_STEP,
            ("height", "linear"): L.SCHEDULE_HEIGHT_LINEAR,
            ("height", "step"): L.SCHEDULE_HEIGHT_STEP,
            ("speed", "linear"): L.SCHEDULE_SPEED_LINEAR,
            ("speed", "step"): L.SCHEDULE_SPEED_STEP,
        }
        ji[L.JI_SCHEDULE] = kinds[(schedule.by, schedule.transition)]
        rows = tuple((x, area / jumper.drag_area) for x, area in schedule.rows)
        ji[L.JI_SCHEDULE_START], ji[L.JI_SCHEDULE_COUNT] = pool.schedule(rows)


def _pack_horizontal(scenario: Any, jf: NDArray[np.float64], ji: NDArray[np.int64], pool: _Pool) -> None:
    """The horizontal numbers: exit position and ground velocity, wind, lift and steering."""
    jumper, steering, aircraft = scenario.jumper, scenario.steering, scenario.aircraft
    jf[L.JF_EXIT_EAST], jf[L.JF_EXIT_NORTH] = scenario.exit_position
    jf[L.JF_HORIZONTAL_DRAG_RATIO] = jumper.horizontal_drag_ratio
    jf[L.JF_JUMPER_LIFT_AREA] = jumper.lift_area
    if not scenario.horizontal:
        return
    ji[L.JI_HORIZONTAL] = 1
    ji[L.JI_WIND_START], ji[L.JI_WIND_COUNT] = pool.wind(scenario.wind)
    east, north = aircraft.velocity()
    wind_east, wind_north = scenario.wind.at(scenario.exit_altitude)
    jf[L.JF_EXIT_EAST_SPEED], jf[L.JF_EXIT_NORTH_SPEED] = east + wind_east, north + wind_north
    freefall = steering.freefall_heading if steering.freefall_heading is not None else aircraft.heading
    jf[L.JF_FREEFALL_HEADING] = math.radians(freefall)
    for k, (height, heading) in enumerate(steering.freefall_turns):  # the layout's pairs follow each other
        jf[L.JF_FREEFALL_TURN_2 + 2 * k], jf[L.JF_FREEFALL_HEADING_2 + 2 * k] = height, math.radians(heading)
    jf[L.JF_HEADING] = math.radians(steering.heading)
    jf[L.JF_TARGET_EAST], jf[L.JF_TARGET_NORTH] = scenario.landing_target
    jf[L.JF_DOWNWIND_HEIGHT] = steering.downwind_height
    jf[L.JF_BASE_HEIGHT] = steering.base_height
    jf[L.JF_FINAL_HEIGHT] = steering.final_height
    jf[L.JF_BANK] = math.radians(steering.bank)
    jf[L.JF_HAND] = 1.0 if steering.hand == "left" else -1.0
    ji[L.JI_STEERING] = L.STEERING_NAMES.index(steering.mode)
    jf[L.JF_ENTRY_EAST], jf[L.JF_ENTRY_NORTH] = _pattern_entry(scenario)


def _pattern_entry(scenario: Any) -> tuple[float, float]:
    """The pattern's downwind-leg start for the first gliding canopy's steady glide near the ground."""
    flying = [c for c in scenario.canopies if c.lift_area > 0.0]
    if scenario.steering.mode != "pattern" or not flying:
        return scenario.landing_target
    canopy = flying[0]
    ground = scenario.ground_altitude
    density = float(scenario.air.density(ground + scenario.steering.downwind_height / 2))
    weight = scenario.jumper.mass * scenario.gravity_at(ground)
    glide = steady_glide(weight, density, canopy.lift_area, canopy.drag_area)
    return pattern_entry(
        scenario.landing_target,
        scenario.steering,
        scenario.wind.at,
        ground,
        glide.forward_speed,
        glide.sink_rate,
        scenario.steering.heading,
    )


def _pack_canopies(
    canopies: Sequence[Any], canopy_f: NDArray[np.float64], canopy_i: NDArray[np.int64]
) -> None:
    """Each canopy's drag area, line stretch, trigger, inflation law and the canopy it releases."""
    names = [c.name for c in canopies]
    for c, canopy in enumerate(canopies):
        row = canopy_f[c]
        row[L.CF_DRAG_AREA] = canopy.drag_area
        row[L.CF_LINE_STRETCH] = canopy.line_stretch_time
        trigger_kind, row[L.CF_TRIGGER_A], row[L.CF_TRIGGER_B] = trigger_model(canopy.trigger)
        inflation_kind, *numbers = inflation_model(canopy.inflation)
        row[L.CF_INFLATION_A], row[L.CF_INFLATION_B], row[L.CF_INFLATION_START] = numbers
        stages = getattr(canopy.inflation, "core_stages", None)  # a staged law's CF_FILL_* columns
        if stages is not None:
            row[L.CF_FILL_DISTANCE : L.CF_DENSITY_EXPONENT + 1] = stages()
        canopy_i[c, L.CI_TRIGGER] = trigger_kind
        canopy_i[c, L.CI_INFLATION] = inflation_kind
        canopy_i[c, L.CI_RELEASES] = names.index(canopy.releases) if canopy.releases is not None else -1
        row[L.CF_LIFT_AREA] = canopy.lift_area
        row[L.CF_STALL_DRAG_AREA] = canopy.stall_drag_coefficient * canopy.area if canopy.lift_area else 0.0
        canopy_i[c, L.CI_FLIES] = 1 if canopy.includes_pilot else 0


def _pack_cells(
    spans: dict[tuple[int, float], list[Any]], pool: _Pool, jump_i: NDArray[np.int64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The interpolated density's pieces and cells of every (atmosphere, offset) of the batch."""
    all_pieces: list[NDArray[np.float64]] = []
    all_cells: list[NDArray[np.float64]] = []
    rows_so_far = cells_so_far = 0
    for (air_index, offset), (model, jumps) in spans.items():
        pieces, cells = cached_cells(pool.keys[air_index], offset, model)
        covered = pieces[:, L.P_FIRST_CELL] >= 0.0
        pieces[covered, L.P_FIRST_CELL] += cells_so_far
        jump_i[jumps, L.JI_DENSITY_TABLE] = rows_so_far
        all_pieces.append(pieces)
        all_cells.append(cells)
        rows_so_far += len(pieces)
        cells_so_far += len(cells)
    return (
        np.concatenate(all_pieces) if all_pieces else np.zeros((0, L.N_P)),
        np.concatenate(all_cells) if all_cells else np.zeros((0, 4)),
    )
