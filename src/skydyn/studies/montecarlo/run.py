"""Running a Monte Carlo study: the samples drawn in seeded blocks, simulated in batches, gathered.

:func:`run_montecarlo` draws the samples, simulates every jump with the compiled engine
(:mod:`skydyn.engine`) and reports percentiles of the outcomes with confidence intervals, and the
probability of exceeding thresholds.

Reproducibility: the samples are drawn in blocks of :data:`BLOCK` consecutive
samples, block ``b`` from its own generator ``PCG64(SeedSequence(seed,
spawn_key=(b,)))`` (numpy's recommended way to give independent streams to
parallel work), each distribution in the order given, then the wind levels'
errors (:mod:`.wind_levels`: speed, direction and calm directions, each as the
block's samples by the levels). A sample's values depend only on the seed and
its index, never on how the blocks are shared among threads, chunks or Dask
workers, so the same seed gives the same study everywhere.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...checks import ParameterError, check_range, shown_number
from ...spec import JumpSpec
from .distributions import Distribution, check_support
from .landing import DEFAULT_WITHIN, MAX_WITHIN, LandingScatter, landing_scatter
from .outputs import INPUT, OUTPUTS, SUMMARY_UNITS
from .report import MonteCarloResult
from .settings import MAX_SAMPLES, parse_threshold
from .statistics import _exceedance, _percentiles
from .wind_levels import WindLevels, level_reports

__all__ = ["BLOCK", "check_scheduler_address", "run_montecarlo"]

#: Samples per random block (see the module docstring); fixed, so that results never depend on chunking.
BLOCK = 1024


def check_scheduler_address(address: str) -> str:
    """``address`` if it reads as a Dask scheduler address (``tcp://host:8786``), else a one-line error."""
    from urllib.parse import urlsplit

    example = "give SCHEME://HOST:PORT, e.g. tcp://10.0.0.5:8786"
    if not isinstance(address, str) or not address.strip():
        raise ParameterError(f"--scheduler {shown_number(address)} is not a scheduler address; {example}")
    text = address.strip()
    parts = urlsplit(text if "://" in text else "tcp://" + text)
    if parts.scheme == "inproc":
        return text
    if parts.scheme not in ("tcp", "tls", "ws", "wss", "ucx") or not parts.hostname:
        raise ParameterError(f"--scheduler {text!r} is not a scheduler address; {example}")
    port = parts.netloc.rsplit(":", 1)[1] if ":" in parts.netloc.rsplit("]", 1)[-1] else None
    if port is not None and (not port.isdigit() or not 1 <= int(port) <= 65535):
        raise ParameterError(
            f"--scheduler {text!r}: the port {port!r} is outside the valid range [1, 65535] "
            f"(a whole number); {example}"
        )
    return text


def _draw(
    distributions: Sequence[Distribution],
    seed: int,
    block: int,
    size: int,
    winds: tuple[WindLevels, Any] | None = None,
) -> tuple[dict[str, NDArray[Any]], tuple[NDArray[np.float64], ...] | None]:
    """The values of block ``block`` (``size`` samples) for each distribution, in order; then the
    wind levels' errors (``winds``: the levels and the profile they vary), or None."""
    generator = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(block,))))
    values = {d.field: d.sample(generator, size) for d in distributions}
    return values, None if winds is None else winds[0].draw(generator, size, winds[1])


def _wind_level_names(profile: Any) -> list[str]:
    """The samples' columns of a study's drawn winds: each level's speed, then each one's direction."""
    n = len(profile.altitudes)
    return [f"wind_speed[{k}]" for k in range(n)] + [f"wind_direction[{k}]" for k in range(n)]


