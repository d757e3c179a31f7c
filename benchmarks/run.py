"""Speed benchmarks of skydyn's compiled engine; ``make bench`` runs them.

Every figure is measured in the same run as the figure it is compared with, on
this machine, as the best of several repeats (the least disturbed by other
processes). Nothing here is a test: no figure is asserted.

(a) One jump, warm: the paper's jump (exit 5 000 m, 25 m^2, RK4, dt 0.05 s) by the
    compiled core in summary mode (``skydyn.engine.simulate_summary``) and in series mode
    (``skydyn.simulate``, the time series recorded), by the interpreted core (the same code
    run by Python), by a plain pure-Python RK4 loop of the same model written below, and by
    scipy's ``solve_ivp`` DOP853 with events at a tolerance matched to RK4's accuracy.
(b) Batches of 10^4 and 10^5 jumps of random canopy areas (15-33 m^2) and exit
    altitudes (3 000-6 000 m), in RK4 steps per second: the core alone on packed
    arrays, on one core and on all cores through worker threads; and end to end
    (building the Scenario objects and packing them included), in a fresh process that
    also reports its peak resident memory; and from a study's spec, packed without per-jump
    objects (``skydyn.engine.varied``), alone and as a whole Monte Carlo study.
(c) The wall time of a cold ``skydyn simulate --json`` process, and where its
    import time goes (``python -X importtime``).
(d) A Monte Carlo study of 10^5 samples, its wall time and peak memory.

Usage: ``python benchmarks/run.py [--quick] [--markdown FILE]``; ``--quick``
divides the batch sizes by ten.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import textwrap
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
RESULTS: list[tuple[str, str, str]] = []


def record(name: str, value: str, note: str = "") -> None:
    RESULTS.append((name, value, note))
    print(f"  {name:<62} {value:>16}  {note}", flush=True)


def best_of(function, repeat: int) -> float:
    """The shortest of ``repeat`` wall times of ``function()`` [s]."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


# --- (a) one jump ----------------------------------------------------------------------------------

# The paper's model (Kosaido, Saptaji & Wibowo 2026, Table 1) with NASA Glenn's atmosphere, written
# as plainly as Python allows: the baseline a reader would write first.
MASS, G, JUMPER_CDA, CANOPY_CDA = 80.0, 9.81, 0.7, 1.5 * 25.0
DEPLOY, LINE_STRETCH, TAU, EXIT = 500.0, 0.5, 0.8, 5000.0


def nasa_glenn_density(h: float) -> float:
    if h < 11000.0:
        t = 288.14 - 0.00649 * h
        p = 101.29e3 * (t / 288.08) ** 5.256
    elif h < 25000.0:
        t = 216.64
        p = 22.65e3 * math.exp(1.73 - 0.000157 * h)
    else:
        t = 216.64 + 0.00299 * (h - 25000.0)
        p = 2.488e3 * (t / 216.6) ** -11.388
    return p / (286.9 * t)


def plain_python_jump(dt: float = 0.05) -> tuple[float, float, float]:
    """RK4 of the paper's jump; deployment and ground read at step ends. (max speed, impact, time)."""
    t, h, v = 0.0, EXIT, 0.0
    stretch = math.inf
    max_speed = 0.0

    def accel(t: float, h: float, v: float) -> float:
        s = t - stretch
        area = JUMPER_CDA + (CANOPY_CDA * (1.0 - math.exp(-s / TAU)) if s > 0.0 else 0.0)
        return G - area * nasa_glenn_density(h) * v * abs(v) / (2.0 * MASS)

    while h > 0.0:
        if stretch == math.inf and h <= DEPLOY:
            stretch = t + LINE_STRETCH
        a1 = accel(t, h, v)
        a2 = accel(t + dt / 2, h - dt / 2 * v, v + dt / 2 * a1)
        v2 = v + dt / 2 * a1
        a3 = accel(t + dt / 2, h - dt / 2 * v2, v + dt / 2 * a2)
        v3 = v + dt / 2 * a2
        a4 = accel(t + dt, h - dt * v3, v + dt * a3)
        v4 = v + dt * a3
        h -= dt / 6 * (v + 2 * v2 + 2 * v3 + v4)
        v += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        t += dt
        max_speed = max(max_speed, v)
    return max_speed, v, t


