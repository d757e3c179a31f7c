"""``skydyn montecarlo``: a jump with uncertain parameters, sampled and summarised."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import Any

from ..checks import ParameterError
from ..io.files import atomic_folder, atomic_write
from ..io.scenario_file import ScenarioFile
from ..spec import check_alternatives, merge
from .options import Study, add_jump_options, add_units_option, check_outputs, spec_from_args, warn

EXAMPLES = """examples:
  skydyn montecarlo jump.toml --samples 100000 --seed 1
  skydyn montecarlo jump.toml --threshold impact_speed=7 --threshold "peak_deceleration_g=6 g" --out mc/
  skydyn montecarlo jump.toml --samples-parquet samples.parquet --json
  skydyn montecarlo jump.toml --scheduler tcp://10.0.0.5:8786      on a Dask cluster
  skydyn montecarlo jump.toml --units imperial --threshold impact_speed=15     15 mph

--units imperial (or the file's units = "imperial") prints the tables and draws the plots in ft,
lb, ft^2 and mph and reads bare threshold numbers in them; --json, montecarlo.json and the sample
files stay SI.

The file's [montecarlo] table gives the distributions, e.g.
  [montecarlo]
  samples = 100000
  seed = 1
  thresholds = { impact_speed = "7 m/s", peak_deceleration_g = 6 }
  mass = { distribution = "normal", mean = "190 lb", sd = "10 lb" }
  deploy_altitude = { distribution = "truncnormal", mean = "3000 ft", sd = "200 ft", low = "2000 ft" }
  canopy_area = { distribution = "choice", values = ["150 sqft", "170 sqft", "190 sqft"] }
  wind_levels = { speed_sd = "5 kt", direction_sd = 20 }      each level of a winds table or bulletin
Distributions: normal (mean, sd), truncnormal (mean, sd, low and/or high), uniform (low, high),
lognormal (median and sigma of ln x, or mean and sd of x), triangular (low, mode, high),
choice (values, optional weights). Options given here override the file; --samples and --seed too.
A distribution that can draw a value outside its parameter's valid range (a normal's tails are
checked 8 sd out) is an error before any jump runs: use truncnormal with low and high.
"""


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "montecarlo",
        help="sample uncertain parameters and summarise the outcomes",
        description="Run a Monte Carlo study of a jump: draw the [montecarlo] table's distributions, "
        "simulate every sample, print percentiles of impact speed, opening deceleration, max speed, "
        "freefall and landing times with 95 % intervals, and the probability of exceeding thresholds.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_jump_options(parser)
    study = parser.add_argument_group("study")
    study.add_argument(
        "--samples",
        type=_count,
        metavar="N",
        help="number of samples, at most 10 million (default: the file's)",
    )
    study.add_argument("--seed", type=int, metavar="N", help="random seed (default: the file's, else 0)")
    study.add_argument(
        "--threshold",
        action="append",
        default=[],
        metavar="OUTCOME=VALUE",
        help="report P(outcome > value), e.g. impact_speed=7 or 'impact_speed=15 mph'; a bare number "
        "is in the units of --units (repeatable)",
    )
    study.add_argument(
        "--density",
        choices=("exact", "interpolated"),
        default="exact",
        help="the atmosphere's density formula, or cubic cells fitted to it within 1e-10 (faster)",
    )
    study.add_argument(
        "--within",
        metavar="DISTANCE",
        help="on a jump that moves horizontally, report the probability of landing within DISTANCE "
        "of the target, e.g. 100m or 300ft; a bare number is in the units of --units (default 50 m)",
    )
    run_on = parser.add_argument_group("where it runs")
    run_on.add_argument("--workers", type=int, metavar="N", help="local worker threads (default: every core)")
    run_on.add_argument(
        "--scheduler", metavar="ADDRESS", help="a Dask scheduler, e.g. tcp://host:8786 (needs skydyn[dask])"
    )
    output = parser.add_argument_group("output")
    add_units_option(output)
    output.add_argument(
        "--json", action="store_true", help="print the statistics as one JSON object (SI, whatever --units)"
    )
    output.add_argument(
        "--out",
        metavar="DIR",
        help="write montecarlo.txt (in --units), montecarlo.json (SI) and the plots (in --units) into DIR",
    )
    files = output.add_mutually_exclusive_group()
    files.add_argument(
        "--samples-csv", metavar="FILE", help="write every sample, inputs and outcomes, as CSV (SI)"
    )
    files.add_argument(
        "--samples-parquet", metavar="FILE", help="write every sample as Parquet (SI; needs pyarrow)"
    )
    output.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(run=run)


def _count(text: str) -> int:
    """A number of samples: a whole number, also written 1e6 or 100_000."""
    try:
        number = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid number of samples: {text!r}") from None
    if not number.is_integer():
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number")
    return int(number)


def _thresholds(items: list[str], system: str) -> dict[str, float]:
    """The --threshold options [SI]: bare numbers in the units of ``system`` (g for the deceleration)."""
    from ..studies.montecarlo.settings import parse_threshold

    thresholds = {}
    for item in items:
        name, separator, value = item.partition("=")
        if not separator or not value.strip():
            raise ParameterError(f"--threshold {item!r}: give OUTCOME=VALUE, e.g. impact_speed=7")
        name = name.strip().replace("-", "_")
        thresholds[name] = parse_threshold(name, value.strip(), system)
    return thresholds


def _within(text: str | None, system: str) -> float:
    """The --within distance [m]: a bare number in the units of ``system``; default 50 m."""
    from ..io.scenario_file import in_units
    from ..io.units import parse_quantity
    from ..studies.montecarlo.landing import DEFAULT_WITHIN

    if text is None:
        return DEFAULT_WITHIN
    return parse_quantity("--within", in_units(text, "length", system), "length")


def run(args: argparse.Namespace) -> int:
    """The command, its errors in the units of --units (or the file's): see :func:`restate_message`."""
    from ..io.units import restate_message

    try:
        return _run(args)
    except ParameterError as error:
        raise ParameterError(restate_message(str(error), getattr(args, "units", None) or "si")) from None


def _run(args: argparse.Namespace) -> int:
    # Imported here, not at start-up: the other commands do not pay for it.
    from ..studies.montecarlo import MonteCarloSettings, parse_montecarlo, run_montecarlo

    found: list[MonteCarloSettings] = []

    def study(document: ScenarioFile | None, typed: dict[str, Any], labels: dict[str, str]) -> Study:
        settings = (
            parse_montecarlo(document.montecarlo, document.units or "si")
            if document
            else MonteCarloSettings(())
        )
        # Options typed here override the file, its distributions too: --mass 80 fixes the mass.
        kept = merge(dict.fromkeys(d.field for d in settings.distributions), dict.fromkeys(typed))
        distributions = tuple(d for d in settings.distributions if d.field in kept and d.field not in typed)
        if settings.distributions and not distributions and settings.wind_levels is None:
            dropped = ", ".join(f"montecarlo.{d.field}" for d in settings.distributions)
            raise ParameterError(
                f"nothing varies: the options given here ({', '.join(labels.values())}) replace the "
                f"file's {dropped}"
            )
        in_file = {d.field: f"montecarlo.{d.field}" for d in distributions}
        check_alternatives(in_file)
        found.append(dataclasses.replace(settings, distributions=distributions))
        return Study(in_file, {}, {d.field: d.typical() for d in distributions})

    spec, _ = spec_from_args(args, study)
    check_outputs(args, files=("samples-csv", "samples-parquet"), folders=("out",))
    settings = found[0]
    if not settings.distributions and settings.wind_levels is None:
        raise ParameterError(
            "nothing varies: give the scenario file a [montecarlo] table of distributions "
            "(see 'skydyn montecarlo --help')"
        )
    samples = args.samples if args.samples is not None else settings.samples
    if samples is None:
        raise ParameterError("give the number of samples: --samples N, or samples = N in [montecarlo]")
    seed = args.seed if args.seed is not None else settings.seed if settings.seed is not None else 0
    if args.samples_parquet:  # refuse before a long run rather than after it
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            from ..engine import OptionalDependencyError

            raise OptionalDependencyError(
                "--samples-parquet needs pyarrow, which is not installed: pip install 'skydyn[parquet]'"
            ) from None
    result = run_montecarlo(
        spec,
        settings.distributions,
        samples,
        seed,
        {**settings.thresholds, **_thresholds(args.threshold, args.units)},
        workers=args.workers,
        client=args.scheduler,
        progress=not args.no_progress and sys.stderr.isatty(),
        density=args.density,
        within=_within(args.within, args.units),
        wind_levels=settings.wind_levels,
    )
    warn("montecarlo", spec.warnings())
    if args.json:
        print(json.dumps(result.to_dict()))
    else:
        print(result.table(args.units))
    if args.samples_csv:
        result.to_csv(args.samples_csv)
    if args.samples_parquet:
        result.to_parquet(args.samples_parquet)
    if args.out:
        from ..studies.montecarlo import OUTPUTS

        owned = ["montecarlo.txt", "montecarlo.json"]
        owned += [f"{name}-{kind}.png" for name in OUTPUTS for kind in ("histogram", "ecdf")]
        owned.append("landing-scatter.png")
        with atomic_folder(args.out, owned) as out:
            atomic_write(out / "montecarlo.txt", result.table(args.units, width=80) + "\n")
            atomic_write(out / "montecarlo.json", json.dumps(result.to_dict(), indent=1) + "\n")
            result.plots(out, args.units)
    return 0
