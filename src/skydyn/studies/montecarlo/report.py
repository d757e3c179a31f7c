"""The result of a Monte Carlo study and its reports: a text table, JSON-ready data, sample files."""

from __future__ import annotations

import csv
import json
import math
import shutil
import textwrap
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from numpy.typing import NDArray

from ...io.files import atomic_open
from ...io.units import DIMENSIONS, convert_si, unit_label
from ...spec import FIELDS, JumpSpec
from ...summary import SUMMARY_FIELDS
from .distributions import Distribution
from .landing import LandingScatter, landing_lines
from .outputs import INPUT, OUTPUTS, SUMMARY_UNITS
from .statistics import Exceedance, Percentile
from .wind_levels import WindLevels

__all__ = ["MonteCarloResult", "counted", "describe", "outcome_label", "outcome_unit", "outcome_value"]

#: The narrowest label column of the text table.
_HEAD = 30


def counted(n: int, noun: str) -> str:
    """``"1 sample"``, ``"2 samples"``."""
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def table_width() -> int:
    """The width text tables are kept within: the terminal's, at least 60 and at most 100 (else 80)."""
    return min(max(shutil.get_terminal_size((80, 24)).columns, 60), 100)


def outcome_unit(name: str, system: str = "si") -> str:
    """The unit outcome ``name`` is printed in (``"mph"``, ``"s"``; ``"g"`` for the deceleration)."""
    dimension = OUTPUTS[name]
    return "g" if dimension is None else unit_label(dimension, system)


def outcome_value(value: Any, name: str, system: str = "si") -> Any:
    """An SI value (or array) of outcome ``name`` in the unit :func:`outcome_unit` names."""
    dimension = OUTPUTS[name]
    return value if dimension is None else convert_si(value, dimension, system)


def outcome_label(name: str, system: str = "si") -> str:
    """An outcome as tables and axes name it, with its unit: ``"impact speed [mph]"``."""
    return f"{SUMMARY_FIELDS[name].label} [{outcome_unit(name, system)}]"


def _exceedance_head(name: str, threshold: float, system: str) -> str:
    return f"P({name} > {outcome_value(threshold, name, system):.6g} {outcome_unit(name, system)})"


def _field_unit(name: str, system: str) -> str:
    return unit_label(FIELDS[name].dimension or "dimensionless", system)


def describe(d: Distribution, system: str = "si") -> str:
    """A distribution for a person: its values with units in ``system``'s.

    ``"normal(mean=190 lb, sd=10 lb)"``, ``"choice(150 ft^2, 170 ft^2; weights 1, 2)"``; a
    lognormal's sigma (of ln x) is a plain number.
    """
    dimension = FIELDS[d.field].dimension or "dimensionless"
    unit = _field_unit(d.field, system)

    def quantity(value: float) -> str:
        shown = f"{float(convert_si(value, dimension, system)):.6g}"
        return f"{shown} {unit}" if unit else shown

    if d.kind == "choice":
        weights = f"; weights {', '.join(f'{w:g}' for w in d.weights)}" if d.weights else ""
        return f"choice({', '.join(quantity(v) for v in d.values)}{weights})"
    parts = [f"{k}={v:.6g}" if k == "sigma" else f"{k}={quantity(v)}" for k, v in d.parameters.items()]
    return f"{d.kind}({', '.join(parts)})"


def _cell(value: Any) -> Any:
    """A CSV cell: floats in full precision, an empty cell for NaN."""
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return value


