"""Parameter sweeps: one jump varied over a grid of values of any numeric parameters.

>>> from skydyn.spec import JumpSpec
>>> result = run_sweep(JumpSpec(atmosphere="nasa-glenn"), {"canopy_area": [15.0, 33.0]})
>>> [round(case.summary.impact_speed, 2) for case in result.cases]
[7.43, 5.05]
"""

from __future__ import annotations

import csv
import io
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..checks import ParameterError
from ..io.files import atomic_write
from ..results import Summary
from ..spec import FIELDS, JumpSpec

__all__ = ["METRICS", "SweepCase", "SweepResult", "grid", "run_sweep"]

#: Summary quantities tabulated for each case, with their dimension and label.
METRICS: dict[str, tuple[str, str]] = {
    "max_speed": ("speed", "max speed"),
    "deploy_speed": ("speed", "deployment speed"),
    "peak_deceleration_g": ("acceleration_g", "peak opening deceleration"),
    "impact_speed": ("speed", "impact speed"),
    "freefall_time": ("time", "freefall time"),
    "landing_time": ("time", "landing time"),
}

#: The largest grid a sweep accepts.
MAX_CASES = 1_000_000


@dataclass(frozen=True)
class SweepCase:
    """One point of the grid: the values varied [SI] and the jump's summary."""

    values: dict[str, float]
    spec: JumpSpec
    summary: Summary


@dataclass(frozen=True)
class SweepResult:
    """Every case of a sweep, in grid order (the last parameter varies fastest)."""

    parameters: list[str]
    cases: list[SweepCase]

    def rows(self) -> list[dict[str, Any]]:
        """One dict per case: the varied values, then the metrics and the status (SI)."""
        return [
            {**case.values, **{m: getattr(case.summary, m) for m in METRICS}, "status": case.summary.status}
            for case in self.cases
        ]

    def csv_text(self) -> str:
        """The table as CSV with units in the header (SI)."""
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        header = [f"{p} [{_si_unit(p)}]" for p in self.parameters]
        header += [f"{m} [{'g' if d == 'acceleration_g' else _UNIT[d]}]" for m, (d, _) in METRICS.items()]
        writer.writerow([*header, "status"])
        for row in self.rows():
            writer.writerow(
                ["" if row[k] is None else repr(row[k]) if k != "status" else row[k] for k in row]
            )
        return buffer.getvalue()

    def to_csv(self, path: str | Path) -> Path:
        """Write :meth:`csv_text` atomically."""
        return atomic_write(path, self.csv_text())

    def table(self, system: str = "si", markdown: bool = False, width: int | None = None) -> str:
        """The table as aligned text or Markdown, in ``system`` units.

        The text keeps within ``width`` columns (by default the terminal's, 80 when it is not
        known): the metrics' headers wrap onto short lines above their units, and a grid too wide
        for that is printed in blocks of columns, each led by the varied parameters.
        """
        from ..io.units import convert_si, unit_label

        def unit_of(dimension: str) -> str:
            return "g" if dimension == "acceleration_g" else unit_label(dimension, system)

        def label(name: str, dimension: str) -> str:
            unit = unit_of(dimension)
            return f"{name} [{unit}]" if unit else name

        def cell(value: Any, dimension: str) -> str:
            if value is None:
                return "—"
            if dimension == "acceleration_g":
                return f"{value:.2f}"
            shown = convert_si(value, dimension, system)
            return f"{shown:.2f}" if dimension in {"speed", "time"} else f"{shown:.6g}"

        dims = {p: FIELDS[p].dimension or "dimensionless" for p in self.parameters}
        body = [
            [cell(case.values[p], dims[p]) for p in self.parameters]
            + [cell(getattr(case.summary, m), d) for m, (d, _) in METRICS.items()]
            + [case.summary.status]
            for case in self.cases
        ]
        if markdown:
            header = [label(p, dims[p]) for p in self.parameters]
            header += [label(m, d) for m, (d, _) in METRICS.items()] + ["status"]
            lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
            return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in body]) + "\n"
        heads = [[label(p, dims[p])] for p in self.parameters]
        heads += [[_SHORT[m], f"[{unit_of(d)}]"] for m, (d, _) in METRICS.items()] + [["status"]]
        columns = [_column(head, [row[i] for row in body]) for i, head in enumerate(heads)]
        keys, rest = columns[: len(self.parameters)], columns[len(self.parameters) :]
        limit = _terminal_width() if width is None else width
        blocks: list[list[list[str]]] = [[]]
        used = sum(len(c[0]) + 2 for c in keys) - 2
        for column in rest:
            if blocks[-1] and used + 2 + len(column[0]) > limit:
                blocks.append([])
                used = sum(len(c[0]) + 2 for c in keys) - 2
            blocks[-1].append(column)
            used += (2 if used > 0 else 0) + len(column[0])
        return "\n\n".join(_joined([*keys, *block]) for block in blocks)


def _column(head: list[str], cells: list[str]) -> list[str]:
    """A text column, right-aligned: its header's lines (the label wrapped, then the unit), its cells."""
    import textwrap

    label, *unit = head
    width = max([*map(len, cells), *map(len, unit), *map(len, label.split())])
    lines = (textwrap.wrap(label, width) if unit else [label]) + unit
    width = max(width, *map(len, lines))
    return [line.rjust(width) for line in lines] + [c.rjust(width) for c in cells]