def dop853_jump(rtol: float, atol: float) -> tuple[float, float, float]:
    """The same jump by scipy's DOP853, in three segments ended by located events."""
    from scipy.integrate import solve_ivp

    def rhs(stretch: float):
        def f(t: float, y: np.ndarray) -> list[float]:
            s = t - stretch
            area = JUMPER_CDA + (CANOPY_CDA * -math.expm1(-s / TAU) if s > 0.0 else 0.0)
            return [-y[1], G - area * nasa_glenn_density(y[0]) * y[1] * abs(y[1]) / (2.0 * MASS)]

        return f

    def at(altitude: float):
        def event(t: float, y: np.ndarray) -> float:
            return y[0] - altitude

        event.terminal, event.direction = True, -1
        return event

    def speed_maximum(t: float, y: np.ndarray) -> float:
        return rhs(math.inf)(t, y)[1]

    options = {"method": "DOP853", "rtol": rtol, "atol": atol}
    freefall = solve_ivp(
        rhs(math.inf), (0.0, 3000.0), [EXIT, 0.0], events=[at(DEPLOY), speed_maximum], **options
    )
    t1, y1 = freefall.t_events[0][0], freefall.y_events[0][0]
    max_speed = float(freefall.y_events[1][0][1])
    delay = solve_ivp(rhs(t1 + LINE_STRETCH), (t1, t1 + LINE_STRETCH), y1, **options)
    canopy = solve_ivp(
        rhs(t1 + LINE_STRETCH), (t1 + LINE_STRETCH, 3000.0), delay.y[:, -1], events=[at(0.0)], **options
    )
    return max_speed, float(canopy.y_events[0][0][1]), float(canopy.t_events[0][0])


def _interpreted_jump(scenario) -> None:
    from skydyn.core import layout
    from skydyn.core.interpreted import interpreted_drivers
    from skydyn.core.pack import compile_scenarios

    batch = compile_scenarios([scenario], 0.05, 3000.0)
    interpreted_drivers().simulate_jumps(*batch.arrays(), np.empty((1, layout.N_OUT)), np.empty(1, np.int64))