def _run_blocks(
    base: JumpSpec,
    distributions: Sequence[Distribution],
    seed: int,
    samples: int,
    blocks: Sequence[int],
    density: str,
    winds: tuple[WindLevels, Any] | None = None,
) -> tuple[dict[str, NDArray[Any]], NDArray[np.void]]:
    """Draw and simulate some blocks of a study; their inputs and summary table (a unit of work)."""
    from ...engine.batch import simulate_chunk, simulate_packed
    from ...engine.varied import pack_varied

    inputs: dict[str, list[NDArray[Any]]] = {d.field: [] for d in distributions}
    errors: list[tuple[NDArray[np.float64], ...]] = []
    indices = []
    for block in blocks:
        start = block * BLOCK
        size = min(BLOCK, samples - start)
        values, wind = _draw(distributions, seed, block, size, winds)
        for name, drawn in values.items():
            inputs[name].append(drawn)
        if wind is not None:
            errors.append(wind)
        indices.append(np.arange(start, start + size))
    index = np.concatenate(indices)
    columns = {name: np.concatenate(parts) for name, parts in inputs.items()}
    if winds is not None:  # per-level winds: a scenario per sample
        per_sample = tuple(np.concatenate(parts) for parts in zip(*errors, strict=True))
        return _run_windy(base, columns, winds[0], per_sample, index, density)
    packed = pack_varied(base, columns, density) if base.method == "rk4" else None
    if packed is not None:

        def scenario_of(k: int) -> Any:
            return base.replace(**{name: float(column[k]) for name, column in columns.items()}).to_scenario()

        table = simulate_packed(packed, scenario_of, int(index[0]), "raise", "sample")
        columns["sample"] = index
        return columns, table
    scenarios = []
    steps = []
    limits = []
    for k in range(len(index)):
        changes = {name: float(column[k]) for name, column in columns.items()}
        try:
            spec = base.replace(**changes)
            scenarios.append(spec.to_scenario())
        except (ValueError, OSError) as error:
            shown = ", ".join(f"{n} = {v:.6g}" for n, v in changes.items())
            raise ParameterError(f"sample {int(index[k])} ({shown}): {error}") from None
        steps.append(spec.dt)
        limits.append(spec.t_max)
    # The method is not a numeric field, so every sample has the base's.
    table = simulate_chunk(scenarios, base.method, steps, limits, int(index[0]), "raise", "sample", density)
    columns["sample"] = index
    return columns, table


def _run_windy(
    base: JumpSpec,
    columns: dict[str, NDArray[Any]],
    levels: WindLevels,
    errors: tuple[NDArray[np.float64], ...],
    index: NDArray[Any],
    density: str,
) -> tuple[dict[str, NDArray[Any]], NDArray[np.void]]:
    """The samples of :func:`_run_blocks` with each one's wind errors at the levels of its profile."""
    from ...engine.batch import simulate_chunk

    scenarios, steps, limits, speeds, directions = [], [], [], [], []
    for k in range(len(index)):
        changes = {name: float(column[k]) for name, column in columns.items()}
        try:
            spec = base.replace(**changes)
            scenario = spec.to_scenario()
            wind = levels.applied(scenario.wind, *(part[k] for part in errors))
            scenarios.append(dataclasses.replace(scenario, wind=wind))
        except (ValueError, OSError) as error:
            shown = ", ".join([f"{n} = {v:.6g}" for n, v in changes.items()] + ["its wind levels"])
            raise ParameterError(f"sample {int(index[k])} ({shown}): {error}") from None
        speed, direction = level_reports(wind)
        speeds.append(speed)
        directions.append(direction)
        steps.append(spec.dt)
        limits.append(spec.t_max)
    table = simulate_chunk(scenarios, base.method, steps, limits, int(index[0]), "raise", "sample", density)
    for name, values in (("wind_speed", speeds), ("wind_direction", directions)):
        for level, column in enumerate(np.asarray(values).T):
            columns[f"{name}[{level}]"] = column
    columns["sample"] = index
    return columns, table


