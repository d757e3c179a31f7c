"""``skydyn simulate``: one jump, summarised on the terminal, as JSON, CSV and a plot."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path
from typing import Any

from ..checks import ParameterError, check_range
from ..io.files import atomic_folder, atomic_write
from ..io.scenario_file import in_units
from ..io.units import parse_quantity
from ..outcomes import Limits, jump_notes, notes_json, outcome
from ..spec import FIELDS
from ..summary_text import summary_text
from .options import (
    add_jump_options,
    add_units_option,
    check_outputs,
    spec_from_args,
    typed_options,
    unit_system,
    warn,
)

#: The keys of ``--json`` that scripts rely on, first and in this order; the other summary
#: fields follow.
JSON_KEYS = (
    "max_speed",
    "max_speed_time",
    "max_speed_altitude",
    "deploy_time",
    "deploy_altitude",
    "deploy_speed",
    "peak_deceleration_g",
    "impact_speed",
    "landing_time",
    "freefall_time",
    "status",
    "final_time",
    "final_altitude",
    "final_speed",
)

EXAMPLES = """examples:
  skydyn simulate                                   the paper's jumper, 25 m² canopy, exit 5 000 m
  skydyn simulate --jumper belly --exit-altitude 13500ft --deploy-altitude 3000ft \\
      --canopy-area 190sqft --units imperial --plot jump.png
  skydyn simulate jump.toml --mass 200lb --json      a scenario file, one value overridden
  skydyn simulate --preset paper-20k-15 --out run/   summary, series.csv, summary.json and jump.png
