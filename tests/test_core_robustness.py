"""The core's machinery around the numbers: compilation, its cache, failures inside a batch."""

import itertools
import math
import subprocess
import sys

import numpy as np
import pytest

from skydyn import CallableTrigger, Canopy, IntegrationError, Scenario, simulate
from skydyn.core import layout as L
from skydyn.core.jit import _refresh_cache
from skydyn.core.pack import compile_scenarios
from skydyn.core.run import open_jump
from skydyn.engine import simulate_summary, simulate_table
from skydyn.engine.varied import pack_varied
from skydyn.models.atmosphere import US1976, get_atmosphere
from skydyn.spec import JumpSpec


def test_a_core_function_called_first_does_not_break_the_compiled_core():
    code = (
        "import numpy as np\n"
        "from skydyn.core import air, layout as L\n"
        "from skydyn import simulate, Scenario\n"
        "q = np.zeros(L.N_Q); qi = np.zeros(L.N_QI, np.int64); qi[L.QI_AIR] = L.AIR_CONSTANT\n"
        "q[L.Q_AIR_MIN], q[L.Q_AIR_MAX], q[L.Q_DENSITY] = -1000.0, 1e5, 1.2\n"
        "print(air.density_at(q, qi, np.zeros((0, 8)), 100.0))\n"
        "a = simulate(Scenario()).summary; b = simulate(Scenario()).summary\n"
        "print(a == b)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["1.2", "True"]


def test_the_compiled_cache_is_dropped_when_any_core_source_changes(tmp_path):
    (tmp_path / "a.py").write_text("x = 1\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "f.nbi").write_text("old")
    _refresh_cache("0.60", tmp_path)
    assert not (cache / "f.nbi").exists()  # no stamp yet: built from unknown sources
    (cache / "f.nbi").write_text("new")
    _refresh_cache("0.60", tmp_path)
    assert (cache / "f.nbi").exists()  # the same sources: kept
    (tmp_path / "a.py").write_text("x = 2\n")
    _refresh_cache("0.60", tmp_path)
    assert not (cache / "f.nbi").exists()  # a source changed: dropped
    (cache / "f.nbi").write_text("newer")
    _refresh_cache("0.61", tmp_path)
    assert not (cache / "f.nbi").exists()  # another numba: dropped


def test_an_edit_to_a_module_only_python_runs_keeps_the_compiled_core(tmp_path):
    (tmp_path / "rhs.py").write_text("x = 1\n")
    (tmp_path / "pack.py").write_text("y = 1\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    _refresh_cache("0.60", tmp_path)
    (cache / "f.nbi").write_text("built")
    (tmp_path / "pack.py").write_text("y = 2\n")
    _refresh_cache("0.60", tmp_path)
    assert (cache / "f.nbi").exists()  # packing changed, the compiled code did not
    (tmp_path / "pack.py").write_text("@jit()\ndef f():\n    pass\n")
    _refresh_cache("0.60", tmp_path)
    assert not (cache / "f.nbi").exists()  # it now holds a core function: dropped


def _overflowing():
    return Scenario(
        canopies=(Canopy(trigger=CallableTrigger(lambda t, h, v: -1.0 if t < 10 else math.exp(t * 100))),)
    )


def test_a_jump_the_interpreted_core_cannot_finish_is_recorded_or_raised_with_its_index():
    table = simulate_table([Scenario(), _overflowing()], errors="record", workers=1, t_max=50.0)
    assert list(table["status"]) == [L.STATUS_TIME_LIMIT, L.STATUS_NOT_RUN]
    with pytest.raises(IntegrationError, match=r"^jump 1: the solution became non-finite"):
        simulate_table([Scenario(), _overflowing()], workers=1, t_max=50.0)
    with pytest.raises(IntegrationError, match="non-finite"):
        simulate_summary(_overflowing(), t_max=50.0)


def test_interpolated_density_does_not_depend_on_the_other_jumps_of_a_chunk():
    jumps = [Scenario(exit_altitude=4000.0), Scenario(exit_altitude=12300.0)]
    alone = simulate_table(jumps, chunk_size=1, workers=1, density="interpolated")
    together = simulate_table(jumps, chunk_size=2, workers=1, density="interpolated")
    for name in alone.dtype.names:
        assert np.array_equal(alone[name], together[name], equal_nan=True), name


class _Thin(US1976):
    gamma = 1.3


def test_atmospheres_that_differ_only_in_gamma_keep_their_own_speed_of_sound():
    batch = compile_scenarios([Scenario(atmosphere=US1976()), Scenario(atmosphere=_Thin())], 0.05, 3000.0)
    factors = batch.air_f[batch.jump_i[:, L.JI_AIR], L.AF_SOUND_FACTOR]
    assert factors[0] != factors[1] and factors[1] == pytest.approx(1.3 * 287.05287)


def test_a_malfunctioned_main_is_left_to_the_objects_when_its_size_varies():
    spec = JumpSpec(main_malfunction="streamer", reserve_area=20.0)
    assert pack_varied(spec, {"canopy_area": np.array([20.0, 30.0])}) is None
    assert simulate(spec.replace(canopy_area=30.0).to_scenario()).summary.impact_speed > 10.0


@pytest.mark.parametrize(
    "air",
    [
        get_atmosphere("us1976"),
        get_atmosphere("us1976", temperature_offset=-30.0),
        get_atmosphere("us1976", temperature_offset=25.0),
        get_atmosphere("nasa-glenn"),
    ],
    ids=["us1976", "us1976-30K", "us1976+25K", "nasa-glenn"],
)
def test_the_direct_layer_formula_gives_every_checked_paths_numbers_to_the_bit(air):
    """Inside a segment's piece the core takes the cached row's formula with no checks (air.density's
    fast range); it must give the numbers of the checked path, and of the model itself, everywhere."""
    jump = open_jump(Scenario(atmosphere=air, exit_altitude=min(80000.0, air.max_altitude)), record=False)
    core, q, qi = jump.core, jump.m[0], jump.m[1]
    rows = jump.m[2]
    rng = np.random.default_rng(7)
    low, high = air.min_altitude - 1000.0, air.max_altitude + 1000.0
    edges = [low, *[float(b) for b in jump.breakpoints if low < b < high], high]
    model = air.density_function()
    direct = 0
    for below, above in itertools.pairwise(edges):
        start = below + 0.5 * (above - below)
        core.fix_piece(start, -1e9, jump.breakpoints, -1, jump.pieces, jump.m)
        ends = [below, above, q[L.Q_FAST_LOW], q[L.Q_FAST_HIGH]]
        heights = np.concatenate([rng.uniform(below, above, 300), [e for e in ends if math.isfinite(e)]])
        for z in heights:
            z = float(z)
            fast = (core.density_at(q, qi, rows, z), core.speed_of_sound_at(q, qi, rows, z))
            direct += q[L.Q_FAST_LOW] <= z <= q[L.Q_FAST_HIGH]
            saved = q[L.Q_FAST_LOW], q[L.Q_FAST_HIGH]
            q[L.Q_FAST_LOW], q[L.Q_FAST_HIGH] = np.inf, -np.inf  # every check taken
            checked = (core.density_at(q, qi, rows, z), core.speed_of_sound_at(q, qi, rows, z))
            q[L.Q_FAST_LOW], q[L.Q_FAST_HIGH] = saved
            assert fast == checked or (math.isnan(fast[0]) and math.isnan(checked[0])), z
            if below < z < above and air.min_altitude <= z <= air.max_altitude:
                assert fast[0] == model(z), z
    assert direct > 0.9 * 300 * (len(edges) - 1)  # the direct formula was the one mostly taken