def _checked(
    base: JumpSpec,
    distributions: Sequence[Distribution],
    samples: int,
    seed: int,
    thresholds: Mapping[str, float | str] | None,
    client: Any,
    density: str,
) -> tuple[tuple[Distribution, ...], dict[str, float], Any]:
    """The settings of :func:`run_montecarlo`, checked: the distributions, thresholds (SI) and client."""
    if isinstance(samples, bool) or not isinstance(samples, int) or not 1 <= samples <= MAX_SAMPLES:
        shown = shown_number(samples)
        raise ParameterError(
            f"samples = {shown} is outside the valid range [1, {MAX_SAMPLES}] "
            "(about 400 bytes of memory a sample)"
        )
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ParameterError(f"seed = {seed!r} must be a whole number >= 0")
    distributions = tuple(distributions)
    names = [d.field for d in distributions]
    if len(set(names)) != len(names):
        raise ParameterError(
            f"each field takes one distribution; repeated: {sorted({n for n in names if names.count(n) > 1})}"
        )
    limits = {name: parse_threshold(name, value) for name, value in (thresholds or {}).items()}
    if isinstance(client, str):
        client = check_scheduler_address(client)
    check_support(base, distributions)
    if density not in ("exact", "interpolated"):
        raise ParameterError(f"density = {density!r} is not one of: exact, interpolated")
    return distributions, limits, client


def _blocks_per_task(n_blocks: int, workers: int | None, client: Any, chunk_size: int | None) -> int:
    """How many blocks of :data:`BLOCK` samples make one unit of work."""
    from ...engine.workers import local_workers

    count = local_workers(workers) if client is None else 1
    if chunk_size is None:
        # Several tasks per worker balance the load; up to 4 096 samples a task keep the overhead small.
        return max(1, min(4, math.ceil(n_blocks / (4 * count))))
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise ParameterError(f"chunk_size = {chunk_size!r} must be a whole number >= 1")
    return math.ceil(chunk_size / BLOCK)


def _gathered(
    parts: list[tuple[dict[str, NDArray[Any]], NDArray[np.void]]], names: Sequence[str]
) -> tuple[dict[str, NDArray[Any]], NDArray[Any]]:
    """The samples' columns from the units of work (index, inputs, summary numbers), and status codes.

    ``parts`` is emptied as it is read: each part is freed once its rows are copied, so the study
    never holds its samples twice (a whole second copy was about 240 bytes a sample).
    """
    total = sum(len(part[1]) for part in parts)
    first_inputs, first_table = parts[0]
    sources = {"sample": ("input", "sample"), **{INPUT + name: ("input", name) for name in names}}
    sources.update({name: ("table", name) for name in SUMMARY_UNITS})
    sources["status"] = ("table", "status")
    columns = {
        key: np.empty(total, dtype=(first_inputs if where == "input" else first_table)[name].dtype)
        for key, (where, name) in sources.items()
    }
    at = 0
    parts.reverse()  # popped from the end, in order
    while parts:
        inputs, table = parts.pop()
        size = len(table)
        for key, (where, name) in sources.items():
            columns[key][at : at + size] = (inputs if where == "input" else table)[name]
        at += size
        del inputs, table
    return columns, columns.pop("status")


