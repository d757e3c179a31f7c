"""``skydyn spot``: where each group on a load exits along the jump run, opens and can still reach
the target, the green and red lights and the exit intervals, for a jumpmaster."""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any

from ..checks import ParameterError
from ..constants import FOOT
from ..io.scenario_file import in_units
from ..io.units import format_quantity, parse_quantity, restate_message
from ..io.wind_text import KNOT
from ..summary_text import flight_plan_legs
from .options import add_units_option

EXAMPLES = """examples:
  skydyn spot --wind 15kt@270 --groups belly:4,freefly:2,tandem:1 --units imperial
  skydyn spot --winds-aloft fb.txt --wind-station ABQ --ground-altitude 5350ft \\
      --groups belly:1,belly:1,student:1 --plot spot.png
  skydyn spot --wind-table winds.csv --jump-run 250 --separation 1200ft --json
"""

#: Defaults in SI [m, m/s], so that a plan with no unit typed reads none (pint loads in 0.5 s); the
#: others are plan_spot's.
_DEFAULTS = {"exit_altitude": 13500 * FOOT, "aircraft_speed": 80 * KNOT}


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "spot",
        help="the spot of a load: exit and opening points, green and red lights, exit intervals",
        description="Plan a load's exits: for each group (in exit order) its exit point along the jump run "
        "and seconds after the green light, its opening point and whether its canopy can still reach the "
        "target; the green and red lights and the exit intervals for the separation at opening. "
        "Positions are from the target; the jump run passes over it (or --offset to its right).",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    wind = parser.add_argument_group("wind (one source; default calm)")
    wind.add_argument(
        "--wind",
        metavar="SPEED@DIR",
        help="a constant wind, e.g. 15kt@270 (from 270 deg true; the direction may carry deg or rad)",
    )
    wind.add_argument(
        "--wind-table", "--winds", metavar="CSV", help="winds by altitude: altitude, speed, direction"
    )
    wind.add_argument("--winds-aloft", metavar="FILE", help="an NWS winds-aloft bulletin (FB/FD text)")
    wind.add_argument("--wind-station", metavar="ID", help="the bulletin's station, e.g. ABQ")
    jump = parser.add_argument_group("the load", "numbers may carry a unit; a bare number is in --units")
    jump.add_argument(
        "--groups",
        default="belly:4",
        help="KIND:COUNT,... in exit order (default belly:4); "
        "kinds: belly, freefly, tracking, wingsuit, tandem, student; COUNT jumpers, 1 a solo",
    )
    jump.add_argument(
        "--exit-altitude", metavar="ALT", help="exit altitude above the ground (default 13500 ft)"
    )
    jump.add_argument("--ground-altitude", metavar="ALT", help="the drop zone's elevation MSL (default 0)")
    jump.add_argument("--aircraft-speed", metavar="SPEED", help="true airspeed on jump run (default 80 kt)")
    jump.add_argument(
        "--jump-run",
        metavar="DEG",
        help="the run's ground track [deg true; a bare number, or with deg or rad]; default into the upper "
        "winds",
    )
    jump.add_argument("--offset", metavar="DIST", help="the run's offset right of the target (default 0)")
    jump.add_argument("--separation", metavar="DIST", help="separation at opening between solos (1000 ft)")
    jump.add_argument("--group-separation", metavar="DIST", help="between groups (1500 ft, USPA)")
    jump.add_argument("--margin", metavar="DIST", help="how far inside its reach the target must be (100 m)")
    jump.add_argument("--arrival-height", metavar="ALT", help="height over the target to reach (1000 ft)")
    jump.add_argument("--min-interval", metavar="TIME", help="least time between exits (default 0 s)")
    jump.add_argument(
        "--flying-side",
        choices=("left", "right"),
        default="left",
        help="the side of the run tracking and wingsuit groups fly their pattern on (default left, a "
        "left-door aircraft's)",
    )
    output = parser.add_argument_group("output")
    add_units_option(output)
    output.add_argument("--json", action="store_true", help="print the plan as one JSON object (SI)")
    output.add_argument("--plot", metavar="FILE", help="a plan view (.png, .svg, .pdf)")
    parser.set_defaults(run=run)


def _quantity(args: argparse.Namespace, name: str, dimension: str) -> float | None:
    value = getattr(args, name)
    if value is None:
        return _DEFAULTS.get(name)
    return parse_quantity("--" + name.replace("_", "-"), in_units(value, dimension, args.units), dimension)


def _wind_and_air(args: argparse.Namespace, ground: float, exit_altitude: float) -> tuple[Any, Any]:
    from ..io.wind_text import parse_wind
    from ..spec import JumpSpec
    from ..spec.flight import wind_profile

    sources = [
        o
        for o, v in (
            ("--wind", args.wind),
            ("--wind-table", args.wind_table),
            ("--winds-aloft", args.winds_aloft),
        )
        if v is not None
    ]
    if len(sources) > 1:
        raise ParameterError(f"{' and '.join(sources)} both give the wind; give one of them")
    fields: dict[str, Any] = {
        "wind_table": args.wind_table,
        "winds_aloft": args.winds_aloft,
        "wind_station": args.wind_station,
    }
    if args.wind is not None:
        speed, direction = parse_wind(args.wind, args.units).report(0.0)
        fields.update(wind_speed=speed, wind_direction=round(direction, 9) % 360.0)
    spec = JumpSpec(ground_altitude=ground, exit_altitude=exit_altitude, **fields)
    return wind_profile(spec), spec.air()


