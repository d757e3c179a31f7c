"""``skydyn log``: a logged jump's summary from a FlySight log alone; ``skydyn log fit`` its scenario."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from ..io.files import atomic_write
from ..io.scenario_file import in_units
from ..io.units import format_quantity, parse_quantity
from .options import add_units_option

if TYPE_CHECKING:
    from ..logs.report import LogAnalysis

EXAMPLES = """examples:
  skydyn log 18-12-08.CSV                     the jump's events, drag areas and speed score
  skydyn log TRACK.CSV --units imperial --plot jump.png
  skydyn log 18-12-08.CSV --mass 190lb --json
  skydyn log fit 18-12-08.CSV --out jump.toml && skydyn simulate jump.toml
"""


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "log",
        help="a FlySight log's jump: events, drag areas, speed score; 'log fit' writes its scenario",
        description="Read a FlySight 1 CSV or FlySight 2 TRACK.CSV and print the jump it holds: exit, "
        "maximum vertical speed, deployment, canopy opening, landing, the ground, the drag areas by "
        "segment and, for a speed jump, the score. 'skydyn log fit LOG --out FILE' writes a scenario "
        "file reproducing the jump's vertical part.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "words", nargs="+", metavar="[fit] LOG", help="the log, after 'fit' to write a scenario"
    )
    parser.add_argument(
        "--mass", default="80", metavar="M", help="exit weight (units allowed; default 80 kg)"
    )
    parser.add_argument(
        "--temperature-offset", default="0", metavar="DT", help="the day's offset from the 1976 standard [K]"
    )
    parser.add_argument(
        "--ground-elevation", metavar="H", help="the landing area's elevation above sea level"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object (SI)")
    parser.add_argument(
        "--plot", metavar="FILE", help="plot altitude, speeds and the ground track (.png, .svg, .pdf)"
    )
    parser.add_argument("--out", metavar="FILE", help="with 'fit': the scenario file to write")
    add_units_option(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    words = list(args.words)
    fit = words[0] == "fit" and len(words) == 2
    if len(words) != (2 if fit else 1):
        args.subparser.error("give one log, or 'fit' and one log")
    units = args.units or "si"
    args.resolved_units = units  # errors are restated in the units the user reads
    mass = parse_quantity("mass", in_units(args.mass, "mass", units), "mass")
    offset = parse_quantity(
        "temperature_offset",
        in_units(args.temperature_offset, "temperature_difference", units),
        "temperature_difference",
    )
    ground = None
    if args.ground_elevation is not None:
        ground = parse_quantity(
            "ground_elevation", in_units(args.ground_elevation, "length", units), "length"
        )
    from ..logs.report import analyse_log, scenario_toml

    if args.plot:
        from ..plotting.jump import check_plot_path

        check_plot_path(args.plot)
    analysis = analyse_log(words[-1], mass, temperature_offset=offset, ground_elevation=ground)
    if fit:
        text = scenario_toml(analysis)
        if args.out:
            atomic_write(args.out, text)
            print(f"wrote {args.out}")
        else:
            print(text, end="")
    elif args.json:
        print(json.dumps(summary_dict(analysis)))
    else:
        print(summary_text(analysis, units))
    if args.plot:
        from ..plotting.logs import save_log_plot

        save_log_plot(analysis, args.plot, units)
        print(f"wrote {args.plot}")
    return 0


def summary_dict(analysis: LogAnalysis) -> dict[str, Any]:
    """The summary as plain JSON values, SI units, heights above mean sea level."""
    e, s = analysis.events, analysis.score
    out: dict[str, Any] = {
        "source": analysis.track.source,
        "flysight_version": analysis.track.version,
        "fixes": len(analysis.track),
        "skipped_rows": analysis.track.skipped_rows,
        "freefall": e.freefall,
    }
    for name in (
        "exit_time", "exit_altitude", "max_vertical_speed", "max_vertical_speed_time",
        "max_vertical_speed_altitude", "deploy_time", "deploy_altitude", "deploy_speed",
        "opening_time", "opening_altitude", "landing_time", "ground_elevation",
    ):  # fmt: skip
        out[name] = getattr(e, name)
    out["freefall_time"], out["canopy_time"] = e.freefall_time, e.canopy_time
    out["mass"], out["temperature_offset"] = analysis.mass, analysis.temperature_offset
    out["drag_segments"] = [
        {
            k: getattr(f, k)
            for k in ("start", "end", "top", "bottom", "drag_area", "uncertainty", "rms_residual")
        }
        for f in analysis.segments
    ]
    out["speed_score"] = s.score if analysis.is_speed_jump else None
    out["speed_score_valid"] = s.valid if analysis.is_speed_jump else None
    out["speed_score_notes"] = list(s.reasons) if analysis.is_speed_jump else []
    out["wind"] = (
        None if analysis.wind is None else {"east": analysis.wind.east, "north": analysis.wind.north}
    )
    p = analysis.polar
    out["canopy"] = (
        None
        if p is None
        else {"airspeed": p.airspeed, "sink_rate": p.sink_rate, "glide_ratio": p.glide_ratio}
    )
    out["notes"] = list(e.notes)
    return out


def summary_text(analysis: LogAnalysis, units: str = "si") -> str:
    """The summary as printed by ``skydyn log``."""
    track, e = analysis.track, analysis.events
    lines = [
        f"skydyn log: {track.source}: FlySight {track.version}, {track.rate:.0f} Hz, {len(track)} fixes"
        f" ({track.skipped_rows} rows skipped), {track.start_utc:%Y-%m-%d %H:%M:%S} UTC"
    ]
    ground = e.ground_elevation

    def height(h: float | None) -> str:
        return "" if h is None or ground is None else format_quantity(h - ground, "length", units, 0)

    def speed(v: float | None) -> str:
        return "" if v is None else format_quantity(v, "speed", units, 1)

    if e.freefall and e.exit_time is not None:
        lines.append(f"\n  {'event':<20}{'time [s]':>10}  {'height AGL':>12}  {'vertical speed':>15}")
        rows = [
            ("exit", e.exit_time, e.exit_altitude, 0.0),
            (
                "max vertical speed",
                e.max_vertical_speed_time,
                e.max_vertical_speed_altitude,
                e.max_vertical_speed,
            ),
            ("deployment", e.deploy_time, e.deploy_altitude, e.deploy_speed),
            ("canopy open", e.opening_time, e.opening_altitude, None),
            ("landing", e.landing_time, ground, None),
        ]
        for name, at, h, v in rows:
            shown = "" if at is None else f"{at - e.exit_time:.2f}"
            lines.append(f"  {name:<20}{shown:>10}  {height(h):>12}  {speed(v):>15}")
        ff = "" if e.freefall_time is None else f"freefall time {e.freefall_time:.1f} s"
        canopy = "" if e.canopy_time is None else f", canopy time {e.canopy_time:.1f} s"
        lines.append(f"\n  {ff}{canopy}")
    if ground is not None:
        lines.append(f"  ground elevation {format_quantity(ground, 'length', units, 1)} above sea level")
    if analysis.segments:
        lines.append(
            f"  drag areas for {format_quantity(analysis.mass, 'mass', units, 1)}"
            " (by segment of the freefall):"
        )
        for f in analysis.segments:
            lines.append(
                f"    {f.start - (e.exit_time or 0.0):5.1f}–{f.end - (e.exit_time or 0.0):5.1f} s, "
                f"{height(f.top)} to {height(f.bottom)}: "
                f"{format_quantity(f.drag_area, 'area', units, 4)} ± "
                f"{format_quantity(f.uncertainty, 'area', units, 4)}"
            )
        from ..logs.report import calibrated_drag_area

        try:
            one = calibrated_drag_area(analysis)
            lines.append(
                f"    one drag area for the whole freefall time: {format_quantity(one, 'area', units, 4)}"
            )
        except ValueError:
            pass
    s = analysis.score
    if analysis.is_speed_jump and s.score is not None:
        verdict = "valid" if s.valid else "not valid"
        error = "" if s.max_score_error is None else format_quantity(s.max_score_error, "speed", units, 2)
        lines.append(
            f"  speed score {format_quantity(s.score, 'speed', units, 2)} ({s.score * 3.6:.2f} km/h), "
            f"{verdict}; largest score error {error}"
        )
        lines += [f"    {reason}" for reason in s.reasons]
    if analysis.wind is not None:
        w = analysis.wind
        lines.append(
            f"  wind under canopy {format_quantity(w.speed, 'speed', units, 1)} from {w.direction:.0f}°"
            f" ({w.turns} turn(s))"
        )
    if analysis.polar is not None:
        p = analysis.polar
        corrected = "wind removed" if p.wind_corrected else "no turns: ground speeds, wind not removed"
        lines.append(
            f"  canopy trim: airspeed {format_quantity(p.airspeed, 'speed', units, 1)}, sink "
            f"{format_quantity(p.sink_rate, 'speed', units, 1)}, glide {p.glide_ratio:.2f} ({corrected})"
        )
    lines += [f"  note: {note}" for note in e.notes]
    return "\n".join(lines)
