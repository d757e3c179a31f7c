"""``skydyn openings``: a canopy's opening load against deployment speed and altitude."""

from __future__ import annotations

import argparse
import json
from typing import Any

from ..constants import FOOT, POUND_FORCE
from ..io.scenario_file import parse_sweep_values
from ..io.units import format_quantity, unit_label
from .options import add_jump_options, add_units_option, check_outputs, spec_from_args, unit_system

EXAMPLES = """examples:
  skydyn openings --jumper belly --canopy sport-190 --units imperial
  skydyn openings --canopy t10 --mass 136 --speeds 20:80:7 --altitudes 500,2000,4000 --plot t10.png
  skydyn openings --canopy student-260 --speeds 90mph,110mph,130mph --json

The main canopy of the jump (its presets and options as for 'skydyn simulate') is deployed at each
altitude (above sea level) from each downward speed and simulated through its opening.
--speeds and --altitudes take a comma list (units allowed) or a start:stop:count range.
"""

#: Columns of the table: (title, field of the row, dimension or a force/pressure kind).
_COLUMNS = (
    ("deploy", "deploy_speed", "speed"),
    ("stretch", "line_stretch_speed", "speed"),
    ("q", "line_stretch_dynamic_pressure", "pressure"),
    ("fill [s]", "filling_time", "seconds"),
    ("peak force", "peak_force", "force"),
    ("load [g]", "peak_load_factor", "ratio"),
    ("shock", "opening_shock_factor", "ratio3"),
    ("snatch", "snatch_force", "force"),
    ("Pflanz", "pflanz_force", "force"),
)


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "openings",
        help="a canopy's opening load against deployment speed and altitude",
        description="Tabulate (and plot) a canopy's opening: peak load, force, filling time, snatch "
        "and Knacke/Pflanz's estimate, against deployment speed and altitude.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    chart = parser.add_argument_group("the chart")
    chart.add_argument(
        "--speeds", default="30m/s:70m/s:5", metavar="SPEEDS", help="deployment speeds (default 30-70 m/s)"
    )
    chart.add_argument(
        "--altitudes",
        default="1000m,3000m,5000m",
        metavar="ALTS",
        help="deployment altitudes above sea level (default 1000, 3000, 5000 m)",
    )
    add_jump_options(parser)
    output = parser.add_argument_group("output")
    add_units_option(output)
    output.add_argument("--json", action="store_true", help="print the table as a JSON list (SI)")
    output.add_argument("--plot", metavar="FILE", help="write the chart (png, svg or pdf)")
    parser.set_defaults(run=run)


def _unit(kind: str, system: str) -> str:
    if kind == "force":
        return "lbf" if system != "si" else "N"
    if kind == "pressure":
        return "psf" if system != "si" else "Pa"
    return unit_label(kind, system) if kind == "speed" else ""


def _cell(value: float, kind: str, system: str) -> str:
    imperial = system != "si"
    if kind == "force":
        return f"{value / POUND_FORCE:.0f}" if imperial else f"{value:.0f}"
    if kind == "pressure":
        return f"{value / (POUND_FORCE / FOOT**2):.1f}" if imperial else f"{value:.0f}"
    if kind == "speed":
        return format_quantity(value, "speed", system).split()[0]
    return f"{value:.3f}" if kind == "ratio3" else f"{value:.2f}"


def table(rows: list[Any], system: str) -> str:
    """The chart as text: one block per altitude, one line per deployment speed."""
    heads = [
        f"{title} [{_unit(kind, system)}]" if _unit(kind, system) else title for title, _, kind in _COLUMNS
    ]
    width = [max(len(h), 8) for h in heads]
    lines = []
    for altitude in dict.fromkeys(row.altitude for row in rows):
        lines += ["", f"deployed at {format_quantity(altitude, 'length', system)} MSL"]
        lines.append("  ".join(h.rjust(w) for h, w in zip(heads, width, strict=True)))
        for row in (r for r in rows if r.altitude == altitude):
            data = row.to_dict()
            cells = [_cell(data[name], kind, system) for _, name, kind in _COLUMNS]
            lines.append("  ".join(c.rjust(w) for c, w in zip(cells, width, strict=True)))
    return "\n".join(lines[1:])


def run(args: argparse.Namespace) -> int:
    from ..studies.opening_loads import opening_table

    spec, document = spec_from_args(args)
    system = unit_system(args, document)
    check_outputs(args, files=("plot",), folders=())
    speeds = parse_sweep_values("vertical_exit_speed", args.speeds, system)
    altitudes = parse_sweep_values("exit_altitude", args.altitudes, system)
    rows = opening_table(spec, speeds, altitudes)
    if args.json:
        print(json.dumps([row.to_dict() for row in rows]))
    else:
        main = spec.to_scenario().canopy
        print(
            f"skydyn openings: {main.inflation.name} canopy "  # type: ignore[union-attr]
            f"{format_quantity(main.area, 'area', system)}, Cd {main.drag_coefficient:g}, "  # type: ignore[union-attr]
            f"{format_quantity(spec.mass, 'mass', system)}"
        )
        print(table(rows, system))
    if args.plot:
        from ..plotting.jump import save_figure
        from ..plotting.openings import figure_openings

        save_figure(figure_openings(rows, "opening loads", system), args.plot)
    return 0
