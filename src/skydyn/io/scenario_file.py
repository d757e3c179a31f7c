"""Scenario files: a jump described in TOML, with units, presets, sweeps and distributions.

The schema mirrors :class:`~skydyn.spec.JumpSpec`: each field lives in a
section under its key (``[canopy] area`` is ``canopy_area``). Values may carry
units as strings (``exit_altitude = "13500 ft"``); bare numbers are SI. A
section may name a preset (``[jumper] preset = "belly"``) whose values its own
keys then override. ``[sweep]`` lists values to vary and ``[montecarlo]``
distributions to sample. Unknown sections and keys are errors that suggest the
nearest valid name. ``docs/scenario-files.md`` documents every key.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import presets
from ..checks import ParameterError, as_float, shown_number
from ..spec import (
    DEPRECATED,
    FIELDS,
    JumpSpec,
    SpecField,
    check_alternatives,
    check_used,
    merge,
    numeric_fields,
    valid_range,
)
from .units import DISPLAY_UNITS, UNIT_SYSTEMS, parse_quantity

__all__ = [
    "ScenarioFile",
    "load_scenario",
    "parse_scenario",
    "parse_sweep_values",
    "read_value",
    "schema_markdown",
]

#: Fields by (section, key).
_BY_PLACE: dict[tuple[str, str], SpecField] = {(f.section, f.key): f for f in FIELDS.values()}
_SECTIONS = sorted({f.section for f in FIELDS.values()})
_PRESET_GROUPS = {"jump": "jump", "jumper": "jumper", "canopy": "canopy"}


@dataclass(frozen=True)
class ScenarioFile:
    """What a scenario file holds: field values, and optional sweep and Monte Carlo tables."""

    values: dict[str, Any]
    """JumpSpec field values, SI (presets expanded)."""
    sweep: dict[str, list[float]] = field(default_factory=dict)
    """Field name -> values to sweep (SI)."""
    montecarlo: dict[str, Any] = field(default_factory=dict)
    """The raw ``[montecarlo]`` table (parsed by the Monte Carlo module)."""
    path: Path | None = None
    given: dict[str, str] = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    """Warnings for the user: deprecated keys read under their new names."""
    units: str | None = None
    """The file's top-level ``units`` (``"imperial"``): the units of its bare numbers; None: SI."""
    """Field name -> the key as written (``"jumper.drag_area = 0.3"``), for each key the file sets
    (and ``canopy_preset`` for a ``[canopy]`` preset)."""

    def spec(self, **overrides: Any) -> JumpSpec:
        """The jump, with ``overrides`` (e.g. from the command line) applied over the file.

        An override replaces the file's alternatives of what it gives (a drag area replaces a
        terminal speed; see :data:`skydyn.spec.ALTERNATIVES`). A key that has no effect (a
        drogue's trigger without a drogue) is an error.
        """
        spec = JumpSpec(**merge(self.values, overrides))
        check_used(spec, [self.given, {name: f"{name} = {value!r}" for name, value in overrides.items()}])
        return spec


