"""One jump with some fields varied per sample, packed straight into the core's arrays.

A Monte Carlo block or a sweep varies a few fields of one base jump. Building a ``JumpSpec``, a
``Scenario`` and its models for every sample costs about 0.1 ms of Python under the GIL — more
than the core takes to run an interpolated jump. Instead the base jump is packed once, its rows
repeated, and each varied field's column written as a whole array, by the formula its model uses
(``Jumper.drag_area = cd * area``, a terminal speed's ``CdA = 2 m g / (rho v^2)``,
``Canopy.drag_area = drag_coefficient * area``, heights above ground plus the ground's elevation),
so that every number is the one the objects would pack: tests compare the two to the bit.

Only fields whose columns are plain functions of their own value are packed this way
(:data:`DIRECT_FIELDS`), and only where the base jump keeps them so (a mass with a wing loading
also sets the canopy's size; a drag coefficient with the human Mach table scales a table).
Otherwise :func:`pack_varied` returns None and the caller builds objects.

Validity without objects: each varied field's valid range and the altitude orderings (ground <
opening <= exit) are intervals, linear orderings or monotone in each varied value, so if every
corner of the box of drawn values is a valid jump, every sample is. The corners are built and
checked as objects (at most 2^:data:`MAX_CORNER_FIELDS` of them); a failing corner sends the batch
back to the object path, whose message names the first invalid sample.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..checks import ParameterError
from ..constants import STANDARD_GRAVITY
from ..core import layout as L
from ..core.pack import CompiledBatch, compile_scenarios
from ..models.bodies import SEA_LEVEL_DENSITY

__all__ = ["DIRECT_FIELDS", "chunk", "pack_varied"]

#: The fields a batch can vary without building per-sample objects.
DIRECT_FIELDS = frozenset(
    {
        "mass",
        "terminal_speed",
        "exit_altitude",
        "deploy_altitude",
        "vertical_exit_speed",
        "canopy_area",
        "canopy_cd",
        "drag_area",
        "cd",
        "area",
        "temperature_offset",
    }
)
#: The most varied fields whose corners are checked as objects (2^6 = 64 scenarios).
MAX_CORNER_FIELDS = 6


def _direct(probe: Any, names: set[str], density: str) -> bool:
    """Whether, in the jump ``probe`` (the base with the first sample's values), every varied
    field sets only its own columns."""
    by_terminal_speed = probe.terminal_speed is not None
    if "mass" in names and (
        probe.wing_loading is not None or (by_terminal_speed and probe.mach_drag != "none")
    ):
        return False
    if names & {"drag_area", "cd", "area", "terminal_speed"} and probe.mach_drag != "none":
        return False
    if names & {"drag_area", "cd", "area"} and by_terminal_speed:
        return False
    if names & {"cd", "area"} and probe.drag_area is not None:
        return False
    if names & {"canopy_area", "canopy_cd"} and (
        not probe.canopy or probe.wing_loading is not None or probe.main_malfunction != "none"
    ):
        return False  # a malfunction scales the main's drag by a formula of its own
    if "canopy_area" in names and probe.inflation == "filling":
        return False  # the canopy's size sets its filling distances too
    if "deploy_altitude" in names and not probe.canopy:
        return False
    return "temperature_offset" not in names or (
        probe.atmosphere in ("us1976", "nasa-glenn") and density == "exact"
    )


def _corners(base: Any, columns: Mapping[str, NDArray[np.float64]]) -> list[Any]:
    """The scenarios at the corners of the box of drawn values (raises for an invalid one)."""
    ranges = [(float(np.min(v)), float(np.max(v))) for v in columns.values()]
    return [
        base.replace(**dict(zip(columns, corner, strict=True))).to_scenario()
        for corner in itertools.product(*ranges)
    ]


def pack_varied(
    base: Any,
    columns: Mapping[str, NDArray[np.float64]],
    density: str = "exact",
) -> CompiledBatch | None:
    """The core's arrays for ``base.replace(**sample)`` for every sample of ``columns``, or None.

    Parameters
    ----------
    base : JumpSpec
        The jump every sample varies.
    columns : mapping of field name to array, shape (n,)
        The varied fields' values [SI], one entry per sample.
    density : {"exact", "interpolated"}
        As :func:`skydyn.engine.simulate_table`.

    Returns
    -------
    CompiledBatch or None
        None when a field is not in :data:`DIRECT_FIELDS`, the base jump makes a field's effect
        wider, or a corner of the drawn values is not a valid jump: build objects then.
    """
    names = set(columns)
    if not names or not names <= DIRECT_FIELDS or len(names) > MAX_CORNER_FIELDS:
        return None
    values = {name: np.asarray(column, dtype=float) for name, column in columns.items()}
    n = len(next(iter(values.values())))
    if n == 0 or any(len(v) != n for v in values.values()):
        return None
    probe = base.replace(**{name: float(v[0]) for name, v in values.items()})
    if not _direct(probe, names, density):
        return None
    try:
        corners = _corners(base, values)
    except (ParameterError, ValueError, OSError):
        return None
    template = compile_scenarios(corners, probe.dt, probe.t_max, density)
    batch = _repeated(template, n)
    _write(batch, probe, values)
    return batch


def chunk(batch: CompiledBatch, start: int, stop: int) -> CompiledBatch:
    """Jumps ``start`` to ``stop`` of a packed batch (views, sharing its pools)."""
    return CompiledBatch(
        batch.jump_f[start:stop],
        batch.jump_i[start:stop],
        batch.canopy_f[start:stop],
        batch.canopy_i[start:stop],
        batch.air_f,
        batch.air_i,
        batch.rows,
        batch.breakpoints,
        batch.mach,
        batch.pieces,
        batch.cells,
        batch.winds,
    )


def _repeated(template: CompiledBatch, n: int) -> CompiledBatch:
    """``n`` copies of the template's first jump, sharing its pools."""
    return CompiledBatch(
        np.repeat(template.jump_f[:1], n, axis=0),
        np.repeat(template.jump_i[:1], n, axis=0),
        np.repeat(template.canopy_f[:1], n, axis=0),
        np.repeat(template.canopy_i[:1], n, axis=0),
        template.air_f,
        template.air_i,
        template.rows,
        template.breakpoints,
        template.mach,
        template.pieces,
        template.cells,
        template.winds,
    )


def _write(batch: CompiledBatch, probe: Any, values: Mapping[str, NDArray[np.float64]]) -> None:
    """Write the varied fields' columns, by the formulas the models use."""
    jump_f, canopy_f = batch.jump_f, batch.canopy_f
    ground = probe.ground_altitude if probe.altitude_reference == "agl" else None

    def msl(altitude: NDArray[np.float64]) -> NDArray[np.float64]:
        return altitude + ground if ground is not None else altitude

    if "mass" in values:
        jump_f[:, L.JF_MASS] = values["mass"]
    if "exit_altitude" in values:
        jump_f[:, L.JF_EXIT_ALTITUDE] = msl(values["exit_altitude"])
    if "vertical_exit_speed" in values:
        jump_f[:, L.JF_EXIT_SPEED] = values["vertical_exit_speed"]
    if "temperature_offset" in values:
        jump_f[:, L.JF_TEMPERATURE_OFFSET] = values["temperature_offset"]
    if probe.terminal_speed is not None and values.keys() & {"mass", "terminal_speed"}:
        # Jumper.from_terminal_speed: CdA = 2 m g / (rho v^2) at sea level, C_D 1 on it.
        mass = values.get("mass", np.full(len(jump_f), float(probe.mass)))
        speed = values.get("terminal_speed", np.full(len(jump_f), float(probe.terminal_speed)))
        # v**2 as Python computes it (C's pow), which is not always numpy's v*v to the last bit.
        squared = np.fromiter((v**2 for v in speed.tolist()), float, len(speed))
        drag_area = 2.0 * mass * STANDARD_GRAVITY / (SEA_LEVEL_DENSITY * squared)
        jump_f[:, L.JF_JUMPER_DRAG_AREA] = 1.0 * drag_area
        jump_f[:, L.JF_JUMPER_AREA] = drag_area
    elif "drag_area" in values:  # Jumper.from_drag_area: C_D 1 on the drag area
        jump_f[:, L.JF_JUMPER_DRAG_AREA] = 1.0 * values["drag_area"]
        jump_f[:, L.JF_JUMPER_AREA] = values["drag_area"]
    elif values.keys() & {"cd", "area"}:
        cd = values.get("cd", np.full(len(jump_f), float(probe.cd)))
        area = values.get("area", np.full(len(jump_f), float(probe.area)))
        jump_f[:, L.JF_JUMPER_DRAG_AREA] = cd * area
        jump_f[:, L.JF_JUMPER_AREA] = area
    main = int(batch.jump_i[0, L.JI_MAIN])
    if "deploy_altitude" in values:
        canopy_f[:, main, L.CF_TRIGGER_A] = msl(values["deploy_altitude"])
    if values.keys() & {"canopy_area", "canopy_cd"}:
        area = values.get("canopy_area", np.full(len(jump_f), float(probe.canopy_area)))
        cd = values.get("canopy_cd", np.full(len(jump_f), float(probe.canopy_cd)))
        canopy_f[:, main, L.CF_DRAG_AREA] = cd * area
        count = int(batch.jump_i[0, L.JI_CANOPIES])
        total = canopy_f[:, 0, L.CF_DRAG_AREA].copy()
        for c in range(1, count):  # summed in the canopies' order, as numpy sums a short list
            total += canopy_f[:, c, L.CF_DRAG_AREA]
        jump_f[:, L.JF_CANOPY_TOTAL] = total