"""


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "simulate",
        help="simulate one jump",
        description="Simulate one jump. With no file and no options: the paper's jumper (80 kg, Cd 1.0 on "
        "0.7 m²), a 25 m² canopy of Cd 1.5 opened at 500 m, exit 5 000 m, US Standard Atmosphere 1976.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_jump_options(parser)
    output = parser.add_argument_group("output")
    add_units_option(output)
    output.add_argument("--json", action="store_true", help="print the summary as one JSON object (SI)")
    output.add_argument("--csv", metavar="FILE", help="write the time series as CSV")
    output.add_argument(
        "--csv-units", choices=("si", "imperial"), default="si", help="units of the CSV columns (default si)"
    )
    output.add_argument(
        "--plot", metavar="FILE", help="plot altitude, speed and acceleration (.png, .svg, .pdf)"
    )
    output.add_argument(
        "--out", metavar="DIR", help="write summary.txt, summary.json, series.csv and jump.png into DIR"
    )
    add_compare_option(output)
    limits = parser.add_argument_group("warnings", "a warning is printed for a result beyond these")
    limits.add_argument(
        "--hard-landing-speed",
        metavar="SPEED",
        help=f"fastest canopy landing counted survivable (default {Limits.landing_speed:g} m/s, 24.6 "
        "ft/s: the T-10's 22 ft/s descent rate, for which the parachute landing fall is taught, "
        "with a margin)",
    )
    limits.add_argument(
        "--hard-opening-g",
        metavar="G",
        help="peak opening deceleration above which an opening is counted hard "
        f"(default {Limits.opening_g:g} g)",
    )
    parser.set_defaults(run=run)


def limits_from_args(args: argparse.Namespace) -> Limits:
    """The warning limits, with any typed here (bare numbers in the units of --units)."""
    changes: dict[str, Any] = {}
    if getattr(args, "hard_landing_speed", None) is not None:
        where = "--hard-landing-speed"
        speed = parse_quantity(where, in_units(args.hard_landing_speed, "speed", args.units), "speed")
        check_range(where, speed, 0.0, 100.0, "m/s", low_open=True)
        changes.update(landing_speed=speed, landing_source="--hard-landing-speed")
    if getattr(args, "hard_opening_g", None) is not None:
        where = "--hard-opening-g"
        g = check_range(
            where,
            parse_quantity(where, args.hard_opening_g.removesuffix("g"), "dimensionless"),
            0.0,
            1000.0,
            "g",
            low_open=True,
        )
        changes.update(opening_g=g, opening_source="--hard-opening-g")
    return dataclasses.replace(Limits(), **changes)


def summary_json(summary: Any) -> dict[str, Any]:
    """The summary as JSON data: the contract keys first, then the rest."""
    data = summary.to_dict()
    return {**{key: data[key] for key in JSON_KEYS}, **data}


def reserve_json(result: Any) -> dict[str, Any]:
    """The reserve's deployment and a cutaway as the summary's own keys (None where they did not
    happen), and every deployment in order: canopy, time, altitude, speed, line stretch, position."""
    deployments = result.deployments
    reserve = next((d for d in deployments if d.canopy.name == "reserve"), None)
    cutaway = next((d for d in deployments if d.canopy.releases == "main"), None)
    return {
        "reserve_deploy_time": None if reserve is None else reserve.time,
        "reserve_deploy_altitude": None if reserve is None else reserve.altitude,
        "reserve_deploy_speed": None if reserve is None else reserve.speed,
        "cutaway_time": None if cutaway is None else cutaway.time,
        "cutaway_altitude": None if cutaway is None else cutaway.altitude,
        "deployments": [
            {
                "canopy": d.canopy.name,
                "time": d.time,
                "altitude": d.altitude,
                "speed": d.speed,
                "line_stretch_time": d.line_stretch_time,
                "east": d.east,
                "north": d.north,
                "releases": d.canopy.releases,
            }
            for d in deployments
        ],
    }


#: The files ``--out DIR`` writes.
OUT_FILES = ("summary.txt", "summary.json", "series.csv", "jump.png")


def run(args: argparse.Namespace) -> int:
    spec, document = spec_from_args(args)
    # A jump that fails later (an opening below the ground, say) is reported in the user's units.
    args.resolved_units = unit_system(args, document)
    check_outputs(args, files=("csv", "plot"), folders=("out",))  # before running
    limits = limits_from_args(args)
    log = read_compare_log(args)  # --compare LOG: read before the jump runs
    result = spec.simulate()
    notes = jump_notes(result, args.units, limits, scenario=True)
    warn("simulate", [note.message for note in notes])
    data = summary_json(result.summary)
    data["outcome"] = outcome(result, limits)
    data["warnings"] = notes_json(notes)
    data["openings"] = [opening.to_dict() for opening in result.openings()]
    data.update(reserve_json(result))
    given, labels = typed_options(args, args.units)
    echoed: list[tuple[str, float, str]] = []
    for name, value in given.items():
        dimension = FIELDS[name].dimension
        if dimension is not None and dimension != "dimensionless" and value is not None:
            echoed.append((labels[name], value, dimension))
    malfunction = spec.malfunction_text(args.units)
    said = [malfunction] if malfunction else []
    text = summary_text(result, args.units, echoed, said) if not args.json or args.out else ""
    comparison, text = compare_with_log(args, result, log, data, text)  # data["compare"], its table
    print(json.dumps(data) if args.json else text)
    if args.csv:
        atomic_write(args.csv, result.csv_text(args.csv_units))
        wrote(args, args.csv)
    if args.plot or args.out:
        from ..plotting.jump import figure_jump, jump_title, save_figure

        source = Path(args.scenario).name if args.scenario else args.preset
        figure = figure_jump(result, jump_title(result, args.units, source), units=args.units)
        if args.plot:
            save_figure(
                figure if comparison is None else comparison_figure(comparison, result, args), args.plot
            )
            wrote(args, args.plot)
    if args.out:
        with atomic_folder(args.out, OUT_FILES) as out:
            atomic_write(out / "summary.txt", text + "\n")
            atomic_write(out / "summary.json", json.dumps(data, indent=1) + "\n")
            atomic_write(out / "series.csv", result.csv_text(args.csv_units))
            save_figure(figure, out / "jump.png")
        wrote(args, args.out, ", ".join(OUT_FILES))
    return 0


def wrote(args: argparse.Namespace, path: str, what: str = "") -> None:
    """Say what was written: on stdout, or on stderr when stdout carries --json."""
    print(f"wrote {path}" + (f" ({what})" if what else ""), file=sys.stderr if args.json else sys.stdout)


# --compare LOG: the simulation beside a FlySight log (skydyn.logs.compare).


def add_compare_option(group: Any) -> None:
    """The --compare option, in the output group."""
    group.add_argument(
        "--compare",
        metavar="LOG",
        help="compare with a FlySight log (FlySight 1 CSV or FlySight 2 TRACK.CSV), aligned at its exit "
        "and ground: the events side by side and the residuals by phase; --json gets a 'compare' "
        "block and --plot overlays the two",
    )


def read_compare_log(args: argparse.Namespace) -> Any:
    """The --compare log's track and events, or None without the option (a bad log: one line)."""
    if getattr(args, "compare", None) is None:
        return None
    from ..logs import find_events, read_track

    try:
        track = read_track(args.compare)
    except OSError as error:
        raise ParameterError(f"--compare {args.compare}: {error.strerror or error}") from None
    events = find_events(track)
    if events.exit_time is None:
        reason = events.notes[0] if events.notes else "no freefall"
        raise ParameterError(f"--compare {args.compare}: no exit in the log ({reason}); nothing to align to")
    return track, events


def compare_with_log(
    args: argparse.Namespace, result: Any, log: Any, data: dict[str, Any], text: str
) -> tuple[Any, str]:
    """The comparison with the --compare log (None without one), put into ``data["compare"]``;
    ``text`` with the comparison's table after it."""
    if log is None:
        return None, text
    from ..logs.compare import compare_jump, comparison_text

    comparison = compare_jump(result, *log)
    data["compare"] = comparison.to_dict()
    return comparison, (text + "\n\n" + comparison_text(comparison, args.units)) if text else text


def comparison_figure(comparison: Any, result: Any, args: argparse.Namespace) -> Any:
    """The overlay of the simulation on the --compare log."""
    from ..plotting.compare import figure_compare

    return figure_compare(comparison, result, args.units)