def _suggest(word: str, candidates: list[str]) -> str:
    close = difflib.get_close_matches(word, candidates, n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else f"; valid: {', '.join(candidates)}"


def in_units(value: Any, dimension: str, system: str) -> Any:
    """``value`` with the unit of ``system`` attached when it is a bare number (``13500`` -> ``13500 foot``).

    A value that carries its own unit, and any value in SI, is returned as it is.
    """
    if system == "si" or dimension not in DISPLAY_UNITS.get(system, {}) or dimension == "acceleration":
        return value  # an acceleration is printed in g, but a bare one is read in m/s^2
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        return value
    if isinstance(value, str):
        try:
            float(value.strip())
        except ValueError:
            return value  # it carries a unit (or is not a number: parse_quantity says so)
    return f"{value} {DISPLAY_UNITS[system][dimension].unit}"


def read_value(spec_field: SpecField, value: Any, where: str, system: str = "si") -> Any:
    """Convert one file or command-line value to the field's SI value.

    A bare number is in the units of ``system`` (``"si"``, or ``"imperial"``: ft, lb, ft^2, mph,
    lb/ft^2, lb/ft^3, and Fahrenheit degrees for a temperature offset; an angle is in degrees in
    both); a value with a unit is read in its unit.
    """
    if spec_field.kind is bool:
        if isinstance(value, bool):
            return value
        if isinstance(value, str) and value.lower() in {"true", "yes", "on", "false", "no", "off"}:
            return value.lower() in {"true", "yes", "on"}
        raise ParameterError(f"{where} = {value!r} must be true or false")
    if spec_field.dimension is None:
        if spec_field.name == "gravity" and isinstance(value, int | float) and not isinstance(value, bool):
            return str(value)
        if not isinstance(value, str):
            raise ParameterError(f"{where} = {value!r} must be a string")
        if spec_field.choices and value not in spec_field.choices:
            close = difflib.get_close_matches(value, spec_field.choices, n=1, cutoff=0.5)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise ParameterError(f"{where} = {value!r} is not one of: {', '.join(spec_field.choices)}{hint}")
        return value
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise ParameterError(f"{where} = {shown_number(value)} must be a number, with or without a unit")
    if isinstance(value, int):  # TOML integers have any number of digits; a float holds 309
        as_float(where, value, valid_range(spec_field.name, -1.0 if value < 0 else 1.0) or "")
    number = parse_quantity(where, in_units(value, spec_field.dimension, system), spec_field.dimension)
    if not math.isfinite(number):
        limit = valid_range(spec_field.name, -1.0 if number < 0 else 1.0)
        if math.isnan(number) or not limit:
            reason = "not a number" if math.isnan(number) else "not a finite number"
            raise ParameterError(
                f"{where} = {shown_number(value)} is {reason}" + (f"; {limit}" if limit else "")
            )
        raise ParameterError(f"{where} = {shown_number(value)} is outside {limit}")
    return number


def parse_sweep_values(name: str, value: Any, system: str = "si") -> list[float]:
    """Values to sweep: a list, ``"a,b,c"``, ``"start:stop:num"`` or a table ``{start, stop, num}``.

    Bare numbers are in the units of ``system`` (see :func:`read_value`).
    """
    if name not in FIELDS or FIELDS[name].dimension is None:
        raise ParameterError(
            f"sweep parameter = {name!r} is not a numeric parameter" + _suggest(name, numeric_fields())
        )
    spec_field = FIELDS[name]
    where = f"sweep {name}"
    if isinstance(value, str) and ":" in value and "," not in value:
        parts = value.split(":")
        if len(parts) != 3:
            raise ParameterError(f"{where} = {value!r}: a range is start:stop:count, e.g. 15:33:4")
        value = {"start": parts[0], "stop": parts[1], "num": parts[2]}
    if isinstance(value, Mapping):
        unknown = set(value) - {"start", "stop", "num"}
        if unknown or not {"start", "stop", "num"} <= set(value):
            raise ParameterError(f"{where} = {dict(value)!r}: a range needs exactly start, stop and num")
        start = read_value(spec_field, value["start"], f"{where}.start", system)
        stop = read_value(spec_field, value["stop"], f"{where}.stop", system)
        try:
            num = int(value["num"])
        except (TypeError, ValueError):
            raise ParameterError(f"{where}.num = {value['num']!r} is not a whole number") from None
        if not 1 <= num <= 100000:
            raise ParameterError(f"{where}.num = {num} is outside the valid range [1, 100000]")
        if num == 1:
            return [start]
        return [start + (stop - start) * k / (num - 1) for k in range(num)]
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    if not isinstance(value, list) or not value:
        raise ParameterError(f"{where} = {value!r}: give a list of values or a start:stop:count range")
    return [read_value(spec_field, v, where, system) for v in value]


def parse_scenario(document: Mapping[str, Any], path: Path | None = None) -> ScenarioFile:
    """Interpret a parsed TOML document (see the module docstring)."""
    values: dict[str, Any] = {}
    sweep: dict[str, list[float]] = {}
    montecarlo: dict[str, Any] = {}
    known_sections = [*_SECTIONS, "sweep", "montecarlo"]
    units = document.get("units")
    if units is not None and (not isinstance(units, str) or units not in UNIT_SYSTEMS):
        raise ParameterError(
            f"units = {_shown(units)} is not a unit system; give {' or '.join(map(repr, UNIT_SYSTEMS))}"
        )
    system = units or "si"
    jump = document.get("jump")
    if isinstance(jump, Mapping) and "units" in jump:
        raise ParameterError(
            f"jump.units = {_shown(jump['units'])}: put units at the top of the file, before any "
            '[section] (units = "imperial")'
        )
    given: dict[str, Any] = {}
    labels: dict[str, str] = {}
    notes: list[str] = []
    # Presets first, so that a section's own keys override its preset whatever the order: the whole
    # jump's, then the jumper's and the canopy's over it, each replacing what it gives another way.
    for section in ("jump", "jumper", "canopy"):
        table = document.get(section)
        if isinstance(table, Mapping) and "preset" in table:
            name = table["preset"]
            if not isinstance(name, str):
                raise ParameterError(f"{section}.preset = {name!r} must be a string")
            values = merge(values, presets.get_preset(_PRESET_GROUPS[section], name).values)
            if section == "canopy":
                labels["canopy_preset"] = f"canopy.preset = {name!r}"
    for section, table in document.items():
        if section == "units":
            continue
        if section not in known_sections:
            raise ParameterError(f"unknown section [{section}]" + _suggest(section, known_sections))
        if not isinstance(table, Mapping):
            raise ParameterError(f"[{section}] must be a table of keys, not {table!r}")
        if section == "sweep":
            sweep = {name: parse_sweep_values(name, value, system) for name, value in table.items()}
            continue
        if section == "montecarlo":
            montecarlo = dict(table)
            continue
        keys = [k for s, k in _BY_PLACE if s == section]
        for key, value in table.items():
            if key == "preset" and section in _PRESET_GROUPS:
                continue
            spec_field = _BY_PLACE.get((section, key))
            if spec_field is None and key in DEPRECATED and FIELDS[DEPRECATED[key]].section == section:
                spec_field = FIELDS[DEPRECATED[key]]
                notes.append(f"{section}.{key} is deprecated: it is {section}.{spec_field.key}")
            if spec_field is None:
                raise ParameterError(f"unknown key {section}.{key}" + _suggest(key, keys))
            given[spec_field.name] = read_value(spec_field, value, f"{section}.{key}", system)
            labels[spec_field.name] = f"{section}.{key} = {_shown(value)}"
    # The file's own keys over its presets: explicit values are what is simulated.
    check_alternatives(labels)
    values = merge(values, given)
    return ScenarioFile(values, sweep, montecarlo, path, labels, tuple(notes), units)


def _shown(value: Any) -> str:
    """A value as written in TOML, shortened to keep a message on one line."""
    text = str(value).lower() if isinstance(value, bool) else repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def load_scenario(path: str | Path) -> ScenarioFile:
    """Read a scenario file.

    Raises
    ------
    skydyn.checks.ParameterError
        For a file that cannot be read, malformed TOML, unknown keys or bad values.
    """
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ParameterError(f"scenario file {str(source)!r} cannot be read: {error}") from None
    try:
        document = tomllib.loads(text)
    except ValueError as error:  # TOMLDecodeError, or an integer too long for Python to read
        raise ParameterError(f"scenario file {str(source)!r} is not valid TOML: {error}") from None
    return parse_scenario(document, source)


def schema_markdown() -> str:
    """The scenario-file reference (``docs/scenario-files.md``), generated from :data:`FIELDS`."""
    from .units import DIMENSIONS

    lines = [
        "# Scenario files",
        "",
        "A jump is described in TOML, one table per part of the jump. Numbers may carry a unit as a",
        'string (`exit_altitude = "13500 ft"`, `mass = "190 lb"`, `area = "190 sqft"`, `"120 mph"`);',
        'a bare number is SI, unless the file starts with `units = "imperial"` (before any',
        "table): then a bare number is in ft, lb, ft^2, mph, lb/ft^2 (wing loading), lb/ft^3 or",
        "Fahrenheit degrees (a temperature offset: 9 is 5 K), seconds and plain numbers staying as",
        "they are, and the output is imperial unless `--units` says otherwise. A number with a unit",
        "is always read in its unit. An angle (a heading, a direction, a bank, a latitude) is in",
        'degrees in every unit system, or carries its unit (`bank = "30 deg"`, `"0.52 rad"`, `"30°"`).',
        "`skydyn example NAME` prints commented examples; command-line options override the file.",
        "Unknown sections and keys are errors that suggest the nearest name.",
        "",
        '`[jump]`, `[jumper]` and `[canopy]` may name a preset (`preset = "belly"`; `skydyn presets`',
        "lists them); the table's own keys override the preset's values, and a key replaces what the",
        'preset gives another way: `drag_area` (or `cd` and `area`) under `preset = "belly"` replaces',
        "its terminal speed, `wing_loading` a preset's canopy area. Two ways of giving one thing in",
        "the same file (`terminal_speed` and `drag_area`) are an error, and so is a key that has no",
        "effect (`[drogue] deploy_time` without a drogue area, `[canopy]` keys with `enabled = false`,",
        "`tau` with an inflation other than exponential). `[sweep]` gives values to",
        'vary (a list, `"a,b,c"`, `"start:stop:count"` or `{ start, stop, num }`); `[montecarlo]`',
        "gives distributions to sample (see `docs/engine.md`). The key names below are also the",
        "parameter names of `skydyn sweep --vary NAME=...` and the command-line options",
        "(`--NAME` with dashes).",
        "",
    ]
    for section in dict.fromkeys(f.section for f in FIELDS.values()):
        lines += [f"## [{section}]", "", "| key | parameter | unit | default | meaning |"]
        lines.append("|---|---|---|---|---|")
        for f in FIELDS.values():
            if f.section != section:
                continue
            unit = DIMENSIONS[f.dimension].si_label if f.dimension else ""
            default = "—" if f.default is None else f"`{f.default}`"
            meaning = f.help + (f" ({', '.join(f.choices)})" if f.choices else "")
            lines.append(f"| `{f.key}` | `{f.name}` | {unit} | {default} | {meaning} |")
        lines.append("")
    return "\n".join(lines)
