"""Command-line options shared by the subcommands that describe a jump."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..checks import ParameterError
from ..io.scenario_file import ScenarioFile, load_scenario, read_value
from ..io.units import UNIT_SYSTEMS, restate_message
from ..presets import CANOPIES, JUMPERS, JUMPS, get_preset
from ..spec import FIELDS, JumpSpec, check_alternatives, check_used, merge

UNITS_NOTE = (
    "numbers may carry a unit (13500ft, 190lb, 120mph, 190sqft, 3000 ft); a bare number is in the "
    "units of --units (default SI, or the file's units); angles are in degrees (30, 30deg, 0.52rad)"
)
_PREFIX = "spec_"


def _metavar(dimension: str | None, choices: tuple[str, ...] | None) -> str:
    if choices:
        return "{" + ",".join(choices) + "}"
    return {
        "length": "ALT",
        "mass": "MASS",
        "area": "AREA",
        "speed": "SPEED",
        "time": "TIME",
        "angle": "DEG",
    }.get(dimension or "", "X")


def add_jump_options(parser: argparse.ArgumentParser) -> None:
    """The scenario file argument, presets and one option per :class:`JumpSpec` field."""
    parser.add_argument(
        "scenario", nargs="?", metavar="SCENARIO.toml", help="scenario file; options given here override it"
    )
    presets = parser.add_argument_group("presets (see 'skydyn presets')")
    presets.add_argument("--preset", choices=list(JUMPS), help="a whole jump")
    presets.add_argument("--jumper", choices=list(JUMPERS), help="a jumper")
    presets.add_argument("--canopy", choices=list(CANOPIES), help="a main canopy")
    group = parser.add_argument_group("jump parameters", UNITS_NOTE)
    for spec_field in FIELDS.values():
        dest = _PREFIX + spec_field.name
        if spec_field.name == "canopy":
            group.add_argument(
                "--no-canopy",
                dest=dest,
                action="store_false",
                default=argparse.SUPPRESS,
                help="fall without a main canopy",
            )
        elif spec_field.name == "release_drogue":
            group.add_argument(
                "--keep-drogue",
                dest=dest,
                action="store_false",
                default=argparse.SUPPRESS,
                help="keep the drogue out after the main deploys",
            )
        else:
            default = spec_field.default
            shown = (
                ""
                if default is None
                else f" (default {default:g})"
                if isinstance(default, float)
                else f" (default {default})"
            )
            group.add_argument(
                spec_field.option,
                *_ALIASES.get(spec_field.name, ()),
                dest=dest,
                default=argparse.SUPPRESS,
                metavar=_metavar(spec_field.dimension, spec_field.choices),
                help=(spec_field.help + shown).replace("%", "%%"),  # argparse formats help with %
            )
    group.add_argument(
        "--exit-speed",
        dest="exit_speed_text",
        default=argparse.SUPPRESS,
        metavar="SPEED",
        help="the aircraft's airspeed at exit, as --aircraft-speed",
    )
    group.add_argument(
        "--wind",
        dest="wind_text",
        default=argparse.SUPPRESS,
        metavar="SPEED@DIR",
        help="a constant wind: its speed and the direction it blows from, e.g. 15kt@270 (a bare speed "
        "is m/s, or kt with --units imperial; the direction is in deg true, or carries deg or rad), or calm",
    )


def add_units_option(parser: argparse.ArgumentParser | argparse._ArgumentGroup) -> None:
    parser.add_argument(
        "--units",
        choices=UNIT_SYSTEMS,
        default=None,
        help="units of the bare numbers typed here and of what is printed: imperial reads "
        "--exit-altitude 13500 as 13500 ft (ft, lb, ft^2, mph, lb/ft^2, degF offsets); "
        "default the scenario file's units, else si",
    )


#: Other spellings of some options: ``--winds FILE`` is the winds table (without it, argparse would
#: read ``--winds`` as an abbreviation of ``--winds-aloft``).
_ALIASES = {"wind_table": ("--winds",)}


def unit_system(args: argparse.Namespace, document: ScenarioFile | None) -> str:
    """The unit system of the bare numbers typed and of the output: --units, else the file's, else SI."""
    chosen = getattr(args, "units", None) or (document.units if document else None) or "si"
    if hasattr(args, "units"):
        args.units = chosen
    return chosen


@dataclass(frozen=True)
class Study:
    """What a sweep or a Monte Carlo study varies, for the check that every input is used."""

    in_file: dict[str, str] = field(default_factory=dict)
    """Field -> the file's entry (``"sweep.canopy_area"``)."""
    here: dict[str, str] = field(default_factory=dict)
    """Field -> the option typed (``"--vary canopy_area=15,25"``)."""
    sample: dict[str, Any] = field(default_factory=dict)
    """One value of each varied field [SI]: the jump is checked with them."""