def _joined(columns: list[list[str]]) -> str:
    """Columns side by side, their headers aligned at the bottom, two spaces apart."""
    rows = max(len(c) for c in columns)
    padded = [[" " * len(c[0])] * (rows - len(c)) + c for c in columns]
    return "\n".join("  ".join(c[k] for c in padded).rstrip() for k in range(rows))


def _terminal_width() -> int:
    import shutil

    return max(shutil.get_terminal_size((80, 24)).columns, 40)


#: The metrics as the text table's headers name them, above their units.
_SHORT = {
    "max_speed": "max speed",
    "deploy_speed": "deploy speed",
    "peak_deceleration_g": "peak decel",
    "impact_speed": "impact speed",
    "freefall_time": "freefall time",
    "landing_time": "landing time",
}


_UNIT = {"speed": "m/s", "time": "s", "length": "m", "mass": "kg", "area": "m^2"}


def value_label(name: str, value: float, system: str = "si") -> str:
    """A varied value for a person, in ``system``'s units: ``"mass = 190 lb"``."""
    from ..io.units import convert_si, unit_label

    dimension = FIELDS[name].dimension or "dimensionless"
    unit = unit_label(dimension, system)
    shown = f"{float(convert_si(value, dimension, system)):.6g}"
    return f"{name} = {shown} {unit}" if unit else f"{name} = {shown}"


def case_label(values: Mapping[str, float], system: str = "si") -> str:
    """A case's varied values [SI] for a legend, in ``system``'s units: ``"mass = 190 lb, ..."``."""
    return ", ".join(value_label(name, value, system) for name, value in values.items())


def _si_unit(name: str) -> str:
    from ..io.units import DIMENSIONS

    dimension = FIELDS[name].dimension
    return DIMENSIONS[dimension].si_label if dimension else ""


def grid(axes: Mapping[str, Sequence[float]]) -> list[dict[str, float]]:
    """The Cartesian product of the values of each parameter, the last varying fastest."""
    for name, values in axes.items():
        if name not in FIELDS or FIELDS[name].dimension is None:
            raise ParameterError(f"sweep parameter = {name!r} is not a numeric parameter")
        if not values:
            raise ParameterError(f"sweep parameter {name} has no values")
    count = 1
    for values in axes.values():
        count *= len(values)
    if count > MAX_CASES:
        raise ParameterError(f"sweep of {count} cases is outside the valid range [1, {MAX_CASES}]")
    names = list(axes)
    return [dict(zip(names, combination, strict=True)) for combination in itertools.product(*axes.values())]


#: From this many cases on, a sweep runs on the compiled batch engine; below, compiling (or loading the
#: compiled code, ~1 s) would cost more than it saves.
ENGINE_THRESHOLD = 50


def _summaries(specs: Sequence[JumpSpec], progress: bool) -> list[Summary]:
    """Summaries of each jump: on the compiled batch engine for large grids, else one by one."""
    if len(specs) >= ENGINE_THRESHOLD and len({(s.method, s.dt, s.t_max) for s in specs}) == 1:
        from ..engine import simulate_batch

        first = specs[0]
        scenarios = [s.to_scenario() for s in specs]
        return simulate_batch(
            scenarios, method=first.method, dt=first.dt, t_max=first.t_max, progress=progress
        )
    from tqdm import tqdm

    return [
        s.simulate().summary
        for s in tqdm(specs, desc="sweep", unit="jump", disable=not progress, leave=False)
    ]


def _packed(
    base: JumpSpec, axes: Mapping[str, Sequence[float]], points: list[dict[str, float]], progress: bool
) -> SweepResult | None:
    """A large grid of fields the core's arrays take directly, run without building its scenarios."""
    if len(points) < ENGINE_THRESHOLD or base.method != "rk4":
        return None
    from ..engine.batch import simulate_packed_table, summaries
    from ..engine.varied import pack_varied

    columns = {name: np.array([point[name] for point in points], dtype=float) for name in axes}
    batch = pack_varied(base, columns)
    if batch is None:
        return None
    specs = [base.replace(**point) for point in points]
    table = simulate_packed_table(
        batch, lambda k: specs[k].to_scenario(), progress=progress, label="sweep case"
    )
    found = [s for s in summaries(table) if s is not None]
    return SweepResult(list(axes), [SweepCase(p, s, m) for p, s, m in zip(points, specs, found, strict=True)])


def run_sweep(base: JumpSpec, axes: Mapping[str, Sequence[float]], *, progress: bool = False) -> SweepResult:
    """Simulate ``base`` at every point of the grid ``axes`` (parameter name -> SI values).

    Raises
    ------
    skydyn.checks.ParameterError
        For an unknown parameter, an empty list, or a case whose values are out of range
        (the message names the case).
    """
    points = grid(axes)
    packed = _packed(base, axes, points, progress)
    if packed is not None:
        return packed
    specs = []
    for point in points:
        try:
            spec = base.replace(**point)
            spec.to_scenario()  # validate every case before running any
        except ParameterError as error:
            shown = ", ".join(f"{k}={v:g}" for k, v in point.items())
            raise ParameterError(f"sweep case {shown}: {error}") from None
        specs.append(spec)
    summaries = _summaries(specs, progress)
    cases = [SweepCase(p, s, m) for p, s, m in zip(points, specs, summaries, strict=True)]
    return SweepResult(list(axes), cases)