def run_montecarlo(
    base: JumpSpec,
    distributions: Sequence[Distribution],
    samples: int,
    seed: int,
    thresholds: Mapping[str, float | str] | None = None,
    workers: int | None = None,
    client: Any = None,
    progress: bool = False,
    *,
    density: str = "exact",
    chunk_size: int | None = None,
    within: float = DEFAULT_WITHIN,
    wind_levels: WindLevels | None = None,
) -> MonteCarloResult:
    """Run a Monte Carlo study of ``base`` with ``distributions`` on its fields.

    Parameters
    ----------
    base : JumpSpec
        The jump; every sample is ``base.replace(**drawn values)``, simulated with its method,
        step and time limit.
    distributions : sequence of Distribution
        One per varied field (at most one per field).
    samples : int
        Number of samples, >= 1.
    seed : int
        Seed, >= 0; with the number of samples it fixes every drawn value (see the module docstring).
    thresholds : mapping, optional
        Outcome (one of :data:`OUTPUTS`) -> threshold, SI or with a unit (``"7 m/s"``).
    workers : int, optional
        Local worker threads; default every core.
    client : dask.distributed.Client or str, optional
        Run on this Dask cluster (or the scheduler at this address) instead.
    progress : bool
        A progress bar with an ETA on stderr.
    density : {"exact", "interpolated"}
        See :func:`skydyn.engine.simulate_table`.
    chunk_size : int, optional
        Samples per unit of work, rounded up to whole blocks of :data:`BLOCK`.
    within : float
        For a jump whose samples move horizontally, the distance from the target [m] whose
        probability of landing within is reported (see :mod:`.landing`); default 50 m.
    wind_levels : WindLevels, optional
        Errors on each level of the base's winds table or bulletin, drawn per sample
        (:mod:`.wind_levels`); the samples gain the columns ``input.wind_speed[k]`` and
        ``input.wind_direction[k]``, the wind each met at level k (m/s, deg from).

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    skydyn.checks.ParameterError
        For a bad setting, or a sample that is not a valid jump (naming the sample and its values).
    skydyn.integrate.IntegrationError
        If a sample's integration fails (an unstable step), naming the sample.
    """
    from ...engine.workers import Progress, run_chunked

    start_time = time.perf_counter()
    distributions, limits, client = _checked(base, distributions, samples, seed, thresholds, client, density)
    check_range("within", within, 0.0, MAX_WITHIN, "m", low_open=True)  # before any jump runs
    winds = _winds(base, wind_levels)
    n_blocks = math.ceil(samples / BLOCK)
    per_task = _blocks_per_task(n_blocks, workers, client, chunk_size)
    tasks = (
        (base, distributions, seed, samples, list(range(b, min(b + per_task, n_blocks))), density, winds)
        for b in range(0, n_blocks, per_task)
    )
    bar = Progress(samples, progress, unit="sample")
    try:
        parts = run_chunked(
            tasks, _run_blocks, workers=workers, client=client, on_done=lambda part: bar.update(len(part[1]))
        )
    finally:
        bar.close()
    drawn = [d.field for d in distributions] + ([] if winds is None else _wind_level_names(winds[1]))
    columns, codes = _gathered(parts, drawn)
    del parts
    columns["status"] = np.where(codes == 0, "landed", "time_limit")
    percentiles = {name: _percentiles(columns[name]) for name in OUTPUTS}
    exceedance = {name: _exceedance(columns[name], limit) for name, limit in limits.items()}
    landing = _landing(base, columns, within)
    runtime = time.perf_counter() - start_time
    return MonteCarloResult(
        base, distributions, seed, columns, percentiles, exceedance, runtime, landing, wind_levels
    )


def _winds(base: JumpSpec, levels: WindLevels | None) -> tuple[WindLevels, Any] | None:
    """The wind levels and the base's profile they vary, checked; None without levels."""
    if levels is None:
        return None
    if not isinstance(levels, WindLevels):
        raise ParameterError(f"wind_levels = {levels!r} is not a WindLevels")
    from ...spec.flight import wind_profile

    profile = wind_profile(base)
    levels.check(profile, base.wind_table is not None or base.winds_aloft is not None)
    return levels, profile


def _landing(base: JumpSpec, columns: Mapping[str, NDArray[Any]], within: float) -> LandingScatter | None:
    """The landing scatter, when any sample moved horizontally (a drift above zero), else None."""
    drift = np.nan_to_num(columns["freefall_drift"]) + np.nan_to_num(columns["canopy_drift"])
    if not np.any(drift > 0.0):
        return None
    target = base.to_scenario().landing_target
    return landing_scatter(columns["landing_east"], columns["landing_north"], target, within)