def spec_from_args(
    args: argparse.Namespace,
    study: Callable[[ScenarioFile | None, dict[str, Any], dict[str, str]], Study] | None = None,
) -> tuple[JumpSpec, ScenarioFile | None]:
    """The jump the file and options describe: defaults < file < presets given here < options.

    Each layer replaces the alternatives of what it gives (a drag area typed here replaces a
    preset's or the file's terminal speed; see :data:`skydyn.spec.ALTERNATIVES`). Two ways of
    giving one thing on the command line, and inputs that have no effect, are errors.
    ``study(document, typed values, typed labels)`` says what a sweep or study varies.
    """
    document = load_scenario(args.scenario) if getattr(args, "scenario", None) else None
    values: dict[str, Any] = dict(document.values) if document else {}
    for group, name in (("jump", args.preset), ("jumper", args.jumper), ("canopy", args.canopy)):
        if name:
            values = merge(values, get_preset(group, name).values)
    command = getattr(args, "command", None) or "skydyn"
    if document:
        warn(command, list(document.notes))
    system = unit_system(args, document)
    given, labels = typed_options(args, system)
    check_alternatives(labels)
    try:
        spec = JumpSpec(**merge(values, given))
    except ParameterError as error:  # in the units the user reads (restate_message)
        raise ParameterError(restate_message(_blame(str(error), labels), system)) from None
    varied = study(document, given, labels) if study else Study()
    in_file, here = input_layers(args, document, labels)
    checked = spec.replace(**varied.sample) if varied.sample else spec
    check_used(checked, [{**in_file, **varied.in_file}, {**here, **varied.here}])
    try:  # before any jump runs, blaming what was given: an exit below a default opening
        checked.check_heights({*in_file, *here, *varied.in_file, *varied.here})
    except ParameterError as error:
        raise ParameterError(restate_message(_blame(str(error), labels), system)) from None
    warn(command, checked.malfunction_notes())
    return spec, document


def _blame(message: str, labels: dict[str, str]) -> str:
    """``message`` about a field, led by the option the user typed for it when it was typed."""
    name = message.split(" = ", 1)[0]
    return f"{labels[name]}: {message}" if name in labels and " " not in name else message


def input_layers(
    args: argparse.Namespace, document: ScenarioFile | None, labels: dict[str, str]
) -> list[dict[str, str]]:
    """What the user gave, layer by layer (the file, then the command line): field -> as typed."""
    here = {**({"canopy_preset": f"--canopy {args.canopy}"} if args.canopy else {}), **labels}
    return [document.given if document else {}, here]


def typed_options(args: argparse.Namespace, system: str = "si") -> tuple[dict[str, Any], dict[str, str]]:
    """The jump options typed on the command line: field -> SI value, and field -> the option as typed.

    Bare numbers are in the units of ``system``.
    """
    given: dict[str, Any] = {}
    labels: dict[str, str] = {}
    for spec_field in FIELDS.values():
        dest = _PREFIX + spec_field.name
        if hasattr(args, dest):
            raw = getattr(args, dest)
            if isinstance(raw, bool):
                given[spec_field.name] = raw
                labels[spec_field.name] = "--no-canopy" if spec_field.name == "canopy" else "--keep-drogue"
            else:
                given[spec_field.name] = read_value(spec_field, raw, spec_field.name, system)
                labels[spec_field.name] = f"{spec_field.option} {raw}"
    if hasattr(args, "wind_text"):
        _typed_wind(args.wind_text, system, given, labels)
    if hasattr(args, "exit_speed_text"):
        label = f"--exit-speed {args.exit_speed_text}"
        if "aircraft_speed" in given:
            raise ParameterError(f"{label} and {labels['aircraft_speed']} both give the aircraft's airspeed")
        given["aircraft_speed"] = read_value(
            FIELDS["aircraft_speed"], args.exit_speed_text, "--exit-speed", system
        )
        labels["aircraft_speed"] = label
    return given, labels


def _typed_wind(text: str, system: str, given: dict[str, Any], labels: dict[str, str]) -> None:
    """``--wind SPEED@DIR`` (or ``calm``) as the constant wind's speed and direction."""
    from ..io.wind_text import parse_wind

    label = f"--wind {text}"
    for name in ("wind_speed", "wind_direction"):
        if name in given:
            raise ParameterError(f"{label} and {labels[name]} both give the wind; give one of them")
    speed, direction = parse_wind(text, system).report(0.0)  # the form, the units, the ranges
    given["wind_speed"] = speed
    given["wind_direction"] = round(direction, 9) % 360.0  # the typed degrees, less round-off
    labels["wind_speed"] = labels["wind_direction"] = label


def check_outputs(
    args: argparse.Namespace, files: tuple[str, ...] = (), folders: tuple[str, ...] = ()
) -> None:
    """Refuse, before the run, output paths that cannot be written (``files`` and ``folders`` name
    the options, e.g. ``("csv", "plot")`` and ``("out",)``); a plot's format is checked too."""
    from ..io.files import check_output

    for name in files:
        path = getattr(args, name.replace("-", "_"), None)
        if path:
            check_output(path, "--" + name)
            if name == "plot":
                from ..plotting.jump import check_plot_path

                check_plot_path(path)
    for name in folders:
        path = getattr(args, name, None)
        if path:
            check_output(path, "--" + name, folder=True)


def warn(command: str, messages: list[str]) -> None:
    """Print each doubtful-but-legal choice as a one-line warning on stderr."""
    for message in messages:
        print(f"skydyn {command}: warning: {message}", file=sys.stderr)
