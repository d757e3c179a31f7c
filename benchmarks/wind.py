"""What horizontal motion costs: jumps with and without wind, in the same run.

For 2 000 jumps of random canopy areas (15-33 m^2) and exit altitudes (3 000-6 000 m) through the
compiled core in summary mode, the best of five repeats:

- calm: the paper's model, integrated on the vertical two components;
- wind: the same jumps in a 10 m/s wind from 270° with the aircraft at 40 m/s (six components);
- gliding: the same jumps under a ram-air main on the sport polar, flown in a landing pattern.

Reported as RK4 steps per second and as the ratio of each jump's cost to the calm one's.
``python benchmarks/wind.py [--tree PATH] [--rounds N]``: ``--tree`` times the calm jumps of another
checkout's ``src`` (an earlier version) and of this one, each in fresh processes taken in turn
(N rounds), for the cost before horizontal motion existed.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
N, REPEAT = 2000, 5


def scenarios(kind: str, n: int = N, seed: int = 1) -> list:
    from skydyn import Canopy, Scenario

    rng = np.random.default_rng(seed)
    areas, exits = rng.uniform(15.0, 33.0, n), rng.uniform(3000.0, 6000.0, n)
    if kind == "calm":
        return [
            Scenario(canopies=(Canopy(area=a),), exit_altitude=h) for a, h in zip(areas, exits, strict=True)
        ]
    from skydyn.models.flight import Aircraft, Steering
    from skydyn.models.polar import SPORT_RAM_AIR
    from skydyn.models.wind import WindProfile

    wind, aircraft = WindProfile.constant(10.0, 270.0), Aircraft(40.0, 270.0)
    made = []
    for a, h in zip(areas, exits, strict=True):
        canopy = Canopy(area=a) if kind == "wind" else Canopy.ram_air(a * 0.6, SPORT_RAM_AIR, 0.93, 0.4, 0.5)
        made.append(
            Scenario(canopies=(canopy,), exit_altitude=h, wind=wind, aircraft=aircraft, steering=Steering())
        )
    return made


def rate(kind: str) -> tuple[float, float]:
    """(seconds per jump, RK4 steps per second) of the compiled core on packed arrays."""
    from skydyn.core.pack import compile_scenarios
    from skydyn.core.run import run_packed

    batch = compile_scenarios(scenarios(kind), 0.05, 3000.0)
    run_packed(batch)  # compiled and warm
    best = np.inf
    for _ in range(REPEAT):
        start = time.perf_counter()
        out = run_packed(batch)[0]
        best = min(best, time.perf_counter() - start)
    from skydyn.core import layout as L

    steps = float(np.sum(out[:, L.O_STEPS]))
    return best / N, steps / best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tree", help="another checkout whose calm jumps to time, for the cost before")
    parser.add_argument("--rounds", type=int, default=5, help="rounds of fresh processes")
    parser.add_argument("--kind", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.kind:  # a fresh process timing one kind, for --tree
        print(json.dumps(rate(args.kind)))
        return
    print(f"{N} jumps, best of {REPEAT}, {os.cpu_count()} CPUs")
    calm = rate("calm")
    for kind in ("calm", "wind", "gliding"):
        per_jump, steps = calm if kind == "calm" else rate(kind)
        cost = per_jump / calm[0]
        print(f"  {kind:<8} {per_jump * 1e3:8.3f} ms a jump {steps / 1e6:6.2f} M steps/s {cost:5.2f} x calm")
    if args.tree:
        # Each tree's calm jumps in fresh processes, taken in turn so that both meet the same load;
        # the best of each (the least disturbed).
        here = str(ROOT)
        old, new = [], []
        for _ in range(args.rounds):
            old.append(_tree_rate(args.tree))
            new.append(_tree_rate(here))
        before, now = min(old), min(new)
        print(
            f"  calm, best of {args.rounds} fresh processes: {args.tree} {before[0] * 1e3:.3f} ms a jump, "
            f"this checkout {now[0] * 1e3:.3f} ms: {now[0] / before[0]:.3f} x"
        )


def _tree_rate(tree: str) -> tuple[float, float]:
    env = {**os.environ, "PYTHONPATH": str(Path(tree) / "src")}
    code = [sys.executable, str(Path(__file__).resolve()), "--kind", "calm"]
    per_jump, steps = json.loads(
        subprocess.run(code, env=env, capture_output=True, text=True, check=True).stdout
    )
    return per_jump, steps


if __name__ == "__main__":
    main()
