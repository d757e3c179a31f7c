"""The core's entry points: a batch of jumps (summaries only), or one jump with its time series.

Both run :func:`skydyn.core.jump.run_jump` on the arrays a batch is packed into
(:mod:`skydyn.core.pack`, per-jump rows and pools of atmospheres and Mach tables).
"""

from __future__ import annotations

import numpy as np

from . import layout as L
from .jit import jit
from .jump import new_workspace, run_jump


@jit()
def _jump(
    j,
    jump_f,
    jump_i,
    canopy_f,
    canopy_i,
    air_f,
    air_i,
    rows,
    breakpoints,
    mach,
    pieces,
    cells,
    winds,
    work,
    out,
    series,
    hits,
    deploys,
):
    """Run jump j of a batch, its views of the pools taken here."""
    ji = jump_i[j]
    air = ji[L.JI_AIR]
    start = air_i[air, L.AI_ROW_START]
    jump_rows = rows[start : start + air_i[air, L.AI_ROW_COUNT]]
    start = air_i[air, L.AI_BP_START]
    jump_breakpoints = breakpoints[start : start + air_i[air, L.AI_BP_COUNT]]
    start = ji[L.JI_MACH_START]
    mach_table = mach[start : start + ji[L.JI_MACH_COUNT]]
    start = ji[L.JI_WIND_START]
    jump_winds = winds[start : start + ji[L.JI_WIND_COUNT]]
    start = ji[L.JI_SCHEDULE_START]
    schedule = mach[start : start + ji[L.JI_SCHEDULE_COUNT]]
    return run_jump(
        jump_f[j],
        ji,
        canopy_f[j],
        canopy_i[j],
        air_f[air],
        air_i[air],
        jump_rows,
        jump_breakpoints,
        mach_table,
        pieces,
        cells,
        jump_winds,
        schedule,
        work,
        out,
        series,
        hits,
        deploys,
    )


@jit(allocates=True)
def simulate_jumps(
    jump_f,
    jump_i,
    canopy_f,
    canopy_i,
    air_f,
    air_i,
    rows,
    breakpoints,
    mach,
    pieces,
    cells,
    winds,
    out,
    status,
):
    """Simulate every jump of a batch, one after the other, without holding the GIL.

    ``out[j]`` receives jump j's summary numbers (``OUTPUT_FIELDS``) and ``status[j]`` its code.
    """
    work = new_workspace(canopy_f.shape[1], mach.shape[0])
    series = np.zeros((0, L.N_S))
    hits = np.zeros((0, L.N_H))
    deploys = np.zeros((0, L.N_D))
    for j in range(jump_f.shape[0]):
        status[j] = _jump(
            j,
            jump_f,
            jump_i,
            canopy_f,
            canopy_i,
            air_f,
            air_i,
            rows,
            breakpoints,
            mach,
            pieces,
            cells,
            winds,
            work,
            out[j],
            series,
            hits,
            deploys,
        )


@jit(allocates=True)
def simulate_series(
    jump_f,
    jump_i,
    canopy_f,
    canopy_i,
    air_f,
    air_i,
    rows,
    breakpoints,
    mach,
    pieces,
    cells,
    winds,
    out,
    series,
    hits,
    deploys,
    counts,
):
    """Simulate jump 0 of a batch in series mode; its status.

    ``counts`` receives the numbers of output points, events and deployments (rows beyond the
    buffers' sizes are counted, not written: run again with larger buffers).
    """
    work = new_workspace(canopy_f.shape[1], mach.shape[0])
    code = _jump(
        0,
        jump_f,
        jump_i,
        canopy_f,
        canopy_i,
        air_f,
        air_i,
        rows,
        breakpoints,
        mach,
        pieces,
        cells,
        winds,
        work,
        out,
        series,
        hits,
        deploys,
    )
    book = work[12]
    counts[0] = book[L.B_SERIES]
    counts[1] = book[L.B_HITS]
    counts[2] = book[L.B_DEPLOYS]
    return code
