"""The core from Python: pack jumps, run them compiled or interpreted, and read what came back.

:func:`run_summaries` runs a batch in summary mode, :func:`run_series` one jump in series
mode; :func:`core_error` turns a failed jump's status code and numbers into the exception
:func:`skydyn.simulate` raises.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import layout as L
from .jit import CoreFunction
from .pack import compilable, compile_scenarios


class IntegrationError(RuntimeError):
    """The integration cannot go on with trustworthy numbers (unstable step, NaN, ...)."""


_LOG = logging.getLogger("skydyn")
_READY: set[str] = set()


def _compiled() -> Any:
    """The compiled drivers; the first use on a machine says that it compiles them, and how long.

    numba is imported here, on the first jump, never by ``import skydyn``.
    """
    if _DRIVERS:
        return _DRIVERS[0]
    from . import drivers
    from .jit import compile_core

    compile_core()
    _DRIVERS.append(drivers)
    return drivers


_DRIVERS: list[Any] = []


def _announce(driver: Any) -> Any:
    """``driver``, saying on its first call whether it must be compiled (a few minutes, once)."""
    name = getattr(driver, "__name__", "")
    if name in _READY:
        return driver

    def first_call(*args: Any) -> Any:
        if name in _READY:
            return driver(*args)
        _READY.add(name)
        if _cached(driver):
            return driver(*args)
        _LOG.warning("skydyn: compiling the core for this machine, once (a few minutes) ...")
        start = time.perf_counter()
        try:
            return driver(*args)
        finally:
            _LOG.warning(
                "skydyn: compiled in %.0f s; later runs load it from the cache", time.perf_counter() - start
            )

    return first_call


def _cached(driver: Any) -> bool:
    """Whether numba's on-disk cache holds ``driver`` for the current source (True if unknown)."""
    try:
        # numba's cache index (a private API: any surprise counts as cached, and nothing is said).
        return bool(driver._cache._cache_file._load_index())
    except Exception:
        return True


def _drivers_for(scenario: Any) -> Any:
    if compilable(scenario):
        drivers = _compiled()
        from types import SimpleNamespace

        return SimpleNamespace(
            simulate_jumps=_announce(drivers.simulate_jumps),
            simulate_series=_announce(drivers.simulate_series),
        )
    from .interpreted import interpreted_drivers

    return interpreted_drivers(scenario)


def core_functions(scenario: Any) -> Any:
    """Every function of the core as one namespace: compiled, or interpreted with the hooks of
    ``scenario``'s Python models bound when it has any."""
    if compilable(scenario):
        from types import SimpleNamespace

        from .jit import compile_core
        from .modules import core_modules

        compile_core()
        namespace: dict[str, Any] = {}
        for module in core_modules():  # the first binding of a name counts, as in the interpreted core
            for name, value in vars(module).items():
                namespace.setdefault(name, value)
        return SimpleNamespace(**namespace)
    from .interpreted import interpreted_core

    return interpreted_core(scenario)


