"""Speed of ``skydyn spot``: a load of 8 groups (6 kinds) on a warm cache.

Measured on this machine, best of several repeats; nothing here is a test and no figure is asserted.

(a) In one process: the imports, loading the compiled core from its cache (the first plan), then
    ``plan_spot`` warm — the whole plan, and the rest of it once the batch of canopy-ring jumps
    (16 headings per kind through the engine) is given: the windows, lights and intervals.
(b) ``skydyn spot`` as a fresh process (interpreter start, imports, the core's cache, the plan and
    the text) with a constant wind, with a winds table (whose units load pint's registry), and
    ``--help`` (start and imports only).

Usage: ``python benchmarks/spot.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LOAD = "belly:4,freefly:2,belly:1,tracking:1,student:1,wingsuit:1,tandem:1,tandem:1"
WIND = ["--wind-table", str(ROOT / "benchmarks" / "spot-winds.csv")]


def best_of(function, repeat: int) -> float:
    """The shortest of ``repeat`` wall times of ``function()`` [s]."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def in_process(repeat: int) -> None:
    start = time.perf_counter()
    from skydyn.constants import FOOT
    from skydyn.models.wind import WindProfile
    from skydyn.studies.spotting import parse_load, plan_spot
    from skydyn.studies.spotting import plan as plan_module

    imported = time.perf_counter() - start
    wind = WindProfile.from_reports(
        [0.0, 1000.0, 3000.0, 4500.0], [4.0, 8.0, 15.0, 20.0], [250.0, 260.0, 270.0, 280.0]
    )
    load = parse_load(LOAD)
    start = time.perf_counter()
    plan_spot(parse_load("belly:1"), wind, exit_altitude=13500 * FOOT, headings=8)
    loaded = time.perf_counter() - start
    whole = best_of(lambda: plan_spot(load, wind, exit_altitude=13500 * FOOT), repeat)
    original = plan_module.fly_kinds
    flights: dict = {}

    def keep(*args, **kwargs):
        flights["result"] = original(*args, **kwargs)
        return flights["result"]

    plan_module.fly_kinds = keep
    try:
        plan_spot(load, wind, exit_altitude=13500 * FOOT)
    finally:
        plan_module.fly_kinds = original
    plan_module.fly_kinds = lambda *args, **kwargs: flights["result"]
    try:
        rest = best_of(lambda: plan_spot(load, wind, exit_altitude=13500 * FOOT), repeat)
    finally:
        plan_module.fly_kinds = original
    print(f"  imports (skydyn, numba, numpy)                 {imported * 1e3:8.1f} ms")
    print(f"  loading the compiled core from its cache       {loaded * 1e3:8.1f} ms (first plan, 8 jumps)")
    print(f"  plan_spot, 8 groups, 6 kinds, warm             {whole * 1e3:8.1f} ms")
    print(f"    of which the rest, the rings given           {rest * 1e3:8.1f} ms")


def fresh_process(repeat: int) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    command = [sys.executable, "-m", "skydyn.cli", "spot", "--groups", LOAD]
    subprocess.run([*command, *WIND], env=env, check=True, capture_output=True)  # a warm cache

    def run(extra: list[str]) -> float:
        return best_of(
            lambda: subprocess.run([*command, *extra], env=env, check=True, capture_output=True), repeat
        )

    rows = (
        ("skydyn spot --wind 15@270 (fresh process)", ["--wind", "15@270"]),
        ("skydyn spot --wind-table (units: pint loads)", WIND),
        ("skydyn spot --help (start and imports)", ["--help"]),
    )
    for name, extra in rows:
        print(f"  {name:<46} {run(extra) * 1e3:8.1f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    print(f"skydyn spot benchmark ({os.cpu_count()} CPUs)")
    in_process(args.repeat)
    fresh_process(args.repeat)


if __name__ == "__main__":
    main()