def bench_one_jump(repeat: int) -> None:
    from skydyn import simulate
    from skydyn.engine import simulate_summary
    from skydyn.studies.paper import paper_scenario

    print("(a) one jump, warm: the paper's jump, exit 5 000 m, 25 m^2, RK4 dt 0.05 s, summary only")
    scenario = paper_scenario()
    simulate_summary(scenario)  # load the kernel
    simulate_summary(scenario, density="interpolated")
    engine = best_of(lambda: simulate_summary(scenario), repeat * 10)
    interpolated = best_of(lambda: simulate_summary(scenario, density="interpolated"), repeat * 10)
    simulate(scenario)
    series = best_of(lambda: simulate(scenario), repeat * 10)
    interpreted = best_of(lambda: _interpreted_jump(scenario), max(2, repeat // 2))
    loop = best_of(plain_python_jump, repeat)
    # DOP853 at the loosest tolerance whose worst relative error (max speed, impact speed, landing
    # time, against DOP853 at 1e-13) is no larger than RK4's at dt = 0.05 s.
    reference = dop853_jump(1e-13, 1e-12)
    rk4 = simulate_summary(scenario)

    def worst(got: tuple[float, float, float]) -> float:
        return max(abs(g / r - 1.0) for g, r in zip(got, reference, strict=True))

    target = worst((rk4.max_speed, rk4.impact_speed, rk4.landing_time))
    chosen, error = 1e-12, math.nan
    for rtol in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12):
        error = worst(dop853_jump(rtol, rtol * 1e-2))
        if error <= target:
            chosen = rtol
            break
    dop = best_of(lambda: dop853_jump(chosen, chosen * 1e-2), repeat)
    record("core, one jump, summary mode, exact density", f"{engine * 1e3:.3f} ms")
    record("core, one jump, summary mode, interpolated density", f"{interpolated * 1e3:.3f} ms")
    record("core, one jump, series mode (skydyn.simulate)", f"{series * 1e3:.3f} ms")
    record(
        "plain pure-Python RK4 loop of the same model",
        f"{loop * 1e3:.1f} ms",
        f"core {loop / engine:.1f}x faster (exact), {loop / interpolated:.1f}x (interpolated)",
    )
    record(
        f"scipy solve_ivp DOP853 with events, rtol {chosen:g}",
        f"{dop * 1e3:.1f} ms",
        f"core {dop / engine:.1f}x faster; worst relative error {error:.1e}, RK4's {target:.1e}",
    )
    record(
        "interpreted core (the same code run by Python)",
        f"{interpreted * 1e3:.1f} ms",
        f"compiled {interpreted / engine:.0f}x faster",
    )


# --- (b) batches ---------------------------------------------------------------------------------


def varied_scenarios(n: int, seed: int = 1):
    """n paper jumps with random canopy areas [m^2] and exit altitudes [m], lazily."""
    from skydyn.studies.paper import paper_scenario

    rng = np.random.default_rng(seed)
    areas, exits = rng.uniform(15.0, 33.0, n), rng.uniform(3000.0, 6000.0, n)
    return (paper_scenario(float(a), float(h)) for a, h in zip(areas, exits, strict=True))


def _kernel_rates(scenarios: list, density: str, cores: int, repeat: int) -> None:
    from skydyn.core import drivers, layout
    from skydyn.core.pack import compile_scenarios

    n = len(scenarios)
    chunks = [compile_scenarios(scenarios[i : i + 1024], 0.05, 3000.0, density) for i in range(0, n, 1024)]
    outs = [np.empty((len(c), layout.N_OUT)) for c in chunks]
    codes = [np.empty(len(c), dtype=np.int64) for c in chunks]

    def run(k: int) -> None:
        drivers.simulate_jumps(*chunks[k].arrays(), outs[k], codes[k])

    def serial() -> None:
        for k in range(len(chunks)):
            run(k)

    def threads() -> None:
        with ThreadPoolExecutor(cores) as pool:
            list(pool.map(run, range(len(chunks))))

    run(0)
    one = best_of(serial, repeat)
    steps = sum(float(o[:, layout.O_STEPS].sum()) for o in outs)
    many = best_of(threads, repeat)
    record(
        f"{n:>7} jumps, {density} density, core, 1 core",
        f"{steps / one / 1e6:.1f} M steps/s",
        f"{steps / n:.0f} steps a jump",
    )
    record(
        f"{n:>7} jumps, {density} density, core, {cores} cores (threads)",
        f"{steps / many / 1e6:.1f} M steps/s",
        f"{one / many:.2f}x one core",
    )


def bench_kernel(n: int, cores: int, repeat: int) -> None:
    scenarios = list(varied_scenarios(n))
    for density in ("exact", "interpolated"):
        _kernel_rates(scenarios, density, cores, repeat)


# The child's own peak resident memory. Not getrusage's ru_maxrss: Linux carries that across exec
# from the forked parent, whose memory would then be counted.
_PEAK_RSS = """
def peak_rss():
    try:
        with open("/proc/self/status") as status:
            return next(int(line.split()[1]) for line in status if line.startswith("VmHWM")) / 1024
    except OSError:
        import resource
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
"""

_END_TO_END = (
    _PEAK_RSS
    + """
import json, sys, time
sys.path.insert(0, {here!r})
from run import varied_scenarios
from skydyn.engine import simulate_table, warm_up
warm_up()
start = time.perf_counter()
table = simulate_table(varied_scenarios({n}), density={density!r}, workers={workers})
seconds = time.perf_counter() - start
print(json.dumps({{"seconds": seconds, "steps": float(table["steps"].sum()), "rss": peak_rss()}}))
"""
)


_FROM_SPEC = (
    _PEAK_RSS
    + """
import json, time
import numpy as np
from skydyn.engine import warm_up
from skydyn.engine.batch import simulate_packed_table
from skydyn.engine.varied import pack_varied
from skydyn.spec import JumpSpec
from skydyn.studies.montecarlo import Distribution, run_montecarlo
warm_up()
# The paper's jump (Table 1, NASA Glenn, g = 9.81) with random canopy areas and exits, as a study.
base = JumpSpec(mass=80.0, cd=1.0, area=0.7, canopy_area=25.0, canopy_cd=1.5, deploy_altitude=500.0,
                atmosphere="nasa-glenn", gravity=9.81)
rng = np.random.default_rng(1)
columns = {{"canopy_area": rng.uniform(15.0, 33.0, {n}), "exit_altitude": rng.uniform(3000.0, 6000.0, {n})}}
start = time.perf_counter()
batch = pack_varied(base, columns, {density!r})
table = simulate_packed_table(batch, lambda k: None, workers={workers})
packed = time.perf_counter() - start
steps = float(table["steps"].sum())
start = time.perf_counter()
draws = [Distribution.uniform("canopy_area", 15.0, 33.0),
         Distribution.uniform("exit_altitude", 3000.0, 6000.0)]
run_montecarlo(base, draws, {n}, 1, workers={workers}, density={density!r})
study = time.perf_counter() - start
print(json.dumps({{"packed": packed, "study": study, "steps": steps, "rss": peak_rss()}}))
"""
)


def bench_from_spec(n: int, cores: int) -> None:
    for density in ("exact", "interpolated"):
        got = fresh_process(_FROM_SPEC.format(n=n, density=density, workers=cores))
        record(
            f"{n:>7} jumps, {density} density, from a spec (packed), {cores} cores",
            f"{got['steps'] / got['packed'] / 1e6:.1f} M steps/s",
            f"{got['packed']:.1f} s",
        )
        record(
            f"{n:>7} samples, {density} density, a Monte Carlo study of them, {cores} cores",
            f"{got['steps'] / got['study'] / 1e6:.1f} M steps/s",
            f"{got['study']:.1f} s, peak RSS {got['rss']:.0f} MB (steps from the same jumps packed)",
        )


def fresh_process(code: str) -> dict:
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


def bench_end_to_end(n: int, cores: int) -> None:
    for density in ("exact", "interpolated"):
        for workers in (1, cores):
            got = fresh_process(
                _END_TO_END.format(here=str(Path(__file__).parent), n=n, density=density, workers=workers)
            )
            record(
                f"{n:>7} jumps, {density} density, end to end, {workers} core(s)",
                f"{got['steps'] / got['seconds'] / 1e6:.1f} M steps/s",
                f"{got['seconds']:.1f} s, peak RSS {got['rss']:.0f} MB",
            )


# --- (c) the command line ------------------------------------------------------------------------


def bench_cold_cli(repeat: int) -> None:
    print("(c) a cold 'skydyn simulate --json' process (the compiled core loaded from its cache)")
    command = [sys.executable, "-m", "skydyn.cli", "simulate", "--json"]
    subprocess.run(command, capture_output=True, check=True, cwd=ROOT)
    cold = best_of(lambda: subprocess.run(command, capture_output=True, check=True, cwd=ROOT), repeat)
    bare = best_of(lambda: subprocess.run([sys.executable, "-c", "pass"], check=True), repeat)
    record("skydyn simulate --json, wall time", f"{cold:.3f} s", f"of which {bare:.3f} s starting Python")
    trace = subprocess.run(
        [
            sys.executable,
            "-X",
            "importtime",
            "-c",
            "from skydyn.cli import main; main(['simulate', '--json'])",
        ],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    ).stderr
    top_level, by_package = [], {}
    for line in trace.splitlines():
        if not line.startswith("import time:") or "cumulative" in line:
            continue
        _, own, total, name = (part for part in (line.split(":", 1)[1].split("|")[i] for i in (0, 0, 1, 2)))
        depth = (len(name) - len(name.lstrip()) - 1) // 2
        package = name.strip().split(".")[0]
        by_package[package] = by_package.get(package, 0) + int(own)
        if depth == 0:
            top_level.append((name.strip(), int(total)))
    heavy = sorted(by_package.items(), key=lambda kv: -kv[1])[:6]
    record(
        "import time by package (own time, python -X importtime)",
        ", ".join(f"{k} {v / 1e3:.0f} ms" for k, v in heavy),
    )
    first = sorted(top_level, key=lambda kv: -kv[1])[:4]
    record("largest top-level imports (cumulative)", ", ".join(f"{k} {v / 1e3:.0f} ms" for k, v in first))


# --- (d) Monte Carlo -----------------------------------------------------------------------------

_MONTECARLO = (
    _PEAK_RSS
    + """
import json, sys, time
from skydyn.studies.montecarlo import parse_montecarlo, run_montecarlo
from skydyn.io.scenario_file import parse_scenario
from skydyn.engine import warm_up
document = parse_scenario({{
    "jumper": {{"preset": "belly"}}, "jump": {{"exit_altitude": "13500 ft"}},
    "canopy": {{"area": "190 sqft", "deploy_altitude": "3000 ft"}}, "atmosphere": {{"model": "us1976"}},
    "montecarlo": {{
        "thresholds": {{"impact_speed": "7 m/s", "peak_deceleration_g": 6}},
        "mass": {{"distribution": "normal", "mean": "190 lb", "sd": "10 lb"}},
        "deploy_altitude": {{
            "distribution": "truncnormal", "mean": "3000 ft", "sd": "200 ft", "low": "2000 ft"
        }},
        "canopy_area": {{"distribution": "choice", "values": ["150 sqft", "170 sqft", "190 sqft"]}},
    }},
}})
settings = parse_montecarlo(document.montecarlo)
warm_up()
start = time.perf_counter()
study = run_montecarlo(
    document.spec(), settings.distributions, {n}, 1, settings.thresholds, density={density!r}
)
seconds = time.perf_counter() - start
print(json.dumps({{"seconds": seconds, "rss": peak_rss()}}))
"""
)


def bench_montecarlo(n: int, cores: int) -> None:
    print(f"(d) a Monte Carlo study of {n} samples (the [montecarlo] example), {cores} cores")
    for density in ("exact", "interpolated"):
        got = fresh_process(_MONTECARLO.format(n=n, density=density))
        record(
            f"{n:>7} samples, {density} density",
            f"{got['seconds']:.1f} s",
            f"{n / got['seconds']:.0f} samples/s, peak RSS {got['rss']:.0f} MB",
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="batches ten times smaller")
    parser.add_argument("--markdown", metavar="FILE", help="also write the table as Markdown")
    args = parser.parse_args()
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    scale = 10 if args.quick else 1
    import numba

    print(
        f"skydyn benchmarks on {cores} cores, Python {sys.version.split()[0]}, numpy {np.__version__}, "
        f"numba {numba.__version__}"
    )
    bench_one_jump(repeat=5)
    print("(b) batches of paper jumps, random canopy areas 15-33 m^2 and exits 3 000-6 000 m, RK4 dt 0.05 s")
    bench_kernel(10_000 // scale, cores, repeat=3)
    bench_kernel(100_000 // scale, cores, repeat=1)
    bench_end_to_end(100_000 // scale, cores)
    bench_from_spec(100_000 // scale, cores)
    bench_cold_cli(repeat=5)
    bench_montecarlo(100_000 // scale, cores)
    if args.markdown:
        lines = ["| measurement | result | notes |", "|---|---|---|"]
        lines += [f"| {name.strip()} | {value} | {note} |" for name, value, note in RESULTS]
        Path(args.markdown).write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(
        textwrap.dedent("""
        Targets on a 2-core machine: series mode <= 2 ms; one jump >= 14x the plain Python loop;
        10^5 jumps from a spec on two cores >= 14 M steps/s exact and >= 30 M interpolated; a cold
        'skydyn simulate --json' <= 0.5 s; <= 200 MB peak for a 10^5-sample Monte Carlo.""")
    )


if __name__ == "__main__":
    main()