def open_jump(scenario: Any, t_max: float = 3000.0, record: bool = True) -> Any:
    """A jump at its exit on the core's workspace, for driving the core step by step from Python.

    Returns a namespace with ``core`` (:func:`core_functions`), ``m`` (the tuple the core's
    functions take), ``work`` (the workspace), ``book`` and ``acc`` (its bookkeeping),
    ``breakpoints``, ``pieces``, ``winds``, ``jf``/``ji`` (its packed numbers) and ``y`` (the
    state at exit). The DOP853 reference and the core's tests use it.
    """
    from types import SimpleNamespace

    core = core_functions(scenario)
    batch = compile_scenarios([scenario], 0.05, t_max, record=record)
    ji = batch.jump_i[0]
    air = int(ji[L.JI_AIR])
    start, count = batch.air_i[air, L.AI_ROW_START], batch.air_i[air, L.AI_ROW_COUNT]
    rows = batch.rows[start : start + count]
    start, count = batch.air_i[air, L.AI_BP_START], batch.air_i[air, L.AI_BP_COUNT]
    breakpoints = batch.breakpoints[start : start + count]
    start, count = ji[L.JI_MACH_START], ji[L.JI_MACH_COUNT]
    mach_table = batch.mach[start : start + count]
    start, count = ji[L.JI_WIND_START], ji[L.JI_WIND_COUNT]
    winds = batch.winds[start : start + count]
    start, count = ji[L.JI_SCHEDULE_START], ji[L.JI_SCHEDULE_COUNT]
    schedule = batch.mach[start : start + count]
    work = core.new_workspace(batch.canopy_f.shape[1], batch.mach.shape[0])
    core.start_jump(batch.jump_f[0], ji, batch.air_f[air], batch.air_i[air], work)
    work[12][L.B_RECORD] = 1 if record else 0
    m = (
        work[0],
        work[1],
        rows,
        mach_table,
        batch.cells,
        batch.canopy_f[0],
        batch.canopy_i[0],
        work[4],
        work[2],
    )
    return SimpleNamespace(
        core=core,
        m=m,
        work=work,
        acc=work[11],
        book=work[12],
        breakpoints=breakpoints,
        pieces=batch.pieces,
        winds=winds,
        schedule=schedule,
        jf=batch.jump_f[0],
        ji=ji,
        y=work[13][0].copy(),
    )


def run_summaries(
    scenarios: Sequence[Any], dt: Any, t_max: Any, density: str = "exact"
) -> tuple[NDArray[np.float64], NDArray[np.int64], dict[int, str]]:
    """Output rows (``OUTPUT_FIELDS``), status codes and failures of a batch; compiled where it can be.

    The failures are the messages of jumps the interpreted core could not run (a Python model
    whose numbers overflowed, say), by index; their status is ``STATUS_NOT_RUN``.
    """
    failures: dict[int, str] = {}
    n = len(scenarios)
    fast = [i for i, s in enumerate(scenarios) if compilable(s)]
    if fast and len(fast) == n:  # the usual case: one compiled batch, nothing to merge
        batch = compile_scenarios(scenarios, dt, t_max, density)
        out = np.empty((n, L.N_OUT))
        status = np.empty(n, dtype=np.int64)
        _announce(_compiled().simulate_jumps)(*batch.arrays(), out, status)
        return out, status, failures
    out = np.full((n, L.N_OUT), np.nan)
    status = np.full(n, L.STATUS_NOT_RUN, dtype=np.int64)
    dts = np.broadcast_to(np.asarray(dt, dtype=float), (n,))
    t_maxes = np.broadcast_to(np.asarray(t_max, dtype=float), (n,))
    if fast:
        batch = compile_scenarios([scenarios[i] for i in fast], dts[fast], t_maxes[fast], density)
        fast_out = np.empty((len(fast), L.N_OUT))
        fast_status = np.empty(len(fast), dtype=np.int64)
        _announce(_compiled().simulate_jumps)(*batch.arrays(), fast_out, fast_status)
        out[fast], status[fast] = fast_out, fast_status
    for i in sorted(set(range(n)) - set(fast)):
        batch = compile_scenarios([scenarios[i]], dts[i : i + 1], t_maxes[i : i + 1], density)
        try:
            _drivers_for(scenarios[i]).simulate_jumps(*batch.arrays(), out[i : i + 1], status[i : i + 1])
        except IntegrationError as error:
            status[i] = L.STATUS_NOT_RUN
            failures[i] = str(error)
    return out, status, failures