def run(args: argparse.Namespace) -> int:
    from ..studies.spotting import parse_load, plan_spot

    args.units = args.units or "si"
    args.resolved_units = args.units
    if args.plot:
        from ..io.files import check_output
        from ..plotting.jump import check_plot_path

        check_output(args.plot, "--plot")
        check_plot_path(args.plot)
    groups = parse_load(args.groups)
    ground = _quantity(args, "ground_altitude", "length") or 0.0
    height = _quantity(args, "exit_altitude", "length")
    assert height is not None
    if height <= 0.0:
        raise ParameterError(
            f"--exit-altitude = {height:g} m is outside the valid range (0, 20000] m above ground"
        )
    wind, air = _wind_and_air(args, ground, ground + height)
    jump_run = None if args.jump_run is None else parse_quantity("--jump-run", args.jump_run, "angle")
    options: dict[str, Any] = {
        name: value
        for name, value in (
            ("solo_separation", _quantity(args, "separation", "length")),
            ("group_separation", _quantity(args, "group_separation", "length")),
            ("aircraft_speed", _quantity(args, "aircraft_speed", "speed")),
            ("margin", _quantity(args, "margin", "length")),
            ("arrival_height", _quantity(args, "arrival_height", "length")),
            ("min_interval", _quantity(args, "min_interval", "time")),
        )
        if value is not None
    }
    plan = plan_spot(
        groups,
        wind,
        exit_altitude=ground + height,
        ground_altitude=ground,
        jump_run=jump_run,
        offset=_quantity(args, "offset", "length") or 0.0,
        atmosphere=air,
        flying_side=args.flying_side,
        **options,
    )
    for warning in plan.warnings:
        print(f"skydyn spot: warning: {warning_text(warning.message, args.units)}", file=sys.stderr)
    print(json.dumps(plan.to_dict()) if args.json else plan_text(plan, args.units))
    if args.plot:
        from ..plotting.jump import save_figure
        from ..plotting.spot import figure_spot

        save_figure(figure_spot(plan, args.units), args.plot)
        print(f"wrote {args.plot}", file=sys.stderr if args.json else sys.stdout)
    return 0


#: A distance or speed in a plan's warning, as it states them (``1805 m``, ``12.3 m/s``).
_WARNED = re.compile(r"(?<![\w.])(-?\d+(?:\.\d+)?) (m/s|m)\b(?!\^)")


def warning_text(message: str, units: str) -> str:
    """A plan's warning with its distances and speeds in ``units``, at the plan's own precision
    (whole feet, as its table prints them; a speed to a tenth): a warning is read, not re-entered,
    so it rounds where an input error's restatement keeps every digit."""
    if units == "si":
        return message

    def restated(match: re.Match[str]) -> str:
        value, unit = float(match[1]), match[2]
        if unit == "m":
            return format_quantity(value, "length", units)
        return format_quantity(value, "speed", units, 1)

    return restate_message(_WARNED.sub(restated, message), units)


def _along(distance: float | None, units: str) -> str:
    if distance is None:
        return "none"
    where = "past" if distance >= 0.0 else "before"
    return f"{format_quantity(abs(distance), 'length', units)} {where}"


def plan_text(plan: Any, units: str) -> str:
    """The plan for a jumpmaster, in ``units`` (si or imperial)."""

    def length(value: float) -> str:
        return format_quantity(value, "length", units)

    unit = "ft" if units == "imperial" else "m"
    speed = (
        f"{plan.ground_speed / KNOT:.0f} kt"
        if units == "imperial"
        else format_quantity(plan.ground_speed, "speed", units)
    )
    lines = [
        f"skydyn spot: jump run {plan.jump_run:.0f} deg (aircraft heading {plan.aircraft_heading:.0f} "
        f"deg, ground speed {speed}), exit {length(plan.exit_altitude - plan.ground_altitude)} above "
        f"the ground, offset {length(plan.offset)} right of the target",
        (
            f"  green light {_along(plan.green_light, units)} the target, red light "
            f"{_along(plan.red_light, units)} the target"
            if plan.green_light is not None and plan.red_light is not None
            else "  no green or red light: no exit point lets every group reach the target"
        )
        + f" (the canopies reach {length(plan.arrival_height)} over it with {length(plan.margin)} to spare)",
        "",
        f"  {'group':<12} {'exit [' + unit + ']':>14} {'after green':>11} {'interval':>8} "
        f"{'opens [' + unit + '] east, north':>24} {'opening alt':>11} {'reach margin':>12}",
    ]
    for k, spot in enumerate(plan.groups):
        opening = ", ".join(length(x).split()[0] for x in spot.opening_point)
        interval = "" if spot.interval is None else f"{spot.interval:.1f} s"
        where = _along(spot.exit_distance, units).replace(" " + unit, "")
        name = f"{k + 1} {spot.group.label}"
        altitude = length(spot.flight.opening_altitude - plan.ground_altitude)
        short = "" if spot.reaches else "  SHORT"
        lines.append(
            f"  {name:<12} {where:>14} {spot.exit_time:>9.1f} s {interval:>8} {opening:>24} "
            f"{altitude:>11} {length(spot.reach_margin):>12}{short}"
        )
    lines.append("")
    lines.append(
        "  exit: distance along the run past (or before) the point abeam the target; opening altitude "
        "above the ground"
    )
    plans = [(k, spot) for k, spot in enumerate(plan.groups) if spot.flight.freefall_heading is not None]
    for k, spot in plans:
        legs = flight_plan_legs(spot.flight.freefall_heading, spot.flight.freefall_turns, units)
        lines.append(f"  {k + 1} {spot.group.label} flies {legs} (heights above the ground)")
    return "\n".join(lines)