@dataclass(frozen=True, eq=False)
class MonteCarloResult:
    """A Monte Carlo study: its samples, percentiles and exceedance probabilities.

    Attributes
    ----------
    base : JumpSpec
        The jump every sample starts from.
    distributions : tuple of Distribution
        The varied fields.
    seed : int
        The seed.
    samples : dict of str to ndarray
        ``sample`` (index), ``input.<field>`` for each varied field (SI), every
        :class:`~skydyn.results.Summary` number under its own name (NaN where it does not
        apply) and ``status`` (``"landed"`` or ``"time_limit"``); arrays of one length. The
        inputs carry a prefix because some fields and outcomes share a name
        (``input.deploy_altitude`` is drawn, ``deploy_altitude`` is where the main opened).
    percentiles : dict of str to list of Percentile
        For each of :data:`OUTPUTS`, the :data:`PERCENTILES` with 95 % intervals.
    exceedance : dict of str to Exceedance
        For each threshold, P(outcome > threshold) with its 95 % Wilson interval.
    runtime : float
        Wall time of the study [s].
    landing : LandingScatter or None
        The landing points' ellipses and the probability of landing near the target, when the
        samples move horizontally (see :mod:`.landing`).
    wind_levels : WindLevels or None
        The errors drawn on each level of the wind profile (:mod:`.wind_levels`); the samples then
        hold ``input.wind_speed[k]`` [m/s] and ``input.wind_direction[k]`` [deg from] for each level.
    """

    base: JumpSpec
    distributions: tuple[Distribution, ...]
    seed: int
    samples: dict[str, NDArray[Any]]
    percentiles: dict[str, list[Percentile]]
    exceedance: dict[str, Exceedance]
    runtime: float
    landing: LandingScatter | None = None
    wind_levels: WindLevels | None = None

    @property
    def size(self) -> int:
        """The number of samples."""
        return len(self.samples["sample"])

    def _columns(self) -> list[tuple[str, str]]:
        names = [("sample", "")]
        names += [
            (INPUT + d.field, DIMENSIONS[FIELDS[d.field].dimension].si_label)  # type: ignore[index]
            for d in self.distributions
        ]
        for prefix, unit in (("wind_speed[", "m/s"), ("wind_direction[", "deg")):
            names += [(n, unit) for n in self.samples if n.startswith(INPUT + prefix)]
        names += [(n, SUMMARY_UNITS[n]) for n in SUMMARY_UNITS]
        names.append(("status", ""))
        return names

    def to_csv(self, path: str | Path) -> Path:
        """Write every sample, inputs and outcomes, as CSV (SI; header ``name [unit]``); atomically."""
        columns = self._columns()
        data = [self.samples[name] for name, _ in columns]
        with atomic_open(path, "w", newline="") as stream:
            writer = csv.writer(stream, lineterminator="\n")
            writer.writerow([f"{n} [{u}]" if u else n for n, u in columns])
            for start in range(0, self.size, 4096):
                block = [column[start : start + 4096].tolist() for column in data]
                writer.writerows([_cell(v) for v in row] for row in zip(*block, strict=True))
        return Path(path)

    def to_parquet(self, path: str | Path) -> Path:
        """Write every sample as a Parquet file (SI; units in the schema metadata); atomically.

        Needs pyarrow (``pip install 'skydyn[parquet]'``).
        """
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            from ...engine import OptionalDependencyError

            raise OptionalDependencyError(
                "writing Parquet needs pyarrow, which is not installed: pip install 'skydyn[parquet]'"
            ) from None
        columns = self._columns()
        table = pa.table({name: self.samples[name] for name, _ in columns})
        table = table.replace_schema_metadata({"units": json.dumps(dict(columns)), "seed": str(self.seed)})
        with atomic_open(path, "wb") as stream:
            pq.write_table(table, stream)
        return Path(path)

    def to_dict(self) -> dict[str, Any]:
        """The study's settings and statistics as JSON-ready data (SI)."""
        return {
            "samples": self.size,
            "seed": self.seed,
            "runtime_s": self.runtime,
            "distributions": {d.field: d.describe() for d in self.distributions},
            **({"wind_levels": self._wind_levels_dict()} if self.wind_levels is not None else {}),
            "percentiles": {
                name: [
                    {"percent": p.percent, "value": p.value, "low": p.low, "high": p.high, "count": p.count}
                    for p in rows
                ]
                for name, rows in self.percentiles.items()
            },
            "exceedance": {
                name: {
                    "threshold": e.threshold,
                    "probability": e.probability,
                    "low": e.low,
                    "high": e.high,
                    "exceeding": e.exceeding,
                    "count": e.count,
                }
                for name, e in self.exceedance.items()
            },
            **({"landing": self.landing.to_dict()} if self.landing is not None else {}),
        }

    def _wind_levels_dict(self) -> dict[str, Any]:
        assert self.wind_levels is not None
        return {
            "speed_sd": self.wind_levels.speed_sd,
            "direction_sd": self.wind_levels.direction_sd,
            "correlation_length": self.wind_levels.correlation_length,
            "levels": len([n for n in self.samples if n.startswith(INPUT + "wind_speed[")]),
        }

    def _wind_levels_line(self, system: str) -> str:
        assert self.wind_levels is not None
        levels, speed = self.wind_levels, convert_si(self.wind_levels.speed_sd, "speed", system)
        length = ""
        if levels.correlation_length is not None:
            shown = convert_si(levels.correlation_length, "length", system)
            length = f"correlated as exp(-dz / {shown:.6g} {unit_label('length', system)})"
        return (
            f"wind at each of {self._wind_levels_dict()['levels']} levels ~ speed + normal(sd={speed:.6g} "
            f"{unit_label('speed', system)}), direction + normal(sd={levels.direction_sd:.6g} deg), "
            + (length or "independent levels")
        )

    def table(self, system: str = "si", width: int | None = None) -> str:
        """The percentiles and exceedance probabilities as aligned text, in ``system``'s units.

        Lines are kept within ``width`` columns (by default the terminal's, at least 60 and at
        most 100; 80 when it is not known): long distribution descriptions wrap, and an outcome's
        label or an exceedance's count moves to a line of its own when it does not fit.
        """
        width = table_width() if width is None else width
        lines = [
            f"skydyn montecarlo: {counted(self.size, 'sample')}, seed {self.seed}, {self.runtime:.1f} s",
            "  varied:",
        ]
        for d in self.distributions:
            lines += textwrap.wrap(
                f"{d.field} ~ {describe(d, system)}",
                width=max(width, 40),
                initial_indent="    ",
                subsequent_indent="        ",
                break_on_hyphens=False,
            )
        if self.wind_levels is not None:
            lines += textwrap.wrap(
                self._wind_levels_line(system),
                width=max(width, 40),
                initial_indent="    ",
                subsequent_indent="        ",
                break_on_hyphens=False,
            )
        elif not self.distributions:
            lines.append("    nothing")
        head_width = max(_HEAD, *(len(outcome_label(n, system)) for n in self.percentiles))
        lines += ["", f"  {'outcome':<{head_width}}{'percentile':>11}{'value':>10}   95 % interval"]

        def number(value: float | None, name: str) -> str:
            return "—" if value is None else f"{outcome_value(value, name, system):.5g}"

        for name, rows in self.percentiles.items():
            label, count = outcome_label(name, system), f"(n = {rows[0].count})"
            heads = [f"{label} {count}", *[""] * (len(rows) - 1)]
            if len(heads[0]) > head_width:  # the count on the next row
                heads[:2] = [label, count]
            for head, p in zip(heads, rows, strict=True):
                start = f"  {head:<{head_width}}{f'{p.percent:g} %':>11}"
                if p.count == 0:
                    lines.append(f"{start}{'—':>10}")
                    continue
                lines.append(
                    f"{start}{number(p.value, name):>10}   {number(p.low, name)} – {number(p.high, name)}"
                )
        lines.append("  (distribution-free intervals from binomial order statistics)")
        if self.exceedance:
            labels = {
                name: _exceedance_head(name, e.threshold, system) for name, e in self.exceedance.items()
            }
            head_width = max(_HEAD, *(len(h) for h in labels.values()))
            lines += ["", f"  {'exceedance':<{head_width}}{'probability':>12}   95 % interval"]
            for name, e in self.exceedance.items():
                start = f"  {labels[name]:<{head_width}}"
                if e.count == 0:
                    lines.append(f"{start}{'—':>12}   (no sample has it)")
                    continue
                line = f"{start}{e.probability:>12.4g}   {e.low:.4g} – {e.high:.4g}"
                tail = f"({e.exceeding} of {e.count})"
                if len(line) + 3 + len(tail) <= width:
                    lines.append(f"{line}   {tail}")
                else:
                    lines += [line, f"  {'':<{head_width}}{'':>12}   {tail}"]
            lines.append("  (Wilson score intervals)")
        if self.landing is not None:
            lines += ["", *landing_lines(self.landing, system)]
        return "\n".join(lines)

    def plots(self, out_dir: str | Path, system: str = "si") -> list[Path]:
        """Write a histogram and an empirical CDF of each outcome into ``out_dir``; the files written.

        ``<outcome>-histogram.png`` and ``<outcome>-ecdf.png``, with the 5, 50 and 95 %
        percentiles and any threshold marked, their axes in ``system``'s units (drawn by
        :mod:`skydyn.plotting.montecarlo`).
        """
        from ...plotting.montecarlo import plot_study

        return plot_study(self, out_dir, system)