def run_packed(batch: Any) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Output rows and status codes of a batch already packed (:mod:`skydyn.engine.varied`)."""
    out = np.empty((len(batch), L.N_OUT))
    status = np.empty(len(batch), dtype=np.int64)
    _announce(_compiled().simulate_jumps)(*batch.arrays(), out, status)
    return out, status


#: RK4 steps the interpreted core is given for the first jump of a process that has not loaded the
#: compiled core: about 0.2 s of Python, against about 0.45 s for numba to start and load the
#: compiled core from its cache. Longer jumps are run again compiled.
QUICK_STEPS = 5000


def run_series(scenario: Any, dt: float, t_max: float) -> tuple[int, NDArray[np.float64], Any, Any, Any]:
    """(status, output row, series, hits, deployments) of one jump in series mode.

    The series buffer is sized for a run to the time limit, within the core's step bound; a
    jump with more output points (many segments) is run once more with room for all of them.
    A process's first jump, when numba is not loaded yet, is tried on the interpreted core
    within :data:`QUICK_STEPS` steps (the same code, so the same numbers): a single short run
    from the command line then does not pay numba's start-up.
    """
    batch = compile_scenarios([scenario], dt, t_max, record=True)
    if _QUICK and not _compiled_already() and compilable(scenario):
        _QUICK.clear()
        from .interpreted import interpreted_drivers

        batch.jump_f[0, L.JF_STEP_BUDGET] = QUICK_STEPS
        try:
            result = _series(batch, interpreted_drivers(), scenario, dt, t_max)
            if result[0] != L.STATUS_BUDGET:
                return result
        except (IntegrationError, ValueError):
            pass  # Python's floats raised where compiled code goes on: the compiled core decides
        batch.jump_f[0, L.JF_STEP_BUDGET] = 0.0
    _QUICK.clear()
    return _series(batch, _drivers_for(scenario), scenario, dt, t_max)


_QUICK = [True]


def _compiled_already() -> bool:
    from . import drivers

    return not isinstance(drivers.simulate_series, CoreFunction)


def _series(
    batch: Any, drivers: Any, scenario: Any, dt: float, t_max: float
) -> tuple[int, NDArray[np.float64], Any, Any, Any]:
    rows = min(math.ceil(t_max / dt), L.MAX_STEPS) + 64
    n_canopies = max(len(scenario.canopies), 1)
    while True:
        out = np.empty(L.N_OUT)
        series = np.empty((rows, L.N_S))
        hits = np.empty((rows // 8 + 64, L.N_H))
        deploys = np.empty((n_canopies, L.N_D))
        counts = np.zeros(3, dtype=np.int64)
        code = int(drivers.simulate_series(*batch.arrays(), out, series, hits, deploys, counts))
        n_series, n_hits, n_deploys = (int(c) for c in counts)
        if n_series <= len(series) and n_hits <= len(hits):
            return code, out, series[:n_series], hits[:n_hits], deploys[:n_deploys]
        rows = max(n_series, 8 * n_hits) + 64


def core_error(scenario: Any, row: NDArray[np.float64], code: int, dt: float) -> Exception:
    """The exception for a jump the core ended with failure ``code`` (``row``: its output row)."""
    t = float(row[L.O_ERROR_TIME])
    value = float(row[L.O_ERROR_VALUE])
    detail = float(row[L.O_ERROR_DETAIL])
    if code == L.STATUS_UNSTABLE:
        return IntegrationError(
            f"dt = {dt:g} s is too large to be stable at t = {t:.4g} s: the drag "
            f"relaxes at {value:.4g} /s, so RK4 needs dt <= {L.RK4_STABILITY_LIMIT / value:.3g} s"
        )
    if code == L.STATUS_STEPS:
        return IntegrationError(
            f"more than {L.MAX_STEPS:.0e} steps of dt = {dt:g} s by t = {t:g} s: use a larger dt "
            "(a step this small gains nothing over RK4's round-off floor)"
        )
    if code == L.STATUS_ROOT:
        name = L.EVENT_NAMES[int(value)] if math.isfinite(value) else "an"
        return IntegrationError(f"locating the {name} event in the step from t = {t:g} s failed")
    if code == L.STATUS_SEGMENTS:
        return IntegrationError(
            f"more than {L.MAX_SEGMENTS} segments by t = {t:g} s: a runaway run of events"
        )
    air = scenario.air
    if math.isfinite(value) and not air.min_altitude <= value <= air.max_altitude:
        return IntegrationError(
            f"the jump left the {air.name or type(air).__name__} atmosphere's valid range "
            f"[{air.min_altitude:g}, {air.max_altitude:g}] m at t = {t:g} s (altitude {value:g} m)"
        )
    return IntegrationError(f"the solution became non-finite at t = {t:g} s: state ({value!r}, {detail!r})")
